//! Linearisation of the assembled vehicle: closed-form kinematic and gravity entries, the
//! reduced model's shape, named modes, and J-GenHel's 8-state rate derivatives (model-to-model,
//! printed as differences).

use uh60::linearize::{linearize, LinearizeOptions};
use uh60::rotor::MainRotor;
use uh60::trim::{trim, LateralConstraint, TrimOptions, TrimRequest};
use uh60::units::{FT_TO_M, G0_M_PER_S2, KT_TO_M_PER_S};
use uh60::vehicle::{Vehicle, VehicleConfig};

fn vehicle(config: &VehicleConfig) -> Vehicle<MainRotor> {
    Vehicle::new(config).expect("vehicle data")
}

#[test]
fn linear_model_at_40_kt() {
    let v = vehicle(&VehicleConfig::study());
    let req = TrimRequest::level(40.0 * KT_TO_M_PER_S, 200.0 * FT_TO_M, 26.8 * FT_TO_M);
    let t = trim(&v, &req, &TrimOptions::default()).unwrap();
    assert!(t.converged, "{}", t.message);
    let lin = linearize(&v, &t, &LinearizeOptions::default()).unwrap();
    let a = |r: &str, c: &str| lin.full.a_by_name(r, c).unwrap();
    let (phi, theta) = (t.phi_rad, t.theta_rad);
    // Euler kinematics and gravity are exact in the model; central differences of sin / cos with
    // a 1e-3 rad step err by ~1e-7 relative: 1e-5.
    let close = |got: f64, want: f64, what: &str| {
        assert!(
            (got - want).abs() < 1e-5 * (1.0 + want.abs()),
            "{what}: {got} vs {want}"
        );
    };
    close(a("phi", "p"), 1.0, "phi_dot / p");
    close(a("theta", "q"), phi.cos(), "theta_dot / q");
    close(a("theta", "r"), -phi.sin(), "theta_dot / r");
    close(a("psi", "r"), phi.cos() / theta.cos(), "psi_dot / r");
    close(
        a("u", "theta"),
        -G0_M_PER_S2 * theta.cos(),
        "X_theta = -g cos theta",
    );
    close(a("z_down", "w"), phi.cos() * theta.cos(), "down_dot / w");
    close(a("beta1c", "beta1c_dot"), 1.0, "flap kinematics");
    assert_eq!(lin.full.n_states(), 26);
    assert_eq!(lin.reduced.n_states(), 8);
    assert_eq!(lin.reduced.input_group("controls").unwrap().inputs.len(), 4);
    eprintln!("full-model modes at 40 kt:");
    for m in &lin.modes {
        eprintln!(
            "{:10.4} {:10.4}  wn {:8.3} zeta {:7.3}  {}",
            m.eigenvalue_re,
            m.eigenvalue_im,
            m.natural_frequency_rad_per_s,
            m.damping_ratio,
            m.name
        );
    }
    let omega = t.state.engine[0];
    // Flap modes exist near the rotor frequency (the blades' natural frequency is ~1.04/rev).
    assert!(lin.modes.iter().any(|m| m.name.starts_with("flap")
        && m.eigenvalue_re < 0.0
        && m.natural_frequency_rad_per_s > 0.5 * omega));
}

/// J-GenHel's 8-state rate derivatives at 80 kt, 16,000 lb, sea level (`jgenhel_rate_derivatives.csv`).
/// Model to model (J-GenHel has lead-lag and a different inflow/tail-rotor detail), so the
/// differences are printed, and only the signs of the primary damping terms are asserted.
#[test]
fn rate_derivatives_against_jgenhel_80_kt() {
    let v = vehicle(&VehicleConfig::genhel_16000());
    let mut req = TrimRequest::level(80.0 * KT_TO_M_PER_S, 0.0, 26.83 * FT_TO_M);
    req.lateral = LateralConstraint::ZeroBank;
    let t = trim(&v, &req, &TrimOptions::default()).unwrap();
    assert!(t.converged, "{}", t.message);
    let lin = linearize(&v, &t, &LinearizeOptions::default()).unwrap();
    let r = &lin.reduced;
    let jg = [
        ("p", [-4.14, -2.59, -4.92]),
        ("q", [0.39, -1.99, 0.01]),
        ("r", [-0.18, -0.44, -1.48]),
    ];
    eprintln!(
        "{:>6} {:>22} {:>22} {:>22}",
        "", "d/dp (model JG)", "d/dq", "d/dr"
    );
    for (row, vals) in jg {
        let cells: Vec<String> = ["p", "q", "r"]
            .iter()
            .zip(vals)
            .map(|(c, g)| {
                let m = r.a_by_name(row, c).unwrap();
                format!("{m:7.2} {g:7.2} {:+6.2}", m - g)
            })
            .collect();
        eprintln!("{:>6} {}", format!("{row}dot"), cells.join(" "));
    }
    // Roll, pitch and yaw damping are negative (stable rate response) in any helicopter model.
    assert!(r.a_by_name("p", "p").unwrap() < 0.0);
    assert!(r.a_by_name("q", "q").unwrap() < 0.0);
    assert!(r.a_by_name("r", "r").unwrap() < 0.0);
}

/// The full linear model predicts the nonlinear vehicle's short-term response to a small lateral
/// stick step: roll rate after 0.3 s, nonlinear RK4 (the vehicle's own step, which feeds back its
/// acceleration estimate) against the linear model integrated from the same trim. The averaged
/// model leaves out the 4/rev content and the step's small nonlinearity (about 1 % here); 5 %.
/// Without the closed acceleration loop of the linearisation the difference is 22 %.
#[test]
fn linear_model_predicts_the_nonlinear_step_response() {
    use uh60::vehicle::{AccelEstimate, Environment};
    let v = vehicle(&VehicleConfig::study());
    let req = TrimRequest::level(40.0 * KT_TO_M_PER_S, 0.0, 26.8 * FT_TO_M);
    let t = trim(&v, &req, &TrimOptions::default()).unwrap();
    assert!(t.converged, "{}", t.message);
    let lin = linearize(&v, &t, &LinearizeOptions::default()).unwrap();
    let step_pct = 0.5;
    let duration_s = 0.3;

    // Nonlinear.
    let mut x = t.vehicle_state();
    let mut u = t.vehicle_controls();
    u.sticks.lateral += step_pct;
    let env = Environment::sea_level();
    let mut acc = AccelEstimate::steady(&x.body);
    let dt = uh60::vehicle::DEFAULT_STEP_S;
    let n = (duration_s / dt).round() as usize;
    let p0 = x.body.p;
    for _ in 0..n {
        v.step(&mut x, &u, &env, &mut acc, dt);
    }
    let dp_nonlinear = x.body.p - p0;

    // Linear, from zero perturbation, same duration.
    let a = &lin.full.a;
    let b = lin.full.input_group("controls").unwrap().b.column(0) * step_pct;
    let mut dx = nalgebra::DVector::<f64>::zeros(a.nrows());
    let h = 1e-3;
    let f = |x: &nalgebra::DVector<f64>| a * x + &b;
    for _ in 0..((n as f64 * dt) / h).round() as usize {
        let k1 = f(&dx);
        let k2 = f(&(&dx + &k1 * (h / 2.0)));
        let k3 = f(&(&dx + &k2 * (h / 2.0)));
        let k4 = f(&(&dx + &k3 * h));
        dx += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
    }
    let dp_linear = dx[lin.full.state_index("p").unwrap()];
    eprintln!("roll rate after {duration_s} s: nonlinear {dp_nonlinear:.5} rad/s, linear {dp_linear:.5} rad/s");
    assert!(dp_nonlinear.abs() > 1e-4, "the step must move the aircraft");
    assert!((dp_linear - dp_nonlinear).abs() < 0.05 * dp_nonlinear.abs());
}
