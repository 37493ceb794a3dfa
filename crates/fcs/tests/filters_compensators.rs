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

/// Monic polynomial with the given real roots, highest power first.
fn from_roots(roots: &[f64]) -> Vec<f64> {
    let mut c = vec![1.0];
    for r in roots {
        // (s - r) * c(s)
        let mut next = vec![0.0; c.len() + 1];
        for (i, ci) in c.iter().enumerate() {
            next[i] += ci;
            next[i + 1] -= r * ci;
        }
        c = next;
    }
    c
}

/// The paper's gains place the error-dynamics poles at (s + 0.75)(s + 2.5)^2 (attitude PID:
/// s^3 + K_D s^2 + K_P s + K_I), (s + 0.5)^2 (heave PI: s^2 + K_P s + K_I), (s + 0.1)(s + 0.5)^2
/// (heave PII: s^3 + K_P s^2 + K_I s + K_II), (s + 0.4)^2 (outer loop); the yaw PI gives
/// s^2 + s + 6.25 (omega_n 2.5 rad/s, zeta 0.2).
#[test]
fn paper_gains_give_the_designed_characteristic_polynomials() {
    let g = Gains::default();
    let close = |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-12);
    assert!(close(
        &[1.0, g.roll.kd, g.roll.kp, g.roll.ki],
        &from_roots(&[-0.75, -2.5, -2.5])
    ));
    assert_eq!(g.roll, g.pitch);
    assert!(close(
        &[1.0, g.heave_pi.kp, g.heave_pi.ki],
        &from_roots(&[-0.5, -0.5])
    ));
    let pii = g.heave_pii;
    assert!(close(
        &[1.0, pii.kp, pii.ki, pii.kii],
        &from_roots(&[-0.1, -0.5, -0.5])
    ));
    let gs = g.ground_speed;
    assert!(close(&[1.0, gs.kp, gs.ki], &from_roots(&[-0.4, -0.4])));
    // Yaw: omega_n^2 = K_I, 2 zeta omega_n = K_P.
    assert!((g.yaw.ki.sqrt() - 2.5).abs() < 1e-12 && (g.yaw.kp / (2.0 * 2.5) - 0.2).abs() < 1e-12);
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
        assert!((ev.output.signals.pseudo_command_vertical_speed - kp).abs() < 1e-15);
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
    assert!(ev.output.sticks_pct.iter().all(|(_, s)| s.is_finite()));
    // nu_w = -nu_VZ / 0.1 (the held projection), with nu_VZ = K_P e = 1.1 * 1.
    let sg = ev.output.signals;
    let nu_w = sg.pseudo_command.heave;
    let nu_vz = sg.pseudo_command_vertical_speed;
    assert!((nu_w - (-nu_vz / fcs::controller::MIN_HEAVE_PROJECTION)).abs() < 1e-12);
}

/// The compensators' frequency response: a sinusoidal error `e = sin(w t)` with the integrators
/// started on their periodic solution (`int e = -cos(w t)/w`, `int int e = -sin(w t)/w^2`), the
/// integrator states advanced with RK4 from the law's own rates. The pseudo-command must be
/// `Im(K(jw) e^(jwt))` with `K(s) = K_P + K_D s + K_I/s + K_II/s^2` (closed form).
#[test]
fn compensators_reproduce_their_frequency_responses() {
    use nalgebra::Complex;
    let p = cruise_plant();
    let model = InversionModel::from_linear_model(&p.linear_model()).unwrap();
    let g = Gains::default();
    let zero = Loop {
        dx: Default::default(),
        dh_m: 0.0,
        ctrl: Default::default(),
    };
    let base = inputs(&p, &zero, Commands::default(), p.radius0_m);
    for heave in [HeaveCompensator::Pi, HeaveCompensator::Pii] {
        let c = Controller::new(
            model.clone(),
            g,
            // Anti-windup off: the large low-frequency pseudo-commands saturate the sticks,
            // and this test is about the compensators alone.
            Options {
                heave,
                outer_loop: false,
                anti_windup: false,
                ..Options::default()
            },
        )
        .unwrap();
        for w in [0.05, 0.3, 1.0, 4.0] {
            let j = Complex::new(0.0, w);
            // (K_P, K_D, K_I, K_II, pseudo-command) per axis; heave: nu_VZ, before the
            // conversion to the body axis.
            let (hkp, hki, hkii) = match heave {
                HeaveCompensator::Pi => (g.heave_pi.kp, g.heave_pi.ki, 0.0),
                HeaveCompensator::Pii => (g.heave_pii.kp, g.heave_pii.ki, g.heave_pii.kii),
            };
            type Pick = fn(&fcs::Signals) -> f64;
            let axes: [(f64, f64, f64, f64, &str, Pick); 3] = [
                (g.roll.kp, g.roll.kd, g.roll.ki, 0.0, "roll", |s| {
                    s.pseudo_command.roll
                }),
                (hkp, 0.0, hki, hkii, "heave", |s| {
                    s.pseudo_command_vertical_speed
                }),
                (g.yaw.kp, 0.0, g.yaw.ki, 0.0, "yaw", |s| {
                    s.pseudo_command.yaw
                }),
            ];
            // Errors: roll e = -dphi (so dphi = -sin, p = -w cos: the model's phi' = p here),
            // heave e = -dV_Z, yaw e = -dr.
            let make = |t: f64| {
                let mut i = base;
                let (s, co) = (w * t).sin_cos();
                i.measurements.phi_rad = -s;
                i.measurements.p_rad_per_s = -w * co;
                i.measurements.ground_speed_vertical_m_per_s -= s;
                i.measurements.r_rad_per_s = -s;
                i
            };
            let mut st = fcs::ControllerState {
                roll_int: -1.0 / w,
                heave_int1: -1.0 / w,
                yaw_int: -1.0 / w,
                ..Default::default()
            };
            let rates = |t: f64, s: &fcs::ControllerState| {
                let r = c.evaluate(s, &make(t)).rates;
                [r.roll_int, r.heave_int1, r.heave_int2, r.yaw_int]
            };
            let add = |s: &fcs::ControllerState, k: &[f64; 4], h: f64| {
                let mut o = *s;
                o.roll_int += h * k[0];
                o.heave_int1 += h * k[1];
                o.heave_int2 += h * k[2];
                o.yaw_int += h * k[3];
                o
            };
            let h = 2e-3_f64.min(0.02 / w);
            let mut t = 0.0;
            for _ in 0..4000 {
                let k1 = rates(t, &st);
                let k2 = rates(t + h / 2.0, &add(&st, &k1, h / 2.0));
                let k3 = rates(t + h / 2.0, &add(&st, &k2, h / 2.0));
                let k4 = rates(t + h, &add(&st, &k3, h));
                let mut k = [0.0; 4];
                for i in 0..4 {
                    k[i] = (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]) / 6.0;
                }
                st = add(&st, &k, h);
                t += h;
                let signals = c.evaluate(&st, &make(t)).output.signals;
                for (kp, kd, ki, kii, n, pick) in axes {
                    let nu = pick(&signals);
                    let kjw = kp + kd * j + ki / j + kii / (j * j);
                    let want = (kjw * (j * t).exp()).im;
                    // 1e-10 relative to |K(jw)|: RK4 on the integrators (w h <= 0.02, so the
                    // truncation is ~1e-9 of the integral per period, times K_I/|K| < 1) and
                    // round-off over 4000 steps.
                    assert!(
                        (nu - want).abs() < 1e-10 * kjw.norm().max(1.0),
                        "{heave:?} w {w} axis {n} t {t}: {nu} vs {want}"
                    );
                }
            }
        }
    }
}
