//! fmi2DoStep: communication-point tolerance, step sizes, discards with truthful status,
//! model errors, panics, and fmi2Reset.
mod common;
use common::*;
use fmi2::types::*;
use fmi2::{ffi, State};

#[test]
fn drifting_sums_are_accepted() {
    let fmu = Fmu::<Lag>::new("drift");
    fmu.init(0.0);
    // The FMU's time after 0.1 then 0.2 is 0.1 + 0.2 = 0.30000000000000004; a master that
    // computes 3 * 0.1 = 0.30000000000000004 or writes 0.3 must both be accepted.
    assert_eq!(fmu.step(0.0, 0.1), fmi2Status::Ok);
    assert_eq!(fmu.step(0.1, 0.2), fmi2Status::Ok);
    assert_eq!(fmu.step(0.3, 0.1), fmi2Status::Ok, "{:?}", fmu.errors());
    // A long accumulation of 0.001 compared with the exact multiple: off by many ulps.
    let fmu = Fmu::<Lag>::new("drift2");
    fmu.init(0.0);
    let h = 0.001;
    let mut t_sum = 0.0;
    for k in 0..3000 {
        let t_master = f64::from(k) * h;
        assert_eq!(
            fmu.step(t_master, h),
            fmi2Status::Ok,
            "k = {k}: {:?}",
            fmu.errors()
        );
        t_sum += h;
    }
    assert!(
        (t_sum - 3.0_f64).abs() > 1e-14,
        "the sum really drifted: {t_sum}"
    );
    assert_eq!(
        fmu.step(t_sum, h),
        fmi2Status::Ok,
        "the drifting sum itself is accepted too"
    );
    assert_eq!(
        fmu.step(3.0 + h + 2.0 * h * 1e-10, h),
        fmi2Status::Ok,
        "well within 1e-9 relative"
    );
}

#[test]
fn a_real_gap_is_refused() {
    let fmu = Fmu::<Lag>::new("gap");
    fmu.init(0.0);
    assert_eq!(fmu.step(0.0, 0.1), fmi2Status::Ok);
    for t in [0.2, 0.1 + 1e-6, 0.0, f64::NAN, f64::INFINITY] {
        fmu.log.clear();
        assert_eq!(fmu.step(t, 0.1), fmi2Status::Error, "t = {t}");
        assert!(
            fmu.logged(&["fmi2DoStep", "is not the FMU's current time 0.1"]),
            "{t}"
        );
    }
    assert_eq!(
        fmu.state(),
        State::StepComplete,
        "refused before the model: still usable"
    );
    assert_eq!(fmu.step(0.1, 0.1), fmi2Status::Ok);
}

#[test]
fn the_start_time_is_where_stepping_begins() {
    let fmu = Fmu::<Lag>::new("start");
    fmu.init(10.0);
    assert_eq!(fmu.step(0.0, 0.1), fmi2Status::Error);
    assert_eq!(fmu.step(10.0, 0.1), fmi2Status::Ok);
}

#[test]
fn non_positive_or_non_finite_steps_are_refused() {
    let fmu = Fmu::<Lag>::new("h");
    fmu.init(0.0);
    for h in [0.0, -0.1, -0.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        fmu.log.clear();
        assert_eq!(fmu.step(0.0, h), fmi2Status::Error, "h = {h}");
        assert!(
            fmu.logged(&["fmi2DoStep", "must be finite and > 0"]),
            "h = {h}"
        );
    }
    // Any positive step reaches the model, however small or large.
    for h in [1e-12, 1e3] {
        let t = fmu.inst().model().steps;
        let time = fmu.last_successful_time().unwrap();
        assert_eq!(fmu.step(time, h), fmi2Status::Ok);
        assert_eq!(fmu.inst().model().steps, t + 1);
    }
}

#[test]
fn a_discard_reports_the_time_reached_and_the_terminate_request() {
    for terminate in [false, true] {
        let fmu = Fmu::<Lag>::new("discard");
        assert_eq!(fmu.set_integer(vr::FAIL_AT, 2), fmi2Status::Ok);
        assert_eq!(
            fmu.set_boolean(vr::TERMINATE_ON_DISCARD, i32::from(terminate)),
            fmi2Status::Ok
        );
        fmu.init(0.0);
        assert_eq!(fmu.set_real(vr::U, 1.0), fmi2Status::Ok);
        assert_eq!(fmu.step(0.0, 0.4), fmi2Status::Ok);
        assert_eq!(fmu.last_successful_time(), Ok(0.4));
        assert_eq!(fmu.terminated_status(), Ok(false));
        // The model takes half of the second step (0.4 + 0.2) and stops.
        assert_eq!(fmu.step(0.4, 0.4), fmi2Status::Discard);
        assert_eq!(fmu.state(), State::StepFailed);
        let lst = fmu.last_successful_time().unwrap();
        assert!((lst - 0.6).abs() < 1e-15, "{lst}");
        assert_eq!(fmu.terminated_status(), Ok(terminate));
        assert!(fmu
            .records()
            .iter()
            .any(|r| r.category == "logStatusWarning"
                && r.message.contains("stopped at")
                && r.message.contains("failAt reached")));
        // The outputs are those at the time reached: unit step response of the lag (tau = 0.5)
        // at t = 0.6, 1 - e^(-1.2); 1e-15 allows for the two exponentials' round-off.
        let x = fmu.get_real(vr::X).unwrap();
        assert!((x - (1.0 - (-1.2f64).exp())).abs() < 1e-15, "{x}");
        // No further step; terminate and reset are allowed.
        assert_eq!(fmu.step(lst, 0.1), fmi2Status::Error);
        assert_eq!(fmu.terminate(), fmi2Status::Ok);
        assert_eq!(fmu.reset(), fmi2Status::Ok);
    }
}

#[test]
fn other_status_kinds_are_discarded() {
    let fmu = Fmu::<Lag>::new("kinds");
    fmu.init(0.0);
    unsafe {
        let mut s = fmi2Status::Ok;
        assert_eq!(
            ffi::get_status::<Lag>(fmu.c, FMI2_PENDING_STATUS, &mut s),
            fmi2Status::Discard
        );
        assert_eq!(
            ffi::get_status::<Lag>(fmu.c, FMI2_DO_STEP_STATUS, &mut s),
            fmi2Status::Discard
        );
        let mut r = 0.0;
        assert_eq!(
            ffi::get_real_status::<Lag>(fmu.c, FMI2_TERMINATED, &mut r),
            fmi2Status::Discard
        );
        let mut b = 0;
        assert_eq!(
            ffi::get_boolean_status::<Lag>(fmu.c, FMI2_LAST_SUCCESSFUL_TIME, &mut b),
            fmi2Status::Discard
        );
        let mut i = 0;
        assert_eq!(
            ffi::get_integer_status::<Lag>(fmu.c, 77, &mut i),
            fmi2Status::Discard
        );
        let mut p = std::ptr::null();
        assert_eq!(
            ffi::get_string_status::<Lag>(fmu.c, FMI2_PENDING_STATUS, &mut p),
            fmi2Status::Discard
        );
        assert_eq!(
            ffi::get_real_status::<Lag>(fmu.c, FMI2_LAST_SUCCESSFUL_TIME, std::ptr::null_mut()),
            fmi2Status::Error
        );
    }
}

#[test]
fn a_model_error_enters_the_error_state_where_only_get_reset_free_remain() {
    let fmu = Fmu::<Lag>::new("err");
    assert_eq!(fmu.set_boolean(vr::ERROR_ON_STEP, 1), fmi2Status::Ok);
    fmu.init(0.0);
    assert_eq!(fmu.step(0.0, 0.1), fmi2Status::Error);
    assert_eq!(fmu.state(), State::Error);
    assert!(fmu.logged(&[
        "fmi2DoStep",
        "error requested by errorOnStep",
        "Error state"
    ]));
    assert_eq!(fmu.step(0.0, 0.1), fmi2Status::Error);
    assert!(fmu.logged(&["fmi2DoStep", "not allowed in state Error"]));
    assert_eq!(fmu.set_real(vr::U, 1.0), fmi2Status::Error);
    assert_eq!(fmu.terminate(), fmi2Status::Error);
    assert_eq!(fmu.get_real(vr::TAU), Ok(0.5));
    assert_eq!(fmu.reset(), fmi2Status::Ok);
    assert_eq!(fmu.state(), State::Instantiated);
}

#[test]
fn a_panic_in_the_model_is_an_error_and_the_process_survives() {
    let fmu = Fmu::<Lag>::new("panic");
    fmu.init(0.0);
    assert_eq!(fmu.set_boolean(vr::PANIC_ON_STEP, 1), fmi2Status::Ok);
    assert_eq!(fmu.step(0.0, 0.1), fmi2Status::Error);
    assert_eq!(fmu.state(), State::Error);
    assert!(
        fmu.logged(&[
            "fmi2DoStep",
            "panic requested by panicOnStep",
            "Error state"
        ]),
        "{:?}",
        fmu.errors()
    );
    // Still alive: the instance answers, and reset brings it back.
    assert_eq!(fmu.get_boolean(vr::PANIC_ON_STEP), Ok(true));
    assert_eq!(fmu.reset(), fmi2Status::Ok);
    fmu.init(0.0);
    assert_eq!(fmu.step(0.0, 0.1), fmi2Status::Ok);
}

#[test]
fn reset_restores_start_values() {
    let fmu = Fmu::<Lag>::new("reset");
    assert_eq!(fmu.set_real(vr::TAU, 3.0), fmi2Status::Ok);
    assert_eq!(fmu.set_string(vr::LABEL, "changed"), fmi2Status::Ok);
    fmu.init(5.0);
    assert_eq!(fmu.set_real(vr::U, 2.0), fmi2Status::Ok);
    assert_eq!(fmu.step(5.0, 1.0), fmi2Status::Ok);
    assert_eq!(fmu.reset(), fmi2Status::Ok);
    assert_eq!(fmu.state(), State::Instantiated);
    fmu.init(0.0);
    assert_eq!(fmu.get_real(vr::TAU), Ok(0.5));
    assert_eq!(fmu.get_real(vr::U), Ok(0.0));
    assert_eq!(fmu.get_real(vr::X), Ok(0.0));
    assert_eq!(fmu.get_integer(vr::STEPS), Ok(0));
    assert_eq!(fmu.get_string(vr::LABEL).as_deref(), Ok("lag"));
    assert_eq!(fmu.last_successful_time(), Ok(0.0));
    assert_eq!(
        fmu.step(0.0, 0.1),
        fmi2Status::Ok,
        "time restarts at the new start time"
    );
}

#[test]
fn a_reset_that_cannot_rebuild_the_model_is_fatal() {
    let fmu = Fmu::<Lag>::new("fatal");
    fmu.init(0.0);
    FAIL_INSTANTIATE.with(|f| f.set(true));
    let s = fmu.reset();
    FAIL_INSTANTIATE.with(|f| f.set(false));
    assert_eq!(s, fmi2Status::Fatal);
    assert_eq!(fmu.state(), State::Fatal);
    assert!(fmu.logged(&[
        "fmi2Reset",
        "could not be rebuilt",
        "instantiation failure requested"
    ]));
    assert_eq!(fmu.reset(), fmi2Status::Error);
    assert_eq!(fmu.get_real(vr::TAU), Err(fmi2Status::Error));
}

#[test]
fn setup_experiment_refuses_impossible_times() {
    let fmu = Fmu::<Lag>::new("setup");
    unsafe {
        assert_eq!(
            ffi::setup_experiment::<Lag>(fmu.c, 0, 0.0, f64::NAN, 0, 0.0),
            fmi2Status::Error
        );
        assert_eq!(
            ffi::setup_experiment::<Lag>(fmu.c, 0, 0.0, 1.0, 1, 0.5),
            fmi2Status::Error
        );
        assert!(fmu.logged(&["fmi2SetupExperiment", "stop time 0.5"]));
        // Tolerance is ignored; a stop time equal to the start is allowed.
        assert_eq!(
            ffi::setup_experiment::<Lag>(fmu.c, 1, -3.0, 1.0, 1, 1.0),
            fmi2Status::Ok
        );
    }
    assert_eq!(fmu.state(), State::Instantiated);
}
