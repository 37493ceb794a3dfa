//! The adapter through the `fmi2::Model` trait, as the FMI layer drives it.

use fcs::Sticks;
use std::path::PathBuf;

use dynamic_inversion_fcs::{
    start, vr, DynamicInversionFcs, SCHEDULE_FILE, STUDY_40KT_FILE, STUDY_HOVER_FILE,
};
use fcs::{Controller, Gains, Inputs, InversionModel, Options, ScheduleFile};
use fmi2::{InstanceContext, Logger, Model, ModelError, StepOutcome};
use lti::{DMatrix, InputGroup, LinearModel, OperatingPoint, Signal};

const U0: f64 = 20.6;

/// A known 8-state model (40 kt-like, level trim): kinematic attitude rows, damping and
/// cross-coupling, controls per %.
fn known_model() -> LinearModel {
    let names = ["u", "v", "w", "p", "q", "r", "phi", "theta"];
    let states = names.iter().map(|n| Signal::new(*n, "-")).collect();
    let mut a = DMatrix::zeros(8, 8);
    for (i, j, v) in [
        (0, 0, -0.02),
        (0, 7, -9.80665),
        (1, 1, -0.05),
        (1, 5, -U0),
        (1, 6, 9.80665),
        (2, 2, -0.7),
        (2, 4, U0),
        (3, 3, -3.5),
        (3, 4, -1.9),
        (3, 1, -0.06),
        (4, 3, 0.6),
        (4, 4, -1.1),
        (4, 0, 0.012),
        (5, 5, -0.6),
        (5, 3, -0.25),
        (6, 3, 1.0),
        (7, 4, 1.0),
    ] {
        a[(i, j)] = v;
    }
    let mut b = DMatrix::zeros(8, 4);
    for (i, j, v) in [
        (0, 1, -0.08),
        (1, 0, 0.05),
        (2, 2, -0.25),
        (3, 0, 0.17),
        (3, 3, -0.07),
        (4, 1, -0.045),
        (5, 2, 0.03),
        (5, 3, 0.05),
    ] {
        b[(i, j)] = v;
    }
    let mut b2 = DMatrix::zeros(8, 1);
    b2[(2, 0)] = -1.2;
    b2[(5, 0)] = -0.15;
    let op = OperatingPoint {
        description: "known test model, level 40 kt".into(),
        conditions: Default::default(),
        state_trim: vec![U0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        output_trim: vec![],
    };
    LinearModel::new(states, vec![], a, DMatrix::zeros(0, 8), op)
        .unwrap()
        .with_input_group(InputGroup {
            name: "controls".into(),
            inputs: ["delta_lat", "delta_long", "delta_coll", "delta_ped"]
                .iter()
                .map(|n| Signal::new(*n, "%"))
                .collect(),
            trim: vec![50.0; 4],
            b,
            d: DMatrix::zeros(0, 4),
        })
        .unwrap()
        .with_input_group(InputGroup {
            name: "radius".into(),
            inputs: vec![Signal::new("R_span", "m")],
            trim: vec![8.16864],
            b: b2,
            d: DMatrix::zeros(0, 1),
        })
        .unwrap()
}

/// A fresh scratch folder for one test.
fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "dynamic_inversion_fcs_{name}_{}",
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn instance(resource_dir: Option<PathBuf>) -> (DynamicInversionFcs, Logger) {
    let ctx = InstanceContext {
        instance_name: "fcs".into(),
        resource_dir,
    };
    let log = Logger::default();
    (DynamicInversionFcs::instantiate(&ctx, &log).unwrap(), log)
}

/// An instance with the known model written to `model.file`, initialised.
fn running(name: &str) -> (DynamicInversionFcs, Logger, PathBuf) {
    let dir = scratch(name);
    let path = dir.join("model.json");
    std::fs::write(&path, known_model().to_json().unwrap()).unwrap();
    let (mut m, log) = instance(None);
    m.set_integer(vr::MODEL_INVERSION, 4, &log).unwrap();
    m.set_string(vr::MODEL_FILE, path.to_str().unwrap(), &log)
        .unwrap();
    set_trim_measurements(&mut m, &log);
    m.setup_experiment(0.0, None, &log).unwrap();
    m.enter_initialization(&log).unwrap();
    m.exit_initialization(&log).unwrap();
    (m, log, dir)
}

fn set_trim_measurements(m: &mut DynamicInversionFcs, log: &Logger) {
    m.set_real(vr::BODY_U, U0, log).unwrap();
    m.set_real(vr::AIRSPEED, U0, log).unwrap();
    m.set_real(vr::GROUND_SPEED_LONGITUDINAL, U0, log).unwrap();
    m.set_real(vr::ROTOR_OMEGA, 27.0, log).unwrap();
}

fn err_text(e: ModelError) -> String {
    e.message().to_owned()
}

#[test]
fn start_values_are_the_library_defaults() {
    // The table and the library must agree on the paper's numbers.
    let (m, _) = instance(None);
    let g = Gains::default();
    let o = Options::default();
    for (r, want) in [
        (vr::ROLL_KP, g.roll.kp),
        (vr::ROLL_KD, g.roll.kd),
        (vr::ROLL_KI, g.roll.ki),
        (vr::PITCH_KI, g.pitch.ki),
        (vr::HEAVE_PI_KI, g.heave_pi.ki),
        (vr::HEAVE_PII_KII, g.heave_pii.kii),
        (vr::YAW_KI, g.yaw.ki),
        (vr::YAW_HEADING_GAIN, g.yaw_heading_gain_per_s),
        (vr::GROUND_SPEED_KP, g.ground_speed.kp),
        (vr::GOVERNOR_KC, g.governor.kc),
        (vr::FILTER_ROLL_OMEGA_N, g.filters.roll.omega_n_rad_per_s),
        (vr::FILTER_HEAVE_TAU, g.filters.heave_tau_s),
        (vr::FILTER_YAW_TAU, g.filters.yaw_tau_s),
        (vr::FILTER_GROUND_SPEED_TAU, g.filters.ground_speed_tau_s),
        (vr::GOVERNOR_OMEGA_REF, o.omega_ref_rad_per_s),
        (vr::LIMITS_STICK_MAX, o.stick_max_pct),
    ] {
        assert_eq!(m.get_real(r).unwrap(), want, "vr {r}");
    }
    assert_eq!(m.get_integer(vr::HEAVE_COMPENSATOR).unwrap(), 2);
    assert!(m.get_boolean(vr::OUTER_LOOP_ENABLED).unwrap());
    assert_eq!(m.get_string(vr::MODEL_FILE).unwrap(), "");
    assert_eq!(m.get_integer(vr::MODEL_INVERSION).unwrap(), 1);
    assert!(m.get_boolean(vr::HEALTH_OK).unwrap());
    assert_eq!(m.get_integer(vr::HEALTH_CODE).unwrap(), 0);
}

#[test]
fn outputs_in_initialisation_mode_are_the_trim_sticks() {
    let (mut m, log) = instance(None);
    m.enter_initialization(&log).unwrap();
    assert_eq!(
        m.get_real(vr::STICK_COLLECTIVE).unwrap(),
        start::TRIM_STICK_COLLECTIVE
    );
    m.set_real(vr::TRIM_STICK_COLLECTIVE, 61.5, &log).unwrap();
    assert_eq!(m.get_real(vr::STICK_COLLECTIVE).unwrap(), 61.5);
    assert_eq!(m.get_real(vr::ERROR_PHI).unwrap(), 0.0);
    assert!(!m.get_boolean(vr::SATURATED_THROTTLE).unwrap());
}

#[test]
fn missing_model_file_is_an_error_naming_the_file() {
    let (mut m, log) = instance(None);
    m.set_integer(vr::MODEL_INVERSION, 4, &log).unwrap();
    m.set_string(vr::MODEL_FILE, "/nonexistent/inversion.json", &log)
        .unwrap();
    let e = err_text(m.exit_initialization(&log).unwrap_err());
    assert!(
        e.contains("/nonexistent/inversion.json") && e.contains("cannot be read"),
        "{e}"
    );

    // model.inversion = 4 with an empty model.file.
    let (mut m, log) = instance(None);
    m.set_integer(vr::MODEL_INVERSION, 4, &log).unwrap();
    let e = err_text(m.exit_initialization(&log).unwrap_err());
    assert!(e.contains("model.file is empty"), "{e}");

    // A shipped model and no resources folder: it cannot exist.
    for (choice, file) in [
        (1, SCHEDULE_FILE),
        (2, STUDY_40KT_FILE),
        (3, STUDY_HOVER_FILE),
    ] {
        let (mut m, log) = instance(None);
        m.set_integer(vr::MODEL_INVERSION, choice, &log).unwrap();
        let e = err_text(m.exit_initialization(&log).unwrap_err());
        assert!(e.contains(file) && e.contains("no resources folder"), "{e}");
    }

    // A resources folder that lacks the shipped model.
    let dir = scratch("missing_default");
    let (mut m, log) = instance(Some(dir.clone()));
    let e = err_text(m.exit_initialization(&log).unwrap_err());
    assert!(
        e.contains(&dir.join(SCHEDULE_FILE).display().to_string()),
        "{e}"
    );
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn unknown_model_choice_is_refused_and_nothing_changes() {
    let (mut m, log) = instance(None);
    for bad in [0, 5, -1] {
        let e = err_text(m.set_integer(vr::MODEL_INVERSION, bad, &log).unwrap_err());
        assert!(
            e.contains("model.inversion") && e.contains(&bad.to_string()),
            "{e}"
        );
    }
    assert_eq!(m.get_integer(vr::MODEL_INVERSION).unwrap(), 1);
}

#[test]
fn invalid_model_files_are_errors_with_the_reason() {
    let dir = scratch("invalid");
    let cases: Vec<(&str, String, &str)> = vec![
        ("garbage.json", "not json".into(), "JSON"),
        (
            "six_states.json",
            {
                let m = known_model()
                    .reduce(&["u", "v", "w", "p", "q", "r"], &[], &["phi", "theta"])
                    .unwrap();
                m.to_json().unwrap()
            },
            "8-state",
        ),
        (
            "no_radius.json",
            {
                let mut m = known_model();
                m.input_groups.retain(|g| g.name != "radius");
                m.to_json().unwrap()
            },
            "radius",
        ),
        (
            "singular.json",
            {
                let mut m = known_model();
                m.input_groups[0].b.fill(0.0);
                m.to_json().unwrap()
            },
            "singular",
        ),
    ];
    for (file, text, reason) in cases {
        let path = dir.join(file);
        std::fs::write(&path, text).unwrap();
        let (mut m, log) = instance(None);
        m.set_integer(vr::MODEL_INVERSION, 4, &log).unwrap();
        m.set_string(vr::MODEL_FILE, path.to_str().unwrap(), &log)
            .unwrap();
        let e = err_text(m.exit_initialization(&log).unwrap_err());
        assert!(
            e.contains(file) && e.contains("not usable") && e.contains(reason),
            "{file}: {e}"
        );
    }
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn shipped_models_are_read_from_the_resources_folder() {
    let dir = scratch("default");
    let text = known_model().to_json().unwrap();
    for (choice, file) in [(2, STUDY_40KT_FILE), (3, STUDY_HOVER_FILE)] {
        std::fs::write(dir.join(file), &text).unwrap();
        let (mut m, log) = instance(Some(dir.clone()));
        m.set_integer(vr::MODEL_INVERSION, choice, &log).unwrap();
        m.exit_initialization(&log).unwrap();
    }
    // A relative model.file is looked up in the resources folder.
    std::fs::write(dir.join("own.json"), &text).unwrap();
    let (mut m, log) = instance(Some(dir.clone()));
    m.set_integer(vr::MODEL_INVERSION, 4, &log).unwrap();
    m.set_string(vr::MODEL_FILE, "own.json", &log).unwrap();
    m.exit_initialization(&log).unwrap();
    let _ = std::fs::remove_dir_all(dir);
}

/// A schedule of the known model at two airspeeds and one radius, the second with 1.5 times the
/// control power (so the interpolated inversion differs from either end).
fn known_schedule() -> ScheduleFile {
    let lo = known_model();
    let mut hi = known_model();
    hi.input_groups[0].b *= 1.5;
    ScheduleFile {
        format_version: fcs::schedule::FORMAT_VERSION,
        description: "known test schedule".into(),
        airspeed_m_per_s: vec![0.0, 2.0 * U0],
        radius_m: vec![8.16864],
        models: vec![lo, hi],
        served_radius_m: None,
    }
}

fn set_trim_inputs(m: &mut DynamicInversionFcs, log: &Logger) {
    for r in dynamic_inversion_fcs::TRIM_STATE_INPUTS {
        m.set_real(r, 0.0, log).unwrap();
    }
    m.set_real(vr::TRIM_BODY_U, U0, log).unwrap();
    m.set_real(vr::TRIM_ROTOR_RADIUS, 8.16864, log).unwrap();
    m.set_real(vr::AIRSPEED, U0, log).unwrap();
    m.set_real(vr::ROTOR_RADIUS, 8.16864, log).unwrap();
}

#[test]
fn scheduled_inversion_needs_the_trim_inputs_and_interpolates() {
    let dir = scratch("scheduled");
    std::fs::write(dir.join(SCHEDULE_FILE), known_schedule().to_json().unwrap()).unwrap();

    // Trim state partly connected: refused with the missing inputs named.
    let (mut m, log) = instance(Some(dir.clone()));
    set_trim_measurements(&mut m, &log);
    m.set_real(vr::TRIM_BODY_U, U0, &log).unwrap();
    let e = err_text(m.exit_initialization(&log).unwrap_err());
    assert!(
        e.contains("trim.rotor.radius") && e.contains("trim.body.w") && !e.contains("trim.body.u,"),
        "{e}"
    );
    // Not connected at all: the measurements at initialisation are the operating point.
    let (mut m, log) = instance(Some(dir.clone()));
    set_trim_measurements(&mut m, &log);
    m.exit_initialization(&log).unwrap();
    assert_eq!(m.get_real(vr::TRIM_BODY_U).unwrap(), U0);

    // Connected: the law is the library's with the schedule halfway (airspeed U0 between 0 and
    // 2 U0), about the vehicle's trim; a pitch command moves the sticks as that controller does.
    let (mut m, log) = instance(Some(dir.clone()));
    set_trim_measurements(&mut m, &log);
    set_trim_inputs(&mut m, &log);
    m.set_boolean(vr::OUTER_LOOP_ENABLED, false, &log).unwrap();
    m.set_real(vr::COMMAND_THETA, 0.02, &log).unwrap();
    m.enter_initialization(&log).unwrap();
    m.exit_initialization(&log).unwrap();
    let schedule = fcs::ModelSchedule::from_file(&known_schedule()).unwrap();
    let opts = Options {
        outer_loop: false,
        ..Options::default()
    };
    let mut c = Controller::new(schedule, Gains::default(), opts).unwrap();
    let mut inputs = Inputs::default();
    inputs.measurements.u_m_per_s = U0;
    inputs.measurements.ground_speed_longitudinal_m_per_s = U0;
    inputs.measurements.omega_rad_per_s = 27.0;
    inputs.measurements.radius_m = 8.16864;
    inputs.measurements.airspeed_m_per_s = U0;
    inputs.measurements.altitude_m = start::ALTITUDE;
    inputs.trim_state.u_m_per_s = U0;
    inputs.trim_state.radius_m = 8.16864;
    inputs.commands.theta_rad = 0.02;
    inputs.trim = Sticks::splat(50.0);
    for k in 0..50 {
        let t = f64::from(k) * 0.01;
        assert!(matches!(m.do_step(t, 0.01, &log), StepOutcome::Complete));
        let want = c.step(&inputs, 0.01).unwrap().output.sticks_pct;
        assert_eq!(
            m.get_real(vr::STICK_LONGITUDINAL).unwrap(),
            want.longitudinal
        );
    }
    // The halfway model is neither end's: its longitudinal stick differs from both.
    let ends: Vec<f64> = [0, 1]
        .iter()
        .map(|&k| {
            let model = InversionModel::from_linear_model(&known_schedule().models[k]).unwrap();
            let mut c = Controller::new(model, Gains::default(), opts).unwrap();
            let mut last = 0.0;
            for _ in 0..50 {
                last = c
                    .step(&inputs, 0.01)
                    .unwrap()
                    .output
                    .sticks_pct
                    .longitudinal;
            }
            last
        })
        .collect();
    let mid = m.get_real(vr::STICK_LONGITUDINAL).unwrap();
    assert!(
        (mid - ends[0]).abs() > 1e-6 && (mid - ends[1]).abs() > 1e-6,
        "{mid} {ends:?}"
    );
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn health_reports_a_condition_outside_the_fixed_model() {
    let (mut m, log, dir) = running("health");
    assert!(matches!(m.do_step(0.0, 0.01, &log), StepOutcome::Complete));
    assert!(m.get_boolean(vr::HEALTH_OK).unwrap());
    // 10 kt margin: 20 kt above the model's own airspeed is outside.
    m.set_real(vr::AIRSPEED, U0 + 20.0 * 1852.0 / 3600.0, &log)
        .unwrap();
    assert!(matches!(m.do_step(0.01, 0.01, &log), StepOutcome::Complete));
    assert!(!m.get_boolean(vr::HEALTH_OK).unwrap());
    assert_eq!(m.get_integer(vr::HEALTH_CODE).unwrap(), 3);
    m.set_real(vr::AIRSPEED, U0, &log).unwrap();
    assert!(matches!(m.do_step(0.02, 0.01, &log), StepOutcome::Complete));
    assert_eq!(m.get_integer(vr::HEALTH_CODE).unwrap(), 0);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn fmu_steps_are_the_library_steps() {
    // Same inputs through the adapter and through fcs::Controller directly: identical bits.
    let (mut m, log, dir) = running("steps");
    m.set_real(vr::COMMAND_GROUND_SPEED_LONGITUDINAL, 1.0, &log)
        .unwrap();
    let model = InversionModel::from_linear_model(&known_model()).unwrap();
    let mut c = Controller::new(model, Gains::default(), Options::default()).unwrap();
    let mut inputs = Inputs::default();
    inputs.measurements.u_m_per_s = U0;
    inputs.measurements.ground_speed_longitudinal_m_per_s = U0;
    inputs.measurements.omega_rad_per_s = 27.0;
    inputs.measurements.radius_m = start::ROTOR_RADIUS;
    inputs.measurements.altitude_m = start::ALTITUDE;
    inputs.trim.lateral = 50.0;
    inputs.trim.longitudinal = 50.0;
    inputs.trim.collective = 50.0;
    inputs.trim.pedal = 50.0;
    inputs.trim.throttle = 50.0;
    inputs.commands.ground_speed_longitudinal_m_per_s = 1.0;
    let mut t = 0.0;
    for k in 0..200 {
        // A made-up measured drift so that every path of the law is exercised.
        let q = 0.01 * (0.1 * f64::from(k)).sin();
        m.set_real(vr::BODY_Q, q, &log).unwrap();
        inputs.measurements.q_rad_per_s = q;
        assert_eq!(m.do_step(t, 0.02, &log), StepOutcome::Complete);
        let out = c.step(&inputs, 0.02).unwrap().output;
        t += 0.02;
        for (j, r) in [
            vr::STICK_LATERAL,
            vr::STICK_LONGITUDINAL,
            vr::STICK_COLLECTIVE,
            vr::PEDAL,
            vr::THROTTLE,
        ]
        .into_iter()
        .enumerate()
        {
            assert_eq!(
                m.get_real(r).unwrap().to_bits(),
                out.sticks_pct.into_array()[j].to_bits()
            );
        }
        assert_eq!(
            m.get_real(vr::OUTER_LOOP_THETA_COMMAND).unwrap(),
            out.signals.inner_command.pitch
        );
    }
    // A forward-speed command pitches the nose down.
    assert!(m.get_real(vr::OUTER_LOOP_THETA_COMMAND).unwrap() < 0.0);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn saved_state_replays_bit_identically_and_bad_bytes_are_refused() {
    let (mut m, log, dir) = running("state");
    m.set_real(vr::COMMAND_VERTICAL_SPEED, 1.0, &log).unwrap();
    m.set_real(vr::BODY_W, 0.3, &log).unwrap();
    let mut t = 0.0;
    for _ in 0..50 {
        m.do_step(t, 0.01, &log);
        t += 0.01;
    }
    let bytes = m.save_state();
    let run = |m: &mut DynamicInversionFcs| {
        let mut t = 0.5;
        let mut out = Vec::new();
        for _ in 0..50 {
            m.do_step(t, 0.01, &log);
            t += 0.01;
            out.push(m.get_real(vr::STICK_COLLECTIVE).unwrap().to_bits());
            out.push(m.get_real(vr::THROTTLE).unwrap().to_bits());
        }
        out
    };
    let first = run(&mut m);
    // In a fresh instance (the model file removed: the image carries the model).
    let _ = std::fs::remove_dir_all(&dir);
    let (mut fresh, _) = instance(None);
    fresh.restore_state(&bytes).unwrap();
    assert_eq!(run(&mut fresh), first);
    m.restore_state(&bytes).unwrap();
    assert_eq!(run(&mut m), first);

    assert!(m.restore_state(&bytes[..bytes.len() - 3]).is_err());
    assert!(m.restore_state(&[]).is_err());
    let mut wrong = bytes.clone();
    wrong[0] = 99;
    assert!(m.restore_state(&wrong).is_err());
    let mut longer = bytes.clone();
    longer.push(0);
    assert!(m.restore_state(&longer).is_err());
    // A NaN where a gain is.
    let mut nan = bytes.clone();
    nan[1..9].copy_from_slice(&f64::NAN.to_le_bytes());
    assert!(m.restore_state(&nan).is_err());
}

#[test]
fn parameters_are_checked() {
    let (mut m, log) = instance(None);
    assert!(m.set_integer(vr::HEAVE_COMPENSATOR, 3, &log).is_err());
    m.set_integer(vr::HEAVE_COMPENSATOR, 1, &log).unwrap();
    assert_eq!(m.get_integer(vr::HEAVE_COMPENSATOR).unwrap(), 1);
    assert!(m.set_real(vr::ROLL_KP, f64::NAN, &log).is_err());
    assert!(m.set_real(vr::BODY_U, f64::INFINITY, &log).is_err());

    // Tunable while running; an unusable value is refused and changes nothing.
    let (mut m, log, dir) = running("tunable");
    m.set_real(vr::FILTER_HEAVE_TAU, 3.0, &log).unwrap();
    assert_eq!(m.get_real(vr::FILTER_HEAVE_TAU).unwrap(), 3.0);
    let e = err_text(m.set_real(vr::FILTER_HEAVE_TAU, -1.0, &log).unwrap_err());
    assert!(e.contains("filters.heave.tau"), "{e}");
    assert_eq!(m.get_real(vr::FILTER_HEAVE_TAU).unwrap(), 3.0);
    assert_eq!(m.do_step(0.0, 0.01, &log), StepOutcome::Complete);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn saturation_is_flagged_while_it_lasts() {
    let (mut m, log, dir) = running("saturation");
    // A large sink rate measured: the collective goes to its upper limit.
    m.set_real(vr::GROUND_SPEED_VERTICAL, -30.0, &log).unwrap();
    m.do_step(0.0, 0.01, &log);
    assert!(m.get_boolean(vr::SATURATED_COLLECTIVE).unwrap());
    assert_eq!(m.get_real(vr::STICK_COLLECTIVE).unwrap(), 100.0);
    m.set_real(vr::GROUND_SPEED_VERTICAL, 0.0, &log).unwrap();
    m.do_step(0.01, 0.01, &log);
    assert!(!m.get_boolean(vr::SATURATED_COLLECTIVE).unwrap());
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn heading_hold_is_part_of_the_saved_state() {
    let (mut m, log, dir) = running("heading");
    // Captured at 0.1 rad on the first step with a zero yaw-rate command.
    m.set_real(vr::EULER_PSI, 0.1, &log).unwrap();
    m.do_step(0.0, 0.01, &log);
    let bytes = m.save_state();
    let run = |m: &mut DynamicInversionFcs| {
        m.set_real(vr::EULER_PSI, 0.3, &log).unwrap();
        m.do_step(0.01, 0.01, &log);
        m.get_real(vr::PEDAL).unwrap()
    };
    let held = run(&mut m);
    let _ = std::fs::remove_dir_all(&dir);
    let (mut fresh, _) = instance(None);
    fresh.restore_state(&bytes).unwrap();
    assert_eq!(run(&mut fresh).to_bits(), held.to_bits());
    // A 0.2 rad heading error moves the pedal: a fresh capture at 0.3 rad would not.
    let (mut recaptured, _, dir2) = running("heading2");
    recaptured.set_real(vr::EULER_PSI, 0.3, &log).unwrap();
    recaptured.do_step(0.0, 0.01, &log);
    recaptured.do_step(0.01, 0.01, &log);
    assert!((recaptured.get_real(vr::PEDAL).unwrap() - held).abs() > 1e-6);
    let _ = std::fs::remove_dir_all(dir2);
}
