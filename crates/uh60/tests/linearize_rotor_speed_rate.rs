//! The linear model's rotor-speed and yaw-rate response to pedal and collective steps against
//! the nonlinear time simulation (`Vehicle::step`, independent of the linearisation code).
//!
//! Both the rotor speed and the yaw axis depend on the rotor-speed rate the main rotor sees: the
//! blades resist a change of rotor speed with `J_blades Omega_dot` about the shaft, a yaw moment
//! on the airframe. The time simulation feeds the rotor the rotor-speed rate of the previous
//! evaluation; the linearisation must close the same loop (`uh60::linearize`), or its yaw response
//! to anything that changes the rotor torque is wrong by that moment.
//!
//! From the trim (hover and 40 kt, the packer's trim points) a step of +0.5 % and one of -0.5 %
//! are applied to one stick and held; the nonlinear response is half the difference of the two
//! runs from the same state (the trim's 4/rev content and every even-order term of the response
//! cancel: at 40 kt the rotor speed's second-order part alone puts the +0.5 % and -0.5 % pedal
//! responses 2.8 % either side of their mean), the linear one an RK4 solution of
//! `dx = A x + B u` over the same steps. Compared: the mean acceleration of r and Omega over the
//! first and the second rotor revolution, `(dx(t_k + T) - dx(t_k)) / T` per %.

use uh60::linearize::{linearize, Linearization, LinearizeOptions};
use uh60::trim::{trim, TrimOptions, TrimRequest, TrimResult};
use uh60::units::{FT_TO_M, KT_TO_M_PER_S};
use uh60::vehicle::{AccelEstimate, Environment, Vehicle, VehicleConfig};

/// Step amplitude, % of travel: small enough for the third-order terms (what the mirrored steps
/// leave) to be negligible, large enough to stand well above round-off in the difference of two
/// runs.
const STEP_PCT: f64 = 0.5;
/// Integration steps per rotor revolution (7.3 ms at 27 rad/s, the vehicle's default step size).
const STEPS_PER_REV: usize = 32;
/// Revolutions compared.
const REVOLUTIONS: usize = 2;

/// Mean accelerations of (r, Omega) per % over each revolution: `[rev][r, omega]`.
type RevAccel = [[f64; 2]; REVOLUTIONS];

fn trimmed(v: &Vehicle, airspeed_kt: f64) -> (TrimResult, Linearization) {
    let req = TrimRequest::level(airspeed_kt * KT_TO_M_PER_S, 200.0 * FT_TO_M, 26.8 * FT_TO_M);
    let t = trim(v, &req, &TrimOptions::default()).unwrap();
    assert!(t.converged, "{}", t.message);
    let lin = linearize(v, &t, &LinearizeOptions::default()).unwrap();
    (t, lin)
}

/// Nonlinear: half the difference of (r, Omega) between the +step and the -step run at each step
/// end.
fn nonlinear(v: &Vehicle, t: &TrimResult, input: usize, dt: f64) -> RevAccel {
    let env = Environment {
        altitude_m: t.request.altitude_m,
        ..Environment::sea_level()
    };
    let run = |delta_pct: f64| {
        let mut x = t.vehicle_state();
        let mut u = t.vehicle_controls();
        match input {
            2 => u.sticks.collective += delta_pct,
            3 => u.sticks.pedal += delta_pct,
            _ => unreachable!("inputs tested: collective (2), pedal (3)"),
        }
        let mut acc = AccelEstimate::steady(&x.body);
        let mut out = Vec::with_capacity(STEPS_PER_REV * REVOLUTIONS);
        for _ in 0..STEPS_PER_REV * REVOLUTIONS {
            v.step(&mut x, &u, &env, &mut acc, dt);
            out.push([x.body.r, x.engine.omega_rad_per_s]);
        }
        out
    };
    let (plus, minus) = (run(STEP_PCT), run(-STEP_PCT));
    let dy: Vec<[f64; 2]> = plus
        .iter()
        .zip(&minus)
        .map(|(p, m)| [0.5 * (p[0] - m[0]), 0.5 * (p[1] - m[1])])
        .collect();
    rev_accel(&dy, dt)
}

/// Linear: RK4 of `dx = A x + B[:, input] u`, u held, 4 substeps per vehicle step.
fn linear(lin: &Linearization, input: usize, dt: f64) -> RevAccel {
    let a = &lin.full.a;
    let b = lin.full.input_groups[0].b.column(input).into_owned() * STEP_PCT;
    let (ir, iw) = (
        lin.full.state_index("r").unwrap(),
        lin.full.state_index("omega").unwrap(),
    );
    let h = dt / 4.0;
    let f = |x: &nalgebra::DVector<f64>| a * x + &b;
    let mut x = nalgebra::DVector::zeros(a.nrows());
    let mut out = Vec::with_capacity(STEPS_PER_REV * REVOLUTIONS);
    for _ in 0..STEPS_PER_REV * REVOLUTIONS {
        for _ in 0..4 {
            let k1 = f(&x);
            let k2 = f(&(&x + &k1 * (h / 2.0)));
            let k3 = f(&(&x + &k2 * (h / 2.0)));
            let k4 = f(&(&x + &k3 * h));
            x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
        }
        out.push([x[ir], x[iw]]);
    }
    rev_accel(&out, dt)
}

fn rev_accel(y: &[[f64; 2]], dt: f64) -> RevAccel {
    let t_rev = STEPS_PER_REV as f64 * dt;
    std::array::from_fn(|k| {
        let end = y[(k + 1) * STEPS_PER_REV - 1];
        let start = if k == 0 {
            [0.0; 2]
        } else {
            y[k * STEPS_PER_REV - 1]
        };
        std::array::from_fn(|i| (end[i] - start[i]) / t_rev / STEP_PCT)
    })
}

/// 2 %: the linear model is time-invariant, averaged over 12 azimuth samples, while the simulation
/// resolves the 4/rev; averaging over 36 samples instead moves the 40 kt pedal -> Omega
/// acceleration of the second revolution by 0.8 %. With the rotor-speed rate held at zero in the
/// linearisation the pedal -> yaw acceleration was 8 % (hover) and 3.5 % (40 kt) off and the
/// collective -> yaw acceleration had the wrong sign.
const TOLERANCE: f64 = 0.02;

fn check(airspeed_kt: f64) {
    let v = Vehicle::new(&VehicleConfig::study()).unwrap();
    let (t, lin) = trimmed(&v, airspeed_kt);
    let dt = 2.0 * std::f64::consts::PI / t.state.engine[0] / STEPS_PER_REV as f64;
    let mut failures = Vec::new();
    println!("{airspeed_kt} kt: | input | output | rev | simulation | linear | rel. |");
    for (input, name) in [(3, "pedal"), (2, "collective")] {
        let sim = nonlinear(&v, &t, input, dt);
        let lin = linear(&lin, input, dt);
        for (k, (s, l)) in sim.iter().zip(&lin).enumerate() {
            for (i, out) in ["r_dot", "omega_dot"].iter().enumerate() {
                // Relative to the larger of the two revolutions' simulated accelerations: a
                // revolution in which the response passes through zero has no meaningful ratio.
                let scale = sim.iter().map(|r| r[i].abs()).fold(0.0, f64::max);
                let rel = (l[i] - s[i]) / scale;
                println!(
                    "| {name} | {out} | {} | {:+.5e} | {:+.5e} | {rel:+.4} |",
                    k + 1,
                    s[i],
                    l[i]
                );
                if rel.abs() > TOLERANCE {
                    failures.push(format!("{name} -> {out}, rev {}: {rel:+.4}", k + 1));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{airspeed_kt} kt: {failures:#?}");
}

#[test]
fn rotor_speed_and_yaw_response_in_hover_follow_the_simulation() {
    check(0.0);
}

#[test]
fn rotor_speed_and_yaw_response_at_40_kt_follow_the_simulation() {
    check(40.0);
}
