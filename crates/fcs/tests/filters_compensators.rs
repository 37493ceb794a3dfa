//! Command filters against their closed-form responses, and the compensators against their
//! transfer functions.

mod common;

use common::*;
use fcs::compensator::{integrate_once, integrate_twice};
use fcs::filters::{FirstOrderFilter, SecondOrderFilter};
use fcs::gains::SecondOrderConstants;
use fcs::inversion::idx;
use fcs::{Commands, Controller, Gains, HeaveCompensator, InversionModel, Options};
use nalgebra::{Matrix3, Vector2, Vector3};

#[test]
fn discrete_second_order_filter_matches_the_continuous_step_response_at_the_samples() {
    for h in [0.001, 0.01, 0.1, 0.37] {
        let mut f = SecondOrderFilter::new(SecondOrderConstants {
            omega_n_rad_per_s: 2.5,
            zeta: 0.8,
        });
        let mut x = Vector2::zeros();
        let mut t = 0.0;
        while t < 10.0 {
            f.advance(&mut x, 0.2, h);
            t += h;
            let want = 0.2 * second_order_step(2.5, 0.8, t);
            // Derivative of the closed form by the filter equation's own definition is not
            // used: r' is checked by a central difference of the closed form (error ~ d^2 r''').
            let d = 1e-6;
            let want_rate = 0.2
                * (second_order_step(2.5, 0.8, t + d) - second_order_step(2.5, 0.8, t - d))
                / (2.0 * d);
            // 1e-13: the exact discretisation differs from the closed form by round-off only
            // (a few hundred steps of a 2x2 product).
            assert!(
                (x[0] - want).abs() < 1e-13,
                "h {h} t {t}: {} vs {want}",
                x[0]
            );
            // 1e-8: the central difference's own truncation and cancellation error.
            assert!(
                (x[1] - want_rate).abs() < 1e-8,
                "h {h} t {t}: {} vs {want_rate}",
                x[1]
            );
        }
    }
}

#[test]
fn discrete_first_order_filter_matches_the_continuous_step_response_at_the_samples() {
    for (tau, h) in [(2.0, 0.01), (0.4, 0.05), (2.5, 0.3)] {
        let mut f = FirstOrderFilter::new(tau);
        let mut r = 0.0;
        let mut t = 0.0;
        for _ in 0..200 {
            f.advance(&mut r, -1.5, h);
            t += h;
            let want = -1.5 * first_order_step(tau, t);
            assert!(
                (r - want).abs() < 1e-13,
                "tau {tau} h {h} t {t}: {r} vs {want}"
            );
            // The derivative the filter supplies equals the closed form's (c - r)/tau e^(-t/tau).
            let want_rate = -1.5 / tau * (-t / tau).exp();
            assert!((f.derivative(r, -1.5) - want_rate).abs() < 1e-12);
        }
    }
}

#[test]
fn integrators_are_exact_for_a_held_error() {
    // A PII fed e = 1 from t = 0: K_P + K_I t + K_II t^2/2 at every sample (closed form).
    let g = Gains::default().heave_pii;
    let h = 0.05;
    let (mut i1, mut i2) = (0.0, 0.0);
    let mut t = 0.0;
    for _ in 0..400 {
        (i1, i2) = integrate_twice(i1, i2, 1.0, true, h);
        t += h;
        let nu = g.kp * 1.0 + g.ki * i1 + g.kii * i2;
        let want = g.kp + g.ki * t + g.kii * t * t / 2.0;
        assert!(
            (nu - want).abs() < 1e-12 * want.max(1.0),
            "t {t}: {nu} vs {want}"
        );
    }
    assert_eq!(integrate_once(2.0, 3.0, 0.5), 3.5);
}

/// Roots of the error dynamics with the paper's gains, in closed form: the gains place the
/// poles at (s + 0.75)(s + 2.5)^2 (attitude PID), (s + 0.5)^2 (heave PI), (s + 0.1)(s + 0.5)^2
/// (heave PII), (s + 0.4)^2 (outer loop); the yaw PI gives s^2 + s + 6.25.
#[test]
fn paper_gains_give_the_designed_characteristic_polynomials() {
    let g = Gains::default();
    // (s + 0.75)(s + 2.5)^2 = s^3 + 5.75 s^2 + 10 s + 4.6875.
    assert_eq!([g.roll.kd, g.roll.kp, g.roll.ki], [5.75, 10.0, 4.6875]);
    assert_eq!(g.roll, g.pitch);
    // (s + 0.5)^2 = s^2 + s + 0.25.
    assert_eq!([g.heave_pi.kp, g.heave_pi.ki], [1.0, 0.25]);
    // (s + 0.1)(s + 0.5)^2 = s^3 + 1.1 s^2 + 0.35 s + 0.025.
    let pii = g.heave_pii;
    for (a, b) in [(pii.kp, 1.1), (pii.ki, 0.35), (pii.kii, 0.025)] {
        assert!((a - b).abs() < 1e-15);
    }
    // (s + 0.4)^2 = s^2 + 0.8 s + 0.16.
    assert_eq!([g.ground_speed.kp, g.ground_speed.ki], [0.8, 0.16]);
}

#[test]
fn attitude_error_decays_with_the_pid_transfer_function() {
    // Plant starts rolled by 0.05 rad with zero command: with exact inversion the error obeys
    // e''' + K_D e'' + K_P e' + K_I e = 0 (the loop 1 - K(s)/s^2 closed), e(0) = -0.05,
    // e'(0) = 0, int e (0) = 0. Closed form: the matrix exponential of that companion system.
    let p = cruise_plant();
    let model = InversionModel::from_linear_model(&p.linear_model()).unwrap();
    let opts = Options {
        outer_loop: false,
        ..Options::default()
    };
    let c = Controller::new(model, Gains::default(), opts).unwrap();
    let g = Gains::default().roll;
    let comp = Matrix3::new(0.0, 1.0, 0.0, 0.0, 0.0, 1.0, -g.ki, -g.kp, -g.kd);
    let z0 = Vector3::new(0.0, -0.05, 0.0);
    let mut l = Loop {
        dx: Default::default(),
        dh_m: 0.0,
        ctrl: Default::default(),
    };
    l.dx[idx::PHI] = 0.05;
    let env = |_t: f64| (Commands::default(), p.radius0_m, 0.0);
    let h = 1e-3;
    let mut t = 0.0;
    for k in 1..=6000 {
        l = rk4_step(&p, &c, &l, t, h, &env);
        t += h;
        if k % 100 == 0 {
            let z = (comp * t).exp() * z0;
            let e = -l.dx[idx::PHI];
            // 1e-10 rad: RK4 truncation at h = 1 ms on poles of at most 2.5 rad/s.
            assert!((e - z[1]).abs() < 1e-10, "t {t}: {e} vs {}", z[1]);
            assert!((l.ctrl.roll_int - z[0]).abs() < 1e-10);
        }
    }
}

#[test]
fn heave_pii_option_is_used() {
    let p = cruise_plant();
    let model = InversionModel::from_linear_model(&p.linear_model()).unwrap();
    for (opt, kp) in [(HeaveCompensator::Pi, 1.0), (HeaveCompensator::Pii, 1.1)] {
        let c = Controller::new(
            model.clone(),
            Gains::default(),
            Options {
                heave: opt,
                outer_loop: false,
                ..Options::default()
            },
        )
        .unwrap();
        // A 1 m/s sink with the filter at zero: nu_VZ = K_P e (integrators at zero).
        let l = Loop {
            dx: Default::default(),
            dh_m: 0.0,
            ctrl: Default::default(),
        };
        let mut inp = inputs(&p, &l, Commands::default(), p.radius0_m);
        inp.measurements.ground_speed_vertical_m_per_s -= 1.0;
        let ev = c.evaluate(&l.ctrl, &inp);
        assert!((ev.output.signals.pseudo_command[2] - kp).abs() < 1e-15);
        assert_eq!(i32::from(opt), if kp == 1.0 { 1 } else { 2 });
    }
}

#[test]
fn heave_conversion_stays_finite_at_extreme_attitude() {
    let p = cruise_plant();
    let model = InversionModel::from_linear_model(&p.linear_model()).unwrap();
    let c = Controller::new(model, Gains::default(), Options::default()).unwrap();
    let l = Loop {
        dx: Default::default(),
        dh_m: 0.0,
        ctrl: Default::default(),
    };
    let mut inp = inputs(&p, &l, Commands::default(), p.radius0_m);
    inp.measurements.phi_rad = std::f64::consts::FRAC_PI_2;
    inp.measurements.ground_speed_vertical_m_per_s = -1.0;
    let ev = c.evaluate(&l.ctrl, &inp);
    assert!(ev.output.sticks_pct.iter().all(|s| s.is_finite()));
    // nu_w = -nu_VZ / 0.1 (the held projection), with nu_VZ = K_P e = 1.1 * 1.
    let nu = ev.output.signals.pseudo_command;
    assert!((nu[3] - (-nu[2] / fcs::controller::MIN_HEAVE_PROJECTION)).abs() < 1e-12);
}
