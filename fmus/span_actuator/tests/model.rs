//! The adapter through the `fmi2::Model` trait, as the FMI layer drives it.

use fmi2::{InstanceContext, Logger, Model, ModelError, StepOutcome};
use span_actuator::{start, vr, SpanActuator};

const FT: f64 = 0.3048;

fn instance() -> (SpanActuator, Logger) {
    let ctx = InstanceContext {
        instance_name: "a".into(),
        resource_dir: None,
    };
    let log = Logger::default();
    (SpanActuator::instantiate(&ctx, &log).unwrap(), log)
}

fn run_to(m: &mut SpanActuator, log: &Logger, t0: f64, h: f64, n: u32) -> f64 {
    let mut t = t0;
    for _ in 0..n {
        assert_eq!(m.do_step(t, h, log), StepOutcome::Complete);
        t += h;
    }
    t
}

/// The default profile in closed form: smooth 26.8 -> 22.8 ft from 30 s over 60 s.
fn default_profile_m(t: f64) -> f64 {
    let s = ((t - 30.0) / 60.0).clamp(0.0, 1.0);
    26.8 * FT + (22.8 - 26.8) * FT * 0.5 * (1.0 - (std::f64::consts::PI * s).cos())
}

#[test]
fn outputs_are_readable_in_initialisation_mode() {
    let (mut m, log) = instance();
    m.setup_experiment(0.0, None, &log).unwrap();
    m.enter_initialization(&log).unwrap();
    assert_eq!(
        m.get_real(vr::ROTOR_RADIUS).unwrap(),
        start::PROFILE_INITIAL_RADIUS
    );
    assert_eq!(m.get_real(vr::ROTOR_RADIUS_RATE).unwrap(), 0.0);
    // Computed from the current parameters: a new initial radius shows at once.
    m.set_real(vr::PROFILE_INITIAL_RADIUS, 9.0, &log).unwrap();
    assert_eq!(m.get_real(vr::ROTOR_RADIUS).unwrap(), 9.0);
    // A start time inside the ramp gives the profile's value there.
    m.set_real(vr::PROFILE_INITIAL_RADIUS, 26.8 * FT, &log)
        .unwrap();
    m.setup_experiment(60.0, None, &log).unwrap();
    let r = m.get_real(vr::ROTOR_RADIUS).unwrap();
    assert!((r - 24.8 * FT).abs() < 1e-12, "{r}");
}

#[test]
fn default_run_follows_the_analytic_profile() {
    let (mut m, log) = instance();
    m.setup_experiment(0.0, None, &log).unwrap();
    m.exit_initialization(&log).unwrap();
    let mut t = 0.0;
    for _ in 0..1200 {
        assert_eq!(m.do_step(t, 0.1, &log), StepOutcome::Complete);
        t += 0.1;
        let r = m.get_real(vr::ROTOR_RADIUS).unwrap();
        // 1e-12 m: the closed form here and the crate's evaluation differ by rounding only.
        assert!((r - default_profile_m(t)).abs() < 1e-12, "t = {t}: {r}");
        assert_eq!(m.get_real(vr::PROFILE_COMMANDED_RADIUS).unwrap(), r);
    }
    assert_eq!(
        m.get_real(vr::ROTOR_RADIUS).unwrap(),
        start::PROFILE_TARGET_RADIUS
    );
}

#[test]
fn step_command_is_rate_limited() {
    let (mut m, log) = instance();
    m.set_real(vr::PROFILE_DURATION, 0.0, &log).unwrap();
    m.set_real(vr::PROFILE_START_TIME, 1.0, &log).unwrap();
    m.set_real(vr::PROFILE_TARGET_RADIUS, 9.6012, &log).unwrap();
    m.exit_initialization(&log).unwrap();
    let t = run_to(&mut m, &log, 0.0, 0.25, 8); // to t = 2 s: 1 s of travel at 0.1 m/s
    assert!((t - 2.0).abs() < 1e-12);
    let r = m.get_real(vr::ROTOR_RADIUS).unwrap();
    // The steps ending at 1.0, 1.25, 1.5, 1.75 and 2.0 s see the new command (evaluated at
    // each step's end): 5 steps x 0.1 m/s x 0.25 s = 0.125 m moved.
    assert!((r - (8.16864 + 0.125)).abs() < 1e-12, "{r}");
    assert_eq!(m.get_real(vr::ROTOR_RADIUS_RATE).unwrap(), 0.1);
    // Tunable rate: doubled, the next step moves 0.05 m.
    m.set_real(vr::LIMITS_RATE, 0.2, &log).unwrap();
    run_to(&mut m, &log, t, 0.25, 1);
    let r2 = m.get_real(vr::ROTOR_RADIUS).unwrap();
    assert!((r2 - r - 0.05).abs() < 1e-12);
}

#[test]
fn external_command_with_limits() {
    let (mut m, log) = instance();
    m.set_boolean(vr::COMMAND_USE_EXTERNAL, true, &log).unwrap();
    m.exit_initialization(&log).unwrap();
    assert_eq!(m.get_real(vr::ROTOR_RADIUS).unwrap(), start::COMMAND_RADIUS);
    // Beyond the 31.5 ft maximum: clamped; 1.4324 m of travel at 0.1 m/s takes 14.3 s.
    m.set_real(vr::COMMAND_RADIUS, 12.0, &log).unwrap();
    run_to(&mut m, &log, 0.0, 0.5, 40);
    assert_eq!(
        m.get_real(vr::ROTOR_RADIUS).unwrap(),
        start::LIMITS_MAX_RADIUS
    );
    assert_eq!(m.get_real(vr::PROFILE_COMMANDED_RADIUS).unwrap(), 12.0);
    assert_eq!(m.get_real(vr::ROTOR_RADIUS_RATE).unwrap(), 0.0);
    // Within reach of one step (0.0412 m < 0.1 m/s x 0.5 s): exactly the command.
    m.set_real(vr::COMMAND_RADIUS, 9.56, &log).unwrap();
    run_to(&mut m, &log, 20.0, 0.5, 1);
    assert_eq!(m.get_real(vr::ROTOR_RADIUS).unwrap(), 9.56);
}

#[test]
fn non_finite_values_are_refused_and_change_nothing() {
    let (mut m, log) = instance();
    for v in [
        vr::PROFILE_INITIAL_RADIUS,
        vr::PROFILE_TARGET_RADIUS,
        vr::PROFILE_START_TIME,
        vr::PROFILE_DURATION,
        vr::LIMITS_RATE,
        vr::LIMITS_MIN_RADIUS,
        vr::LIMITS_MAX_RADIUS,
        vr::COMMAND_RADIUS,
    ] {
        let before = m.get_real(v).unwrap();
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert!(matches!(
                m.set_real(v, bad, &log),
                Err(ModelError::Error(_))
            ));
        }
        assert_eq!(m.get_real(v).unwrap(), before);
    }
    assert!(m.set_integer(vr::PROFILE_SHAPE, 3, &log).is_err());
    assert_eq!(m.get_integer(vr::PROFILE_SHAPE).unwrap(), 2);
    assert!(m.get_real(999).is_err());
    assert!(m.set_real(vr::ROTOR_RADIUS, 1.0, &log).is_err());
    // Inconsistent limits are caught when the mechanism is built.
    m.set_real(vr::LIMITS_MIN_RADIUS, 10.0, &log).unwrap();
    assert!(m.exit_initialization(&log).is_err());
}

#[test]
fn state_round_trips_and_replays_bit_identically() {
    let (mut m, log) = instance();
    m.set_real(vr::PROFILE_DURATION, 0.0, &log).unwrap();
    m.exit_initialization(&log).unwrap();
    let t = run_to(&mut m, &log, 0.0, 0.7, 45);
    let saved = m.save_state();
    let t_end = run_to(&mut m, &log, t, 0.7, 10);
    let expected = m.get_real(vr::ROTOR_RADIUS).unwrap();

    let (mut fresh, _) = instance();
    fresh.restore_state(&saved).unwrap();
    run_to(&mut fresh, &log, t, 0.7, 10);
    assert_eq!(
        fresh.get_real(vr::ROTOR_RADIUS).unwrap().to_bits(),
        expected.to_bits()
    );
    assert!(t_end > t);
    // Truncated, extended, wrong-version and corrupt bytes are refused.
    assert!(fresh.restore_state(&saved[..saved.len() - 1]).is_err());
    let mut longer = saved.clone();
    longer.push(0);
    assert!(fresh.restore_state(&longer).is_err());
    let mut v = saved.clone();
    v[0] = 99;
    assert!(fresh.restore_state(&v).is_err());
    let mut nan = saved.clone();
    nan[1..9].copy_from_slice(&f64::NAN.to_le_bytes());
    assert!(fresh.restore_state(&nan).is_err());
    let mut flag = saved;
    let last = flag.len() - 1;
    flag[last] = 7;
    assert!(fresh.restore_state(&flag).is_err());
}
