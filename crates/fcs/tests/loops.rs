//! Heave PI vs PII, the RPM governor, anti-windup, the outer loop and the discrete step.

mod common;

use common::*;
use fcs::inversion::idx;
use fcs::{Commands, Controller, Gains, HeaveCompensator, Inputs, InversionModel, Options};

fn controller(p: &Plant, options: Options) -> Controller {
    let model = InversionModel::from_linear_model(&p.linear_model()).unwrap();
    Controller::new(model, Gains::default(), options).unwrap()
}

fn zero_loop() -> Loop {
    Loop {
        dx: Default::default(),
        dh_m: 0.0,
        ctrl: Default::default(),
    }
}

/// Final altitude increment under a disturbance ramping to `d_w` m/s^2 (body w, down) between
/// 30 and 90 s, then held: the unmodelled thrust change of a morph.
fn final_altitude_error(heave: HeaveCompensator, d_w: f64) -> f64 {
    let p = cruise_plant();
    let c = controller(
        &p,
        Options {
            heave,
            outer_loop: false,
            ..Options::default()
        },
    );
    let env = |t: f64| {
        let s = ((t - 30.0) / 60.0).clamp(0.0, 1.0);
        (Commands::default(), p.radius0_m, d_w * s)
    };
    let mut l = zero_loop();
    let h = 0.01;
    let mut t = 0.0;
    for _ in 0..50_000 {
        l = rk4_step(&p, &c, &l, t, h, &env);
        t += h;
    }
    l.dh_m
}

#[test]
fn pi_keeps_a_steady_altitude_error_and_pii_removes_it() {
    // Final value theorem on the heave error dynamics with exact inversion:
    // altitude error Z(s) = -D(s) K-loop: PI  -> Z(s) = -D / (s^2 + K_P s + K_I),
    //                                     PII -> Z(s) = -D s / (s^3 + K_P s^2 + K_I s + K_II).
    // For a disturbance that settles to a constant d (a step at the end), PI leaves
    // dh = -d / K_I and PII leaves 0.
    let d_w = 0.2;
    let ki = Gains::default().heave_pi.ki;
    let pi = final_altitude_error(HeaveCompensator::Pi, d_w);
    let pii = final_altitude_error(HeaveCompensator::Pii, d_w);
    println!(
        "final altitude error: PI {pi} m (theory {}), PII {pii} m",
        -d_w / ki
    );
    // 1e-6 m: 410 s after the ramp the slowest closed-loop mode (0.1 1/s for the PII,
    // plus the coupled roll/pitch corrections) has decayed by e^-41.
    assert!((pi - (-d_w / ki)).abs() < 1e-6, "PI: {pi}");
    assert!(pii.abs() < 1e-6, "PII: {pii}");
}

/// Final (altitude increment, V_Z increment) under a disturbance ramping without end,
/// `d_w = a t` (body w, down), from t = 0.
fn under_pure_ramp(heave: HeaveCompensator, a: f64) -> (f64, f64) {
    let p = cruise_plant();
    let c = controller(
        &p,
        Options {
            heave,
            outer_loop: false,
            ..Options::default()
        },
    );
    let env = |t: f64| (Commands::default(), p.radius0_m, a * t);
    let mut l = zero_loop();
    let (h, mut t) = (0.01, 0.0);
    for _ in 0..40_000 {
        l = rk4_step(&p, &c, &l, t, h, &env);
        t += h;
    }
    let vz = measure(&p, &l.dx, l.dh_m, p.radius0_m).ground_speed_vertical_m_per_s;
    (l.dh_m, vz)
}

#[test]
fn on_a_pure_ramp_pi_drifts_and_pii_keeps_a_bounded_error() {
    // Final value theorem with D(s) = a / s^2: PI gives V_Z -> -a / K_I (the altitude error
    // grows without bound), PII gives dh -> -a / K_II and V_Z -> 0.
    let a = 0.002;
    let g = Gains::default();
    let (_, vz_pi) = under_pure_ramp(HeaveCompensator::Pi, a);
    let (dh_pii, vz_pii) = under_pure_ramp(HeaveCompensator::Pii, a);
    println!(
        "pure ramp: PI V_Z {vz_pi} (theory {}), PII dh {dh_pii} (theory {})",
        -a / g.heave_pi.ki,
        -a / g.heave_pii.kii
    );
    // 1e-6: 400 s against a slowest closed-loop time constant of 10 s (PII) or 2 s (PI).
    assert!((vz_pi - (-a / g.heave_pi.ki)).abs() < 1e-6, "{vz_pi}");
    assert!((dh_pii - (-a / g.heave_pii.kii)).abs() < 1e-6, "{dh_pii}");
    assert!(vz_pii.abs() < 1e-6, "{vz_pii}");
}

#[test]
fn governor_rejects_a_torque_step_with_the_pi_dynamics() {
    // One-state rotor plant: Omega' = b (throttle - trim) - d for t > 0 (a load torque step per
    // rotor inertia). With throttle = trim + K_P e + K_I int e, e = -dOmega, the closed form is
    // dOmega(s) = -d / (s^2 + b K_P s + b K_I): dOmega(t) = -d/omega_d e^(-zeta omega_n t) sin(omega_d t).
    let p = cruise_plant();
    let c = controller(&p, Options::default());
    let g = Gains::default().governor;
    let (b, d) = (0.6, 0.5);
    let wn = (b * g.ki_pct_per_rad).sqrt();
    let zeta = b * g.kp_pct_per_rad_per_s / (2.0 * wn);
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    let closed = |t: f64| -d / wd * (-zeta * wn * t).exp() * (wd * t).sin();
    let trim = trim_sticks();
    let base = inputs(&p, &zero_loop(), Commands::default(), p.radius0_m);

    // Continuous: RK4 on [dOmega, controller states].
    let rate = |s: &fcs::ControllerState, dw: f64| {
        let mut i = base;
        i.measurements.omega_rad_per_s = OMEGA_REF + dw;
        let ev = c.evaluate(s, &i);
        (
            b * (ev.output.sticks_pct.throttle - trim.throttle) - d,
            ev.rates.governor_int,
        )
    };
    let (mut dw, mut s) = (0.0, fcs::ControllerState::default());
    let h = 1e-3;
    let mut t = 0.0;
    let mut peak = 0.0f64;
    for _ in 0..10_000 {
        let step = |dw0: f64, s0: &fcs::ControllerState, kw: f64, ki: f64, hh: f64| {
            let mut s1 = *s0;
            s1.governor_int += hh * ki;
            (dw0 + hh * kw, s1)
        };
        let k1 = rate(&s, dw);
        let (w2, s2) = step(dw, &s, k1.0, k1.1, h / 2.0);
        let k2 = rate(&s2, w2);
        let (w3, s3) = step(dw, &s, k2.0, k2.1, h / 2.0);
        let k3 = rate(&s3, w3);
        let (w4, s4) = step(dw, &s, k3.0, k3.1, h);
        let k4 = rate(&s4, w4);
        dw += h / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
        s.governor_int += h / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
        t += h;
        peak = peak.max(dw.abs());
        // 1e-9 rad/s: RK4 truncation at h = 1 ms on a 1.7 rad/s loop.
        assert!(
            (dw - closed(t)).abs() < 1e-9,
            "t {t}: {dw} vs {}",
            closed(t)
        );
    }
    assert!(peak > 0.1);

    // Discrete, as in the FMU (h = 10 ms, throttle held over the step, the plant integrated
    // exactly for the held throttle): the hold adds about h/2 of delay, so the response
    // stays within 2 % of the peak of the closed form (h/2 * omega_n ~ 0.9 % phase).
    let mut c = controller(&p, Options::default());
    let (h, mut dw, mut t) = (0.01, 0.0, 0.0);
    for _ in 0..1000 {
        let mut i = base;
        i.measurements.omega_rad_per_s = OMEGA_REF + dw;
        let out = c.step(&i, h).unwrap().output;
        dw += h * (b * (out.sticks_pct.throttle - trim.throttle) - d);
        t += h;
        assert!(
            (dw - closed(t)).abs() < 0.02 * peak,
            "t {t}: {dw} vs {}",
            closed(t)
        );
    }
}

/// A 0.5 rad roll command held for 6 s, then released to zero, with the sticks limited to
/// 42..58 % (trim 50 %): the roll acceleration the filter asks for needs more lateral stick than
/// the 8 % left, so the stick saturates and the roll integrator sees a persistent error. Returns (overshoot past zero after the release, whether the stick
/// saturated, peak |roll integral|).
fn roll_overshoot(anti_windup: bool) -> (f64, bool, f64) {
    let p = cruise_plant();
    let c = controller(
        &p,
        Options {
            outer_loop: false,
            anti_windup,
            stick_min_pct: 42.0,
            stick_max_pct: 58.0,
            ..Options::default()
        },
    );
    let env = |t: f64| {
        (
            Commands {
                phi_rad: if t < 6.0 { 0.5 } else { 0.0 },
                ..Commands::default()
            },
            p.radius0_m,
            0.0,
        )
    };
    let mut l = zero_loop();
    let (h, mut t) = (1e-3, 0.0);
    let mut saturated = false;
    let mut overshoot = 0.0f64;
    let mut peak_int = 0.0f64;
    for _ in 0..40_000 {
        let i: Inputs = inputs(&p, &l, env(t).0, p.radius0_m);
        saturated |= c.evaluate(&l.ctrl, &i).output.saturated.lateral;
        l = rk4_step(&p, &c, &l, t, h, &env);
        t += h;
        if t > 6.0 {
            overshoot = overshoot.max(-l.dx[idx::PHI]);
        }
        peak_int = peak_int.max(l.ctrl.roll_int.abs());
    }
    // Back at trim in both cases.
    if anti_windup {
        // With anti-windup the roll is back at trim 34 s after the release.
        assert!(l.dx[idx::PHI].abs() < 1e-3, "{}", l.dx[idx::PHI]);
    }
    (overshoot, saturated, peak_int)
}

#[test]
fn anti_windup_bounds_the_overshoot_after_saturation() {
    let (with, sat_with, int_with) = roll_overshoot(true);
    let (without, sat_without, int_without) = roll_overshoot(false);
    println!("overshoot after release: with anti-windup {with} rad (peak int {int_with}), without {without} rad (peak int {int_without})");
    assert!(sat_with && sat_without, "the test must saturate the stick");
    assert!(int_with < int_without, "{int_with} vs {int_without}");
    assert!(with < 0.5 * without, "{with} vs {without}");
}

#[test]
fn outer_loop_tracks_ground_speed_and_holds_position() {
    let p = cruise_plant();
    let c = controller(&p, Options::default());
    // 2 m/s forward for 40 s, then back to zero; 1 m/s right.
    let env = |t: f64| {
        (
            Commands {
                ground_speed_longitudinal_m_per_s: if t < 40.0 { 2.0 } else { 0.0 },
                ground_speed_lateral_m_per_s: 1.0,
                ..Commands::default()
            },
            p.radius0_m,
            0.0,
        )
    };
    let mut l = zero_loop();
    let (h, mut t) = (2e-3, 0.0);
    let mut min_theta = 0.0f64;
    let mut at_40 = (0.0, 0.0);
    for _ in 0..40_000 {
        l = rk4_step(&p, &c, &l, t, h, &env);
        t += h;
        min_theta = min_theta.min(l.dx[idx::THETA]);
        if (t - 40.0).abs() < h / 2.0 {
            let m = measure(&p, &l.dx, 0.0, p.radius0_m);
            at_40 = (
                m.ground_speed_longitudinal_m_per_s - p.x0[idx::U],
                m.ground_speed_lateral_m_per_s,
            );
        }
    }
    let m = measure(&p, &l.dx, 0.0, p.radius0_m);
    println!(
        "V_X at 40 s {:?}, final V_X {}, V_Y {}",
        at_40,
        m.ground_speed_longitudinal_m_per_s - p.x0[idx::U],
        m.ground_speed_lateral_m_per_s
    );
    // Forward speed command: nose down (B_TRC sign: u' = -g theta).
    assert!(min_theta < -0.01);
    // 2 % of the command: after 40 s (16 filter time constants) the PI has removed the
    // steady error; what remains is the slowly decaying integrator mode (s + 0.4)^2.
    assert!((at_40.0 - 2.0).abs() < 0.04, "{at_40:?}");
    assert!((at_40.1 - 1.0).abs() < 0.02, "{at_40:?}");
    // Final: V_X back at trim, V_Y at its command (within 1 mm/s after 40 s more).
    assert!((m.ground_speed_longitudinal_m_per_s - p.x0[idx::U]).abs() < 1e-3);
    assert!((m.ground_speed_lateral_m_per_s - 1.0).abs() < 1e-3);
}

#[test]
fn discrete_step_stays_close_to_the_reference() {
    // The FMU's path: output from the inputs at the step's start, held over h = 10 ms, the
    // plant integrated with RK4 sub-steps. The hold is a delay of about h/2 in a loop whose
    // fastest pole is 2.5 rad/s, so the error stays around h/2 * max|r'| of the reference.
    let p = cruise_plant();
    let mut c = controller(
        &p,
        Options {
            outer_loop: false,
            ..Options::default()
        },
    );
    let cmd = Commands {
        phi_rad: 0.1,
        ..Commands::default()
    };
    let (h, mut t) = (0.01, 0.0);
    let mut dx = nalgebra::SVector::<f64, 8>::zeros();
    let mut worst = 0.0f64;
    for _ in 0..800 {
        let i = Inputs {
            measurements: measure(&p, &dx, 0.0, p.radius0_m),
            trim: trim_sticks(),
            commands: cmd,
            ..Inputs::default()
        };
        let out = c.step(&i, h).unwrap().output;
        let n = 10;
        let hh = h / n as f64;
        for _ in 0..n {
            let f = |x: &nalgebra::SVector<f64, 8>| {
                plant_rate(&p, x, &out.sticks_pct, p.radius0_m, 0.0)
            };
            let k1 = f(&dx);
            let k2 = f(&(dx + k1 * (hh / 2.0)));
            let k3 = f(&(dx + k2 * (hh / 2.0)));
            let k4 = f(&(dx + k3 * hh));
            dx += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (hh / 6.0);
        }
        t += h;
        worst = worst.max((dx[idx::PHI] - 0.1 * second_order_step(2.5, 0.8, t)).abs());
    }
    // max r' of a 0.1 rad step through (2.5 rad/s, 0.8) is about 0.1 rad/s: h/2 * r' = 5e-4 rad;
    // allow 4x for the controller's own one-sample look-back on the derivative term.
    println!("worst roll error with h = 10 ms: {worst} rad");
    assert!(worst < 2e-3, "{worst}");
    assert!((dx[idx::PHI] - 0.1).abs() < 1e-3);
}
