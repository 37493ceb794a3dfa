//! The assembled vehicle with the blade-element main rotor.

use uh60::units::{DEG_TO_RAD, FT_TO_M, G0_M_PER_S2};
use uh60::vehicle::{AccelEstimate, Controls, Environment, Vehicle, VehicleConfig, VehicleState};
use uh60::Sticks;
use uh60::Vec3;

fn hover_state(lambda0: f64) -> VehicleState {
    let mut x = VehicleState::default();
    x.engine.omega_rad_per_s = 27.0;
    x.rotor.lambda[0] = lambda0;
    x
}

fn controls(coll: f64, radius_ft: f64) -> Controls {
    Controls {
        sticks: Sticks::new(50.0, 50.0, coll, 50.0, 50.0),
        radius_m: radius_ft * FT_TO_M,
        radius_dot_m_per_s: 0.0,
    }
}

/// Hover state with the rotor in equilibrium for the controls `u`. An articulated hub passes the
/// thrust on only when the blades' flap moments are in balance, and the thrust belongs to the
/// collective only with the inflow it induces: solve (coning, lambda0) for zero flap
/// acceleration and zero inflow rate (Newton, finite-difference Jacobian).
fn hover_equilibrium(
    v: &Vehicle,
    u: &Controls,
    env: &Environment,
    lambda_guess: f64,
) -> VehicleState {
    let mut x = hover_state(lambda_guess);
    let acc = AccelEstimate::steady(&x.body);
    let res = |x: &mut VehicleState, b: f64, l: f64| {
        x.rotor.beta = [b; 4];
        x.rotor.lambda[0] = l;
        let (dx, _) = v.derivatives(x, u, env, &acc);
        [
            dx.rotor.beta_dot.iter().sum::<f64>() / 4.0,
            dx.rotor.lambda[0],
        ]
    };
    let (mut b, mut l) = (0.05, lambda_guess);
    let mut r = res(&mut x, b, l);
    for _ in 0..30 {
        let h = 1e-6;
        let rb = res(&mut x, b + h, l);
        let rl = res(&mut x, b, l + h);
        let j = [
            [(rb[0] - r[0]) / h, (rl[0] - r[0]) / h],
            [(rb[1] - r[1]) / h, (rl[1] - r[1]) / h],
        ];
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        b -= (j[1][1] * r[0] - j[0][1] * r[1]) / det;
        l -= (-j[1][0] * r[0] + j[0][0] * r[1]) / det;
        r = res(&mut x, b, l);
        if r[0].abs() < 1e-8 && r[1].abs() < 1e-10 {
            break;
        }
    }
    assert!(
        r[0].abs() < 1e-6 && r[1].abs() < 1e-8,
        "rotor not in equilibrium: {r:?}"
    );
    x
}

#[test]
fn hover_heave_sign_with_momentum_theory_collective() {
    // Blade-element momentum theory in hover for linear twist (Johnson, Helicopter Theory):
    // theta_75 = 6 C_T / (sigma a) + 1.5 sqrt(C_T / 2), sigma = 0.0821, with the Prandtl-Glauert
    // lift slope a = 5.73 / sqrt(1 - M_75^2) at 0.75 R (ISA speed of sound). The mixer collective
    // is the root pitch (twist zero), so theta_0 = theta_75 - twist(0.75 R), twist from the
    // GenHel table at x_seg = 0.75 - e/R = 0.7034: -8.8 + 0.068 * (-0.85) = -8.858 deg.
    // Baseline span only: the estimate's solidity and twist are the baseline blade's.
    // The estimate ignores tip loss, the root cut-out, the 0..0.2 zero-twist root and the tip
    // twist relief (the rotor gives 1.44 W and 0.87 W for the two targets): thrust targets
    // 0.7 W and 1.3 W keep the sign unambiguous.
    let v = Vehicle::new(&VehicleConfig::study()).unwrap();
    let env = Environment::sea_level();
    let radius_ft = 26.83;
    let r = radius_ft * FT_TO_M;
    let tip = 27.0 * r;
    let w = v.config().gross_weight_kg * G0_M_PER_S2;
    let rho = 1.225;
    let m75 = 0.75 * tip / 340.294;
    let a = 5.73 / (1.0 - m75 * m75).sqrt();
    for (factor, sign) in [(1.3, -1.0), (0.7, 1.0)] {
        let ct = factor * w / (rho * std::f64::consts::PI * r * r * tip * tip);
        let li = (ct / 2.0).sqrt();
        let theta75 = 6.0 * ct / (0.0821 * a) + 1.5 * li;
        let theta0 = theta75 + 8.858 * DEG_TO_RAD;
        let coll = (theta0 / DEG_TO_RAD - 10.1111) / 0.15636;
        let u = controls(coll, radius_ft);
        let x = hover_equilibrium(&v, &u, &env, li);
        let (dx, out) = v.derivatives(&x, &u, &env, &AccelEstimate::steady(&x.body));
        assert!(
            dx.body.w * sign > 0.0,
            "factor {factor}: w_dot {} (thrust {:.0} N vs weight {:.0} N)",
            dx.body.w,
            out.thrust_n,
            w
        );
    }
}

#[test]
fn more_collective_climbs_harder_at_every_span() {
    // At 22.8, 26.83 and 31.5 ft, with the rotor in equilibrium: raising the collective from
    // 30 % to 60 % raises the thrust and makes the vertical acceleration more negative (up).
    let v = Vehicle::new(&VehicleConfig::study()).unwrap();
    let env = Environment::sea_level();
    for radius_ft in [22.8, 26.83, 31.5] {
        let eval = |coll: f64| {
            let u = controls(coll, radius_ft);
            let x = hover_equilibrium(&v, &u, &env, 0.06);
            let (dx, out) = v.derivatives(&x, &u, &env, &AccelEstimate::steady(&x.body));
            (dx.body.w, out.thrust_n)
        };
        let (w_lo, t_lo) = eval(30.0);
        let (w_hi, t_hi) = eval(60.0);
        assert!(
            t_hi > t_lo && w_hi < w_lo,
            "R {radius_ft}: w_dot {w_lo} -> {w_hi}"
        );
    }
}

#[test]
fn derivatives_finite_over_a_grid() {
    let v = Vehicle::new(&VehicleConfig::study()).unwrap();
    let env = Environment::sea_level();
    let mut n = 0;
    for u_body in [-10.0, 0.0, 20.6, 60.0] {
        for w_body in [-8.0, 0.0, 4.0] {
            for rates in [0.0, 0.3] {
                for beta in [-0.05, 0.05] {
                    for coll in [0.0, 60.0, 100.0] {
                        for radius_ft in [20.0, 22.8, 26.83, 31.5] {
                            let mut x = hover_state(0.05);
                            x.body.u = u_body;
                            x.body.v = 0.2 * u_body;
                            x.body.w = w_body;
                            x.body.p = rates;
                            x.body.q = -rates;
                            x.body.r = rates;
                            x.body.phi = 0.2;
                            x.body.theta = -0.1;
                            x.rotor.beta = [beta, -beta, 2.0 * beta, 0.0];
                            x.rotor.beta_dot = [1.0, -1.0, 0.0, 0.5];
                            x.rotor.lambda = [0.05, 0.01, -0.01];
                            x.rotor.psi = 0.3;
                            let u = controls(coll, radius_ft);
                            let acc = AccelEstimate::steady(&x.body);
                            let (dx, out) = v.derivatives(&x, &u, &env, &acc);
                            assert!(dx.to_vec().iter().all(|d| d.is_finite()), "{x:?}");
                            assert!(out.thrust_n.is_finite() && out.power_total_w.is_finite());
                            assert_eq!(out.radius_clamped, radius_ft < 22.8);
                            n += 1;
                        }
                    }
                }
            }
        }
    }
    assert_eq!(n, 4 * 3 * 2 * 2 * 3 * 4);
}

#[test]
fn step_is_deterministic() {
    let v = Vehicle::new(&VehicleConfig::study()).unwrap();
    let env = Environment {
        altitude_m: 61.0,
        temperature_offset_k: 0.0,
        wind_ned_m_per_s: Vec3::new(2.0, 1.0, 0.0),
    };
    let run = || {
        let mut x = hover_state(0.06);
        x.body.u = 20.6;
        x.engine.fuel_flow_kg_per_s = 0.15;
        x.engine.engine_torque_nm = 40_000.0;
        let mut acc = AccelEstimate::steady(&x.body);
        let u = controls(60.0, 26.83);
        let mut last = 0.0;
        for _ in 0..100 {
            last = v.step(&mut x, &u, &env, &mut acc, 0.005).thrust_n;
        }
        (x.to_vec(), last)
    };
    let (a, ta) = run();
    let (b, tb) = run();
    assert!(a
        .iter()
        .zip(b.iter())
        .all(|(p, q)| p.to_bits() == q.to_bits()));
    assert_eq!(ta.to_bits(), tb.to_bits());
}

#[test]
fn airframe_mass_excludes_the_morphing_blades() {
    // GenHel convention: the rotor's hub loads carry the blades; the 6-DOF body is the rest.
    let v = Vehicle::new(&VehicleConfig::study()).unwrap();
    let r = 26.83 * FT_TO_M;
    let blades = 4.0 * v.main_rotor().blade_properties(r).mass_kg;
    assert!((v.airframe_mass_kg(r) + blades - v.config().gross_weight_kg).abs() < 1e-9);
    // 18,300 lb gross.
    assert!((v.config().gross_weight_kg - 18_300.0 * 0.453_592_37).abs() < 1e-9);
}
