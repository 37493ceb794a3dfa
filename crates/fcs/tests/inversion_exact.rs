//! With the reduced linear model itself as the plant, the inversion is exact: each controlled
//! variable follows its command filter's closed-form response and the other axes stay at trim.
//! The closed loop is integrated in continuous time (RK4, h = 1 ms).
//!
//! Tolerance 1e-9 (rad, rad/s, m/s) on responses of size 0.05-0.1: the tracking error obeys a
//! homogeneous linear equation with zero initial value, which RK4 keeps at zero to round-off;
//! what remains is RK4's truncation error in the filter's own response, ~(h omega_n)^4 ~ 1e-11
//! relative.

mod common;

use common::*;
use fcs::inversion::idx;
use fcs::{Commands, Controller, Gains, InversionModel, Options};

const H: f64 = 1e-3;
const TOL: f64 = 1e-9;

fn controller(p: &Plant, outer_loop: bool) -> Controller {
    let model = InversionModel::from_linear_model(&p.linear_model()).unwrap();
    let options = Options {
        outer_loop,
        ..Options::default()
    };
    // The paper's pure PI on yaw rate (no heading hold): the yaw checks are against its filter.
    let gains = Gains {
        yaw_heading_gain_per_s: 0.0,
        ..Gains::default()
    };
    Controller::new(model, gains, options).unwrap()
}

/// Runs 8 s with constant commands; calls `check(t, loop, measured V_Z increment)` every step.
fn run(p: &Plant, commands: Commands, check: &mut dyn FnMut(f64, &Loop, f64)) {
    let c = controller(p, false);
    let env = move |_t: f64| (commands, p.radius0_m, 0.0);
    let mut l = Loop {
        dx: Default::default(),
        dh_m: 0.0,
        ctrl: Default::default(),
    };
    let vz0 = measure(p, &l.dx, 0.0, p.radius0_m).ground_speed_vertical_m_per_s;
    let mut t = 0.0;
    for _ in 0..8000 {
        l = rk4_step(p, &c, &l, t, H, &env);
        t += H;
        let vz = measure(p, &l.dx, 0.0, p.radius0_m).ground_speed_vertical_m_per_s - vz0;
        check(t, &l, vz);
    }
}

fn attitude_and_yaw_exact(p: &Plant) {
    let cmd = Commands {
        phi_rad: 0.1,
        theta_rad: -0.05,
        yaw_rate_rad_per_s: 0.08,
        ..Commands::default()
    };
    let mut moved = [0.0f64; 3];
    run(p, cmd, &mut |t, l, _| {
        let phi = 0.1 * second_order_step(2.5, 0.8, t);
        let theta = -0.05 * second_order_step(2.5, 0.8, t);
        let r = 0.08 * first_order_step(0.4, t);
        assert!(
            (l.dx[idx::PHI] - phi).abs() < TOL,
            "t {t}: phi {} vs {phi}",
            l.dx[idx::PHI]
        );
        assert!(
            (l.dx[idx::THETA] - theta).abs() < TOL,
            "t {t}: theta {} vs {theta}",
            l.dx[idx::THETA]
        );
        assert!(
            (l.dx[idx::R] - r).abs() < TOL,
            "t {t}: r {} vs {r}",
            l.dx[idx::R]
        );
        moved[0] = moved[0].max(l.dx[idx::U].abs());
        moved[1] = moved[1].max(l.dx[idx::V].abs());
        moved[2] = moved[2].max(l.dx[idx::W].abs());
    });
    // The plant really is coupled: the uncontrolled velocities moved.
    assert!(moved[0] > 1e-2 && moved[1] > 1e-2, "{moved:?}");
}

#[test]
fn cruise_model_attitude_and_yaw_follow_their_filters() {
    attitude_and_yaw_exact(&cruise_plant());
}

#[test]
fn hover_jgenhel_like_model_attitude_and_yaw_follow_their_filters() {
    attitude_and_yaw_exact(&hover_plant());
}

#[test]
fn each_axis_alone_leaves_the_others_at_trim() {
    let p = cruise_plant();
    let axes = [
        Commands {
            phi_rad: 0.1,
            ..Commands::default()
        },
        Commands {
            theta_rad: 0.05,
            ..Commands::default()
        },
        Commands {
            vertical_speed_m_per_s: 1.0,
            ..Commands::default()
        },
        Commands {
            yaw_rate_rad_per_s: 0.1,
            ..Commands::default()
        },
    ];
    for (k, cmd) in axes.iter().enumerate() {
        let mut peak = 0.0f64;
        let mut vz_coupling = 0.0f64;
        let mut kinematic = 0.0f64;
        run(&p, *cmd, &mut |t, l, vz| {
            let y = [l.dx[idx::PHI], l.dx[idx::THETA], vz, l.dx[idx::R]];
            let expected = match k {
                0 => 0.1 * second_order_step(2.5, 0.8, t),
                1 => 0.05 * second_order_step(2.5, 0.8, t),
                2 => 1.0 * first_order_step(2.0, t),
                _ => 0.1 * first_order_step(0.4, t),
            };
            peak = peak.max(y[k].abs());
            for (j, yj) in y.iter().enumerate() {
                let want = if j == k { expected } else { 0.0 };
                if j == 2 && k != 2 {
                    // Heave under an attitude command: the V_Z -> w conversion drops the
                    // v sin(phi) cos(theta) term and the attitude change of the w projection
                    // (the paper's simplification), so V_Z moves by a fraction of that term.
                    let x = p.x0 + l.dx;
                    let (u, v, w) = (x[idx::U], x[idx::V], x[idx::W]);
                    let (phi, theta) = (x[idx::PHI], x[idx::THETA]);
                    kinematic = kinematic.max(
                        (v * phi.sin() * theta.cos()).abs()
                            + (w * (1.0 - phi.cos() * theta.cos())).abs()
                            + (u * theta.sin()).abs(),
                    );
                    vz_coupling = vz_coupling.max(yj.abs());
                    continue;
                }
                // Heave (V_Z, m/s) alone is exact here because the cruise model trims at
                // theta0 = 0 and the other axes stay at trim, so the dropped u' sin(theta) and
                // v terms of the V_Z -> w conversion vanish.
                assert!(
                    (yj - want).abs() < TOL,
                    "axis {k}, output {j}, t {t}: {yj} vs {want}"
                );
            }
        });
        assert!(peak > 0.04, "axis {k} did not respond");
        println!("axis {k}: peak |dV_Z| {vz_coupling:e} m/s, peak dropped kinematic term {kinematic:e} m/s");
        assert!(
            vz_coupling <= kinematic + TOL,
            "axis {k}: {vz_coupling} > {kinematic}"
        );
    }
}

#[test]
fn morphing_feed_forward_cancels_a_radius_ramp() {
    // A radius ramp of 1.2 m over 10 s with zero commands: the feed-forward term
    // C_i A^(k-1) B2r du2 keeps every controlled variable at trim (exact on the linear plant).
    let p = cruise_plant();
    let c = controller(&p, false);
    let r0 = p.radius0_m;
    let env = move |t: f64| (Commands::default(), r0 - 0.12 * t.min(10.0), 0.0);
    let mut l = Loop {
        dx: Default::default(),
        dh_m: 0.0,
        ctrl: Default::default(),
    };
    let mut t = 0.0;
    for _ in 0..15000 {
        l = rk4_step(&p, &c, &l, t, H, &env);
        t += H;
        let vz = measure(&p, &l.dx, 0.0, r0).ground_speed_vertical_m_per_s;
        for (name, y) in [
            ("phi", l.dx[idx::PHI]),
            ("theta", l.dx[idx::THETA]),
            ("V_Z", vz),
            ("r", l.dx[idx::R]),
        ] {
            assert!(y.abs() < TOL, "t {t}: {name} = {y}");
        }
    }
    // The uncontrolled speed did respond to the radius (the feed-forward was needed).
    assert!(l.dx[idx::U].abs() > 1e-3);
}
