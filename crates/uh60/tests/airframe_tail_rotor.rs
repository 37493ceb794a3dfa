//! Tail rotor: hover thrust against blade-element momentum theory in closed form, torque against
//! a numerical blade-element integral, and the cant split.

use uh60::tail_rotor::TailRotor;
use uh60::units::{DEG_TO_RAD, KT_TO_M_PER_S};
use uh60::Vec3;

/// Hover, no tip-speed change: C_T = (a sigma/2)(theta B^3/3 + tw B^4/4 - lambda_i B^2/2) and
/// C_T = 2 lambda_i^2, with theta = theta_a - k C_T (delta3). Eliminating C_T gives a quadratic
/// in lambda_i, solved here in closed form.
fn hover_closed_form(tr: &TailRotor, theta_a: f64, rho: f64, blockage: f64) -> (f64, f64) {
    let b = tr.tip_loss_factor;
    let g = tr.lift_curve_slope_per_rad * tr.solidity() / 2.0;
    let tip = tr.omega_nominal_rad_per_s * tr.radius_m;
    let scale = rho * std::f64::consts::PI * tr.radius_m.powi(2) * tip * tip;
    let k = tr.delta3_pitch_per_thrust_rad_per_n * scale * blockage;
    // C_T (1 + g k B^3/3) = g (theta_a B^3/3 + tw B^4/4) - g B^2/2 lambda_i = 2 lambda_i^2 (1 + ...)
    let d = 1.0 + g * k * b.powi(3) / 3.0;
    let n = g * (theta_a * b.powi(3) / 3.0 + tr.twist_rad * b.powi(4) / 4.0);
    let c = g * b * b / 2.0;
    // 2 d li |li| + c li - n = 0 is odd in (li, n): solve for |n|, restore the sign
    // (negative thrust at low pitch with -17 deg twist: the wake goes up, C_T = 2 li |li|).
    let li = (-c + (c * c + 8.0 * d * n.abs()).sqrt()) / (4.0 * d) * n.signum();
    (li, 2.0 * li * li.abs())
}

#[test]
fn hover_thrust_matches_momentum_theory() {
    let tr = TailRotor::uh60a().unwrap();
    let rho = 1.225;
    for theta_deg in [-2.0, 8.0, 15.0, 22.0] {
        let theta = theta_deg * DEG_TO_RAD;
        let out = tr.evaluate(Vec3::zeros(), tr.omega_nominal_rad_per_s, theta, rho, 0.0);
        let (li, ct) = hover_closed_form(&tr, theta + tr.pitch_bias_rad, rho, out.blockage);
        // The model iterates Newton 12 times; the closed form is exact: 1e-9 relative.
        assert!(
            ((out.lambda_i - li) / li).abs() < 1e-9,
            "lambda_i {theta_deg}: {} vs {li}",
            out.lambda_i
        );
        assert!(((out.ct - ct) / ct).abs() < 1e-9);
        let tip = tr.omega_nominal_rad_per_s * tr.radius_m;
        let t = ct * rho * std::f64::consts::PI * tr.radius_m.powi(2) * tip * tip * 0.9;
        assert!(((out.thrust_n - t) / t).abs() < 1e-9, "hover blockage 0.9");
    }
}

#[test]
fn hover_torque_matches_blade_element_integral() {
    // C_Q = sigma/2 [ int_0^B x^3 phi c_l dx + int_0^1 x^3 c_d dx ], phi = -lambda/x,
    // c_l = a alpha, c_d = d0 + d1 alpha + d2 alpha^2, alpha = theta + tw x + lambda/x:
    // Simpson's rule with 20,000 intervals (error far below 1e-9).
    let tr = TailRotor::uh60a().unwrap();
    let rho = 1.225;
    let out = tr.evaluate(
        Vec3::zeros(),
        tr.omega_nominal_rad_per_s,
        10.0 * DEG_TO_RAD,
        rho,
        0.0,
    );
    let (th, lam, a) = (out.theta_rad, out.lambda, tr.lift_curve_slope_per_rad);
    let simpson = |f: &dyn Fn(f64) -> f64, x1: f64| {
        let n = 20_000;
        let h = x1 / n as f64;
        let mut s = f(0.0) + f(x1);
        for i in 1..n {
            s += f(i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
        }
        s * h / 3.0
    };
    let induced = simpson(
        &|x| -lam * x * x * a * (th + tr.twist_rad * x) - a * lam * lam * x,
        tr.tip_loss_factor,
    );
    let profile = simpson(
        &|x| {
            // x^3 * (alpha, alpha^2) written without the 1/x singularity.
            let ax = (th + tr.twist_rad * x) * x + lam; // alpha * x
            tr.d0 * x.powi(3) + tr.d1 * x * x * ax + tr.d2 * x * ax * ax
        },
        1.0,
    );
    let cq = tr.solidity() / 2.0 * (induced + profile);
    let tip = tr.omega_nominal_rad_per_s * tr.radius_m;
    let q = cq * rho * std::f64::consts::PI * tr.radius_m.powi(3) * tip * tip;
    assert!(
        ((out.torque_nm - q) / q).abs() < 1e-9,
        "{} vs {q}",
        out.torque_nm
    );
    assert!(out.power_w > 0.0);
}

#[test]
fn cant_splits_thrust_20_deg_up() {
    let tr = TailRotor::uh60a().unwrap();
    let out = tr.evaluate(
        Vec3::new(40.0 * KT_TO_M_PER_S, 0.0, 0.0),
        tr.omega_nominal_rad_per_s,
        12.0 * DEG_TO_RAD,
        1.225,
        40.0 * KT_TO_M_PER_S,
    );
    let f = out.loads_at_hub.force_n;
    let t = out.thrust_n;
    assert!(t > 0.0);
    // Side force T cos 20 to starboard, lift T sin 20 (body -z), no axial force: exact geometry.
    assert!((f.y - t * 20f64.to_radians().cos()).abs() < 1e-9 * t);
    assert!((f.z + t * 20f64.to_radians().sin()).abs() < 1e-9 * t);
    assert!(f.x.abs() < 1e-9 * t);
    assert_eq!(out.blockage, 1.0);
}

#[test]
fn blockage_law_end_points() {
    let tr = TailRotor::uh60a().unwrap();
    // f = 0.9 in hover, 0.9 + 0.1 (15/30)^2 = 0.925 at 15 kt, 1 from 30 kt (J-GenHel law).
    assert!((tr.blockage(0.0) - 0.9).abs() < 1e-12);
    assert!((tr.blockage(15.0 * KT_TO_M_PER_S) - 0.925).abs() < 1e-12);
    assert!((tr.blockage(31.0 * KT_TO_M_PER_S) - 1.0).abs() < 1e-12);
}

#[test]
fn forward_flight_inflow_converges_to_glauert() {
    // Edgewise flow (the tail rotor's disk is vertical, so body u is in its plane) and a side
    // velocity through the disk: the converged inflow must satisfy Glauert's momentum relation
    // C_T = 2 lambda_i sqrt(mu^2 + lambda^2) (blockage excluded) to rounding, and the
    // blade-element thrust at that inflow.
    let tr = TailRotor::uh60a().unwrap();
    for (u, v) in [(20.0, 0.0), (60.0, -3.0), (80.0, 5.0), (5.0, 2.0)] {
        let omega = tr.omega_nominal_rad_per_s;
        let out = tr.evaluate(Vec3::new(u, v, 0.0), omega, 15.0 * DEG_TO_RAD, 1.225, u);
        let tip = omega * tr.radius_m;
        // In-plane speed: the velocity less its component along the shaft (0, cos 20, -sin 20).
        let vel = Vec3::new(u, v, 0.0);
        let axial = vel.dot(&tr.thrust_direction_body());
        let mu = (vel.norm_squared() - axial * axial).sqrt() / tip;
        let glauert = 2.0 * out.lambda_i * (mu * mu + out.lambda * out.lambda).sqrt();
        assert!(
            (out.ct - glauert).abs() < 1e-12,
            "u {u}: ct {} vs {glauert}",
            out.ct
        );
        let b = tr.tip_loss_factor;
        let g = tr.lift_curve_slope_per_rad * tr.solidity() / 2.0;
        let ct_be = g
            * (out.lambda * (b * b / 2.0 + mu * mu / 4.0)
                + out.theta_rad * (b.powi(3) / 3.0 + b * mu * mu / 2.0)
                + tr.twist_rad * (b.powi(4) / 4.0 + b * b * mu * mu / 4.0));
        assert!((out.ct - ct_be).abs() < 1e-12);
    }
}
