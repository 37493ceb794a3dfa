//! The blade-element rotor against closed-form results for a linear-lift, constant-chord,
//! untwisted blade without tip loss, uniform (frozen) inflow and a uniform mass distribution.

use std::f64::consts::PI;

use uh60::loads::Vec3;
use uh60::rotor::isolated::{steady_inputs, step_rk4};
use uh60::rotor::{
    BladeGeometry, BladeMassModel, MainRotor, RotorInputs, RotorState, SectionModel,
};

const A: f64 = 5.73;
const CHORD_M: f64 = 0.527;
const N_ELEMENTS: usize = 40;

fn linear_rotor(mass_per_m: f64, hinge_m: Option<f64>) -> MainRotor {
    let base = MainRotor::uh60a().unwrap();
    let mut c = *base.config();
    c.section_model = SectionModel::LinearLift {
        lift_slope_per_rad: A,
        cd0: 0.0,
    };
    c.geometry = BladeGeometry::Uniform { chord_m: CHORD_M };
    c.mass_model = BladeMassModel::Uniform { mass_per_m };
    c.tip_loss_factor = 1.0;
    c.swashplate_phase_rad = 0.0;
    c.inflow_dynamics = false;
    c.elements_per_blade = N_ELEMENTS;
    c.hinge_offset_override_m = hinge_m;
    base.with_config(c)
}

/// Hover at the baseline radius, no gravity (flap equilibrium at beta = 0 for zero pitch).
fn hover_inputs(rotor: &MainRotor, theta0: f64) -> RotorInputs {
    let r = rotor.geometry().baseline_radius_m;
    let mut u = steady_inputs(rotor, [0.0, 0.0, 0.0], theta0, 0.0, 0.0, r);
    u.hub_specific_force_body_m_per_s2 = Vec3::zeros();
    u
}

#[test]
fn blade_element_thrust_matches_uniform_inflow_closed_form() {
    let rotor = linear_rotor(10.0, None);
    let radius = rotor.geometry().baseline_radius_m;
    let x0 = rotor.morphing_blade().root_cutout_m() / radius;
    let sigma = 4.0 * CHORD_M / (PI * radius);
    for &(theta_deg, lambda, tol) in &[
        // lambda = 0: no inflow angle, the element sum differs from the integral only by the
        // quadrature (midpoint-area rule, 40 elements: about 0.05 %).
        (8.0_f64, 0.0, 1e-3),
        // lambda = 0.04: small-angle approximations of the closed form (phi = atan(lambda/x)
        // ~ lambda/x, U_tot ~ U_T) are worth about 0.3 % here (estimated from the phi^2 and phi^3
        // terms integrated over the span); tolerance 1 %.
        (12.0, 0.04, 1e-2),
    ] {
        let theta = theta_deg.to_radians();
        let u = hover_inputs(&rotor, theta);
        // beta = 0 exactly: U_T = Omega r, U_P = lambda Omega R; root cut-out x0 and hinge offset
        // (which only moves the flap axis, not the elements at beta = 0) enter through x0.
        let x = RotorState {
            lambda: [lambda, 0.0, 0.0],
            ..Default::default()
        };
        let out = rotor.evaluate(&x, &u);
        let ct_closed =
            sigma * A / 2.0 * (theta * (1.0 - x0.powi(3)) / 3.0 - lambda * (1.0 - x0 * x0) / 2.0);
        let rel = (out.ct - ct_closed).abs() / ct_closed;
        eprintln!(
            "theta {theta_deg} lambda {lambda}: C_T {:.6} closed {ct_closed:.6} rel {rel:.2e}",
            out.ct
        );
        assert!(
            rel < tol,
            "theta {theta_deg} lambda {lambda}: C_T {} vs closed form {ct_closed} ({rel})",
            out.ct
        );
    }
}

/// Peaks (time, value) of a sampled signal, refined by a parabola through each local maximum.
fn peaks(t: &[f64], y: &[f64]) -> Vec<(f64, f64)> {
    let mut p = vec![(t[0], y[0])];
    for i in 1..y.len() - 1 {
        if y[i] > y[i - 1] && y[i] >= y[i + 1] {
            let (a, b, c) = (y[i - 1], y[i], y[i + 1]);
            let d = 0.5 * (a - c) / (a - 2.0 * b + c);
            let h = t[i + 1] - t[i];
            p.push((t[i] + d * h, b - 0.25 * (a - c) * d));
        }
    }
    p
}

/// Free flap response of the blades from beta = 2 deg: measured natural frequency (per rev) and
/// damping ratio.
fn measure_flap_mode(rotor: &MainRotor) -> (f64, f64) {
    let u = hover_inputs(rotor, 0.0);
    let om = u.omega_rad_per_s;
    let b0 = 2.0_f64.to_radians();
    let mut x = RotorState {
        beta: [b0; 4],
        ..Default::default()
    };
    let dt = 0.5_f64.to_radians() / om;
    let (mut ts, mut ys) = (Vec::new(), Vec::new());
    for k in 0..(3.0 * 720.0) as usize {
        ts.push(k as f64 * dt);
        ys.push(x.beta[0]);
        step_rk4(rotor, &mut x, &u, dt);
    }
    let p = peaks(&ts, &ys);
    assert!(p.len() >= 3, "too few peaks: {p:?}");
    let period = (p[2].0 - p[0].0) / 2.0;
    let delta = (p[0].1 / p[1].1).ln();
    let zeta = delta / (4.0 * PI * PI + delta * delta).sqrt();
    let omega_d = 2.0 * PI / period;
    let omega_n = omega_d / (1.0 - zeta * zeta).sqrt();
    (omega_n / om, zeta)
}

#[test]
fn flap_frequency_and_damping_match_closed_form() {
    let probe = MainRotor::uh60a().unwrap();
    let radius = probe.geometry().baseline_radius_m;
    let r0 = probe.morphing_blade().root_cutout_m();
    let rho = 1.225;
    let om = probe.geometry().omega_nominal_rad_per_s;
    // Two hinge offsets (the UH-60A's 1.25 ft and 2.5 ft) x two Lock numbers (mass per length).
    for &e in &[0.381, 0.762] {
        for &mu in &[40.0, 80.0] {
            let rotor = linear_rotor(mu, Some(e));
            let l = radius - e;
            let s = mu * l * l / 2.0;
            let i = mu * l.powi(3) / 3.0;
            // nu^2 = 1 + e M_beta / I_beta.
            let nu = (1.0 + e * s / i).sqrt();
            // Aerodynamic flap damping: C = rho a c Omega / 2 * int_{r0}^{R} r (r - e)^2 dr.
            let f = |r: f64| r.powi(4) / 4.0 - 2.0 * e * r.powi(3) / 3.0 + e * e * r * r / 2.0;
            let c = 0.5 * rho * A * CHORD_M * om * (f(radius) - f(r0));
            let zeta = c / (2.0 * i * nu * om);
            let gamma = rho * A * CHORD_M * radius.powi(4) / i;
            let (nu_meas, zeta_meas) = measure_flap_mode(&rotor);
            eprintln!(
                "e {e} m' {mu}: nu {nu_meas:.5} (closed {nu:.5}), zeta {zeta_meas:.5} (closed {zeta:.5}, gamma/16 {:.5})",
                gamma / 16.0
            );
            // Frequency: 0.2 % (peak timing from a parabola on a 0.5 deg azimuth grid and the
            // cos(beta) factors at a 2 deg amplitude).
            assert!(
                (nu_meas - nu).abs() / nu < 2e-3,
                "e {e} mu {mu}: nu {nu_meas} vs {nu}"
            );
            // Damping: 1 % (element quadrature of the r (r-e)^2 integral with 40 elements,
            // ~0.1 %, and the atan / total-velocity non-linearity at the 2 deg amplitude).
            assert!(
                (zeta_meas - zeta).abs() / zeta < 1e-2,
                "e {e} mu {mu}: zeta {zeta_meas} vs {zeta} (gamma/16 = {})",
                gamma / 16.0
            );
            // The classical gamma/16 (e = 0, no cut-out) is an upper bound for the real blade.
            assert!(zeta < gamma / 16.0);
        }
    }
}

#[test]
fn swashplate_phase_shifts_the_flap_response_later_by_its_angle() {
    // Hover, frozen uniform inflow, linear aerodynamics: the flap response to longitudinal
    // cyclic lags the pitch by phi = atan2(C / (I Omega), nu^2 - 1) (a 1/rev-forced damped
    // oscillator); DELSP < 0 moves the pitch, and so the response, later in azimuth by |DELSP|.
    let mu = 60.0;
    let e = 0.381;
    let base = linear_rotor(mu, Some(e));
    let probe = MainRotor::uh60a().unwrap();
    let delsp = probe.genhel_swashplate_phase_rad();
    assert!((delsp.to_degrees() + 9.7).abs() < 1e-9);
    let radius = base.geometry().baseline_radius_m;
    let r0 = base.morphing_blade().root_cutout_m();
    let om = base.geometry().omega_nominal_rad_per_s;
    let l = radius - e;
    let (s, i) = (mu * l * l / 2.0, mu * l.powi(3) / 3.0);
    let f = |r: f64| r.powi(4) / 4.0 - 2.0 * e * r.powi(3) / 3.0 + e * e * r * r / 2.0;
    let c = 0.5 * 1.225 * A * CHORD_M * om * (f(radius) - f(r0));
    let lag = (c / (i * om)).atan2(e * s / i);
    let response_phase = |phase: f64| {
        let mut cfg = *base.config();
        cfg.swashplate_phase_rad = phase;
        let rotor = base.with_config(cfg);
        let mut u = hover_inputs(&rotor, 0.1);
        u.theta1s_rad = (-2.0_f64).to_radians();
        let mut x = RotorState {
            lambda: [0.04, 0.0, 0.0],
            ..Default::default()
        };
        let dt = 2.0_f64.to_radians() / om;
        let mut last = None;
        for _ in 0..(12 * 180) {
            last = Some(step_rk4(&rotor, &mut x, &u, dt));
        }
        let o = last.unwrap();
        // Flap = beta1c cos psi + beta1s sin psi; its minimum is at atan2(-beta1s, -beta1c).
        (-o.beta1s_rad).atan2(-o.beta1c_rad)
    };
    let min_no_phase = response_phase(0.0);
    let min_with_phase = response_phase(delsp);
    eprintln!(
        "flap minimum: {:.2} deg without phase, {:.2} deg with DELSP (closed form {:.2}, {:.2})",
        min_no_phase.to_degrees(),
        min_with_phase.to_degrees(),
        (std::f64::consts::FRAC_PI_2 + lag).to_degrees(),
        (std::f64::consts::FRAC_PI_2 + lag - delsp).to_degrees()
    );
    // Pitch minimum of -|theta1s| sin(psi + d) is at psi = 90 deg - d; the flap minimum follows
    // by the lag. Tolerance 0.5 deg (the closed form neglects cos(beta) and atan terms).
    let tol = 0.5_f64.to_radians();
    let expect_no = std::f64::consts::FRAC_PI_2 + lag;
    assert!(
        (min_no_phase - expect_no).abs() < tol,
        "flap minimum at {} deg, closed form {} deg",
        min_no_phase.to_degrees(),
        expect_no.to_degrees()
    );
    assert!(
        (min_with_phase - (expect_no - delsp)).abs() < tol,
        "with DELSP: {} deg vs {} deg",
        min_with_phase.to_degrees(),
        (expect_no - delsp).to_degrees()
    );
}
