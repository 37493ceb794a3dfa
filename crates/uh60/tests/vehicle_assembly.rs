//! Vehicle assembly with the momentum-theory test double of the main rotor
//! (`uh60::test_support`; the shipped model is the blade-element rotor of `uh60::rotor`).

use uh60::test_support::{MomentumRotor, LIFT_SLOPE_PER_RAD as A, SIGMA, TWIST_RAD as TWIST};
use uh60::units::{DEG_TO_RAD, FT_TO_M, G0_M_PER_S2};
use uh60::vehicle::{
    AccelEstimate, Components, Controls, Environment, Vehicle, VehicleConfig, VehicleState,
};
use uh60::Sticks;
use uh60::Vec3;

fn vehicle(components: Components) -> Vehicle<MomentumRotor> {
    let mut cfg = VehicleConfig::study();
    cfg.components = components;
    // Massless blades: the airframe carries the whole gross weight (the hover test's W).
    Vehicle::with_rotor(&cfg, MomentumRotor::massless_blades()).unwrap()
}

fn hover_state(lambda0: f64) -> VehicleState {
    let mut x = VehicleState::default();
    x.engine.omega_rad_per_s = 27.0;
    x.rotor.lambda[0] = lambda0;
    x
}

fn controls(coll: f64) -> Controls {
    Controls {
        sticks: Sticks::new(50.0, 50.0, coll, 50.0, 50.0),
        radius_m: 26.83 * FT_TO_M,
        radius_dot_m_per_s: 0.0,
    }
}

#[test]
fn free_fall_with_all_loads_off() {
    let v = vehicle(Components {
        main_rotor: false,
        tail_rotor: false,
        fuselage: false,
        empennage: false,
        engine: false,
    });
    let mut x = hover_state(0.0);
    let env = Environment::sea_level();
    let u = controls(50.0);
    let mut acc = AccelEstimate::steady(&x.body);
    let dt = 0.01;
    for _ in 0..100 {
        v.step(&mut x, &u, &env, &mut acc, dt);
    }
    // RK4 is exact for constant acceleration: w = g t, down = g t^2 / 2 (rounding only).
    assert!((x.body.w - G0_M_PER_S2).abs() < 1e-9, "w {}", x.body.w);
    assert!((x.body.down_m - 0.5 * G0_M_PER_S2).abs() < 1e-9);
    assert!(x.body.u.abs() < 1e-12 && x.body.q.abs() < 1e-12);
    // Free fall: zero specific force, load factor 0.
    assert!(acc.specific_force_body_m_per_s2.norm() < 1e-12);
}

#[test]
fn hover_heave_sign_follows_collective() {
    // Collective for thrust = (1 +- 0.15) W by blade-element momentum theory in hover:
    // theta_0 = 3 [2 C_T / (a sigma) - tw / 4 + lambda / 2], lambda = sqrt(C_T / 2), then the
    // mixer collective (theta0 = 10.1111 + 0.15636 coll deg). Inflow state at the momentum value.
    let v = vehicle(Components::default());
    let env = Environment::sea_level();
    let r = 26.83 * FT_TO_M;
    let tip = 27.0 * r;
    let w = v.config().gross_weight_kg * G0_M_PER_S2;
    let rho = 1.225;
    for (factor, sign) in [(1.15, -1.0), (0.85, 1.0)] {
        let ct = factor * w / (rho * std::f64::consts::PI * r * r * tip * tip);
        let li = (ct / 2.0).sqrt();
        let theta0 = 3.0 * (2.0 * ct / (A * SIGMA) - TWIST / 4.0 + li / 2.0);
        let coll = (theta0 / DEG_TO_RAD - 10.1111) / 0.15636;
        let x = hover_state(li);
        let acc = AccelEstimate::steady(&x.body);
        let (dx, out) = v.derivatives(&x, &controls(coll), &env, &acc);
        assert!(
            (out.thrust_n / (factor * w) - 1.0).abs() < 1e-3,
            "thrust {}",
            out.thrust_n
        );
        assert!(
            dx.body.w * sign > 0.0,
            "factor {factor}: w_dot {}",
            dx.body.w
        );
    }
}

#[test]
fn derivatives_finite_over_a_grid() {
    let v = vehicle(Components::default());
    let env = Environment::sea_level();
    let mut n = 0;
    for u_body in [-10.0, 0.0, 20.0, 40.0, 80.0] {
        for w_body in [-10.0, 0.0, 5.0] {
            for rates in [0.0, 0.3] {
                for att in [-0.3, 0.0, 0.2] {
                    for coll in [0.0, 50.0, 100.0] {
                        for radius_ft in [20.0, 22.8, 26.83, 31.5, 35.0] {
                            let mut x = hover_state(0.05);
                            x.body.u = u_body;
                            x.body.v = 0.3 * u_body;
                            x.body.w = w_body;
                            x.body.p = rates;
                            x.body.q = -rates;
                            x.body.r = rates;
                            x.body.phi = att;
                            x.body.theta = att;
                            let mut u = controls(coll);
                            u.radius_m = radius_ft * FT_TO_M;
                            let acc = AccelEstimate::steady(&x.body);
                            let (dx, out) = v.derivatives(&x, &u, &env, &acc);
                            assert!(dx.to_vec().iter().all(|d| d.is_finite()), "{:?}", x);
                            assert!(
                                out.load_factor.is_finite() && out.tail_rotor_thrust_n.is_finite()
                            );
                            assert_eq!(out.radius_clamped, !(22.8..=31.5).contains(&radius_ft));
                            n += 1;
                        }
                    }
                }
            }
        }
    }
    assert_eq!(n, 5 * 3 * 2 * 3 * 3 * 5);
}

#[test]
fn step_is_deterministic() {
    let v = vehicle(Components::default());
    let env = Environment {
        altitude_m: 61.0,
        temperature_offset_k: 5.0,
        wind_ned_m_per_s: Vec3::new(3.0, -2.0, 0.0),
    };
    let run = || {
        let mut x = hover_state(0.06);
        x.body.u = 20.0;
        x.engine.fuel_flow_kg_per_s = 0.2;
        x.engine.engine_torque_nm = 50_000.0;
        let mut acc = AccelEstimate::steady(&x.body);
        let u = controls(55.0);
        for _ in 0..200 {
            v.step(&mut x, &u, &env, &mut acc, 0.005);
        }
        (x.to_vec(), acc.specific_force_body_m_per_s2)
    };
    let (a, fa) = run();
    let (b, fb) = run();
    assert!(a
        .iter()
        .zip(b.iter())
        .all(|(p, q)| p.to_bits() == q.to_bits()));
    assert_eq!(fa, fb);
}

#[test]
fn state_vector_round_trip_and_names() {
    let v: Vec<f64> = (0..VehicleState::LEN)
        .map(|i| i as f64 * 0.5 + 0.25)
        .collect();
    let x = VehicleState::from_slice(&v);
    assert_eq!(x.to_vec().to_vec(), v);
    assert!(VehicleState::try_from_slice(&v[..10]).is_none());
    assert_eq!(VehicleState::NAMES[24], "omega");
    assert_eq!(x.rotor.beta[2], v[15]);
}

#[test]
fn outputs_in_the_heading_frame() {
    // Heading 90 deg (east), flying east at 20 m/s and climbing 2 m/s, with a northward drift of
    // 1 m/s: longitudinal 20, lateral -1 (to the left of the heading), vertical +2 up.
    let v = vehicle(Components::default());
    let mut x = hover_state(0.05);
    x.body.psi = std::f64::consts::FRAC_PI_2;
    let v_ned = Vec3::new(1.0, 20.0, -2.0);
    let vb = x.body.ned_to_body() * v_ned;
    x.body.u = vb.x;
    x.body.v = vb.y;
    x.body.w = vb.z;
    x.body.down_m = -100.0;
    let env = Environment {
        altitude_m: 61.0,
        ..Environment::sea_level()
    };
    let acc = AccelEstimate::steady(&x.body);
    let (_, out) = v.derivatives(&x, &controls(50.0), &env, &acc);
    assert!((out.ground_speed_longitudinal_m_per_s - 20.0).abs() < 1e-12);
    assert!((out.ground_speed_lateral_m_per_s + 1.0).abs() < 1e-12);
    assert!((out.vertical_speed_up_m_per_s - 2.0).abs() < 1e-12);
    assert!((out.altitude_m - 161.0).abs() < 1e-12);
}

#[test]
fn step_n_matches_repeated_steps() {
    let v = vehicle(Components::default());
    let env = Environment::sea_level();
    let u = controls(55.0);
    let start = || {
        let mut x = hover_state(0.06);
        x.body.u = 20.0;
        x.body.q = 0.05;
        x.engine.fuel_flow_kg_per_s = 0.2;
        x.engine.engine_torque_nm = 50_000.0;
        (x, AccelEstimate::steady(&x.body))
    };
    // One step: the same evaluations in the same order, so the same bits.
    let (mut xa, mut aa) = start();
    let (mut xb, mut ab) = start();
    let oa = v.step(&mut xa, &u, &env, &mut aa, 0.005);
    let ob = v.step_n(&mut xb, &u, &env, &mut ab, 0.005, 1);
    assert_eq!(xa.to_vec(), xb.to_vec());
    assert_eq!(oa.thrust_n.to_bits(), ob.thrust_n.to_bits());
    // Many steps: only the acceleration estimate of the first stage lags by one evaluation.
    // This double ignores the hub motion, but the stabilator schedule reads the lateral
    // acceleration from the estimate, so the two runs differ by that lag. The estimate jumps
    // from the steady 1 g start to the untrimmed state's value after the first step; one stage
    // with the old value changes the incidence by ~0.04 deg, the stabilator force by ~2 N and w
    // by ~1.5e-6 m/s (2 N x 0.005 s / 7000 kg): 1e-5 relative bounds it.
    let (mut xa, mut aa) = start();
    let (mut xb, mut ab) = start();
    for _ in 0..50 {
        v.step(&mut xa, &u, &env, &mut aa, 0.005);
    }
    v.step_n(&mut xb, &u, &env, &mut ab, 0.005, 50);
    for (a, b) in xa.to_vec().iter().zip(xb.to_vec()) {
        assert!((a - b).abs() <= 1e-5 * a.abs().max(1.0), "{a} vs {b}");
    }
}

#[test]
fn step_n_without_empennage_agrees_to_rounding() {
    // With the stabilator off nothing in this configuration reads the acceleration estimate
    // (the double ignores hub motion), so step_n and repeated steps must agree to rounding.
    let v = vehicle(Components {
        empennage: false,
        ..Components::default()
    });
    let env = Environment::sea_level();
    let u = controls(55.0);
    let mut xa = hover_state(0.06);
    xa.body.u = 20.0;
    xa.body.q = 0.05;
    xa.engine.fuel_flow_kg_per_s = 0.2;
    xa.engine.engine_torque_nm = 50_000.0;
    let mut xb = xa;
    let mut aa = AccelEstimate::steady(&xa.body);
    let mut ab = aa;
    for _ in 0..50 {
        v.step(&mut xa, &u, &env, &mut aa, 0.005);
    }
    v.step_n(&mut xb, &u, &env, &mut ab, 0.005, 50);
    for (a, b) in xa.to_vec().iter().zip(xb.to_vec()) {
        assert!((a - b).abs() <= 1e-12 * a.abs().max(1.0), "{a} vs {b}");
    }
}
