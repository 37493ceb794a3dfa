//! Get/Set: NULL and zero-length arrays, unknown and mistyped value references, the standard's
//! write rules per state, Boolean truthiness and String lifetimes.
mod common;
use common::*;
use fmi2::types::*;
use fmi2::{ffi, State};
use std::ffi::CStr;
use std::ptr;

#[test]
fn zero_length_calls_accept_null_arrays() {
    let fmu = Fmu::<Lag>::new("z");
    fmu.init(0.0);
    let c = fmu.c;
    let (vrs, n) = (ptr::null(), 0);
    // Get and set of each type: Real, Integer, Boolean, String.
    let statuses = unsafe {
        [
            ffi::get_real::<Lag>(c, vrs, n, ptr::null_mut()),
            ffi::get_integer::<Lag>(c, vrs, n, ptr::null_mut()),
            ffi::get_boolean::<Lag>(c, vrs, n, ptr::null_mut()),
            ffi::get_string::<Lag>(c, vrs, n, ptr::null_mut()),
            ffi::set_real::<Lag>(c, vrs, n, ptr::null()),
            ffi::set_integer::<Lag>(c, vrs, n, ptr::null()),
            ffi::set_boolean::<Lag>(c, vrs, n, ptr::null()),
            ffi::set_string::<Lag>(c, vrs, n, ptr::null()),
        ]
    };
    assert_eq!(statuses, [fmi2Status::Ok; 8]);
    assert!(fmu.errors().is_empty());
}

#[test]
fn null_arrays_with_elements_are_errors() {
    let fmu = Fmu::<Lag>::new("n");
    fmu.init(0.0);
    let vrs = [vr::U];
    let mut out = [0.0];
    unsafe {
        let c = fmu.c;
        assert_eq!(
            ffi::get_real::<Lag>(c, ptr::null(), 1, out.as_mut_ptr()),
            fmi2Status::Error
        );
        assert_eq!(
            ffi::get_real::<Lag>(c, vrs.as_ptr(), 1, ptr::null_mut()),
            fmi2Status::Error
        );
        assert_eq!(
            ffi::set_real::<Lag>(c, vrs.as_ptr(), 1, ptr::null()),
            fmi2Status::Error
        );
        assert_eq!(
            ffi::set_integer::<Lag>(c, ptr::null(), 2, [1, 2].as_ptr()),
            fmi2Status::Error
        );
        assert_eq!(
            ffi::set_string::<Lag>(c, [vr::LABEL].as_ptr(), 1, [ptr::null()].as_ptr()),
            fmi2Status::Error
        );
    }
    assert!(fmu.logged(&["fmi2GetReal", "vr[] is NULL with nvr = 1"]));
    assert!(fmu.logged(&["fmi2GetReal", "value[] is NULL with nvr = 1"]));
    assert!(fmu.logged(&["fmi2SetReal", "value[] is NULL"]));
    assert!(fmu.logged(&["fmi2SetInteger", "vr[] is NULL with nvr = 2"]));
    assert!(fmu.logged(&["fmi2SetString", "value[0] is NULL"]));
    // Refused by the layer: the instance is untouched and still usable.
    assert_eq!(fmu.state(), State::StepComplete);
    assert_eq!(fmu.step(0.0, 0.1), fmi2Status::Ok);
}

#[test]
fn unknown_value_references_are_named() {
    let fmu = Fmu::<Lag>::new("u");
    fmu.init(0.0);
    assert_eq!(fmu.get_real(99), Err(fmi2Status::Error));
    assert!(fmu.logged(&["fmi2GetReal", "no Real variable has value reference 99"]));
    assert_eq!(fmu.set_integer(42, 1), fmi2Status::Error);
    assert!(fmu.logged(&[
        "fmi2SetInteger",
        "no Integer variable has value reference 42"
    ]));
}

#[test]
fn a_value_reference_of_another_type_is_refused() {
    let fmu = Fmu::<Lag>::new("t");
    fmu.init(0.0);
    // Integer 2 is failAt; there is no String 2 and no Boolean 7.
    assert_eq!(fmu.get_string(2), Err(fmi2Status::Error));
    assert!(fmu.logged(&[
        "no String variable has value reference 2",
        "'failAt'",
        "Integer"
    ]));
    assert_eq!(fmu.set_boolean(7, 1), fmi2Status::Error);
    assert!(fmu.logged(&["no Boolean variable has value reference 7", "'y0'", "Real"]));
}

#[test]
fn a_refused_multi_set_writes_nothing() {
    let fmu = Fmu::<Lag>::new("m");
    fmu.init(0.0);
    let vrs = [vr::U, vr::Y];
    let s = unsafe { ffi::set_real::<Lag>(fmu.c, vrs.as_ptr(), 2, [3.0, 4.0].as_ptr()) };
    assert_eq!(s, fmi2Status::Error);
    assert_eq!(
        fmu.get_real(vr::U),
        Ok(0.0),
        "u was written before y was refused"
    );
}

#[test]
fn writes_after_initialisation_follow_the_standard() {
    let fmu = Fmu::<Lag>::new("w");
    fmu.init(0.0);
    // Allowed: input, tunable parameters.
    assert_eq!(fmu.set_real(vr::U, 1.0), fmi2Status::Ok);
    assert_eq!(fmu.set_real(vr::GAIN, 3.0), fmi2Status::Ok);
    assert_eq!(fmu.set_integer(vr::MODE, 2), fmi2Status::Ok);
    assert_eq!(fmu.set_string(vr::LABEL, "tuned"), fmi2Status::Ok);
    // Refused: output, calculated parameter, fixed parameter, constant, local.
    for (v, what) in [
        (vr::Y, "outputs cannot be set"),
        (vr::RATE, "calculated parameters cannot be set"),
        (
            vr::TAU,
            "a fixed parameter (initial exact): it cannot be set in state StepComplete",
        ),
        (vr::TWO, "constants cannot be set"),
        (vr::X, "it cannot be set in state StepComplete"),
    ] {
        fmu.log.clear();
        assert_eq!(fmu.set_real(v, 0.75), fmi2Status::Error, "vr {v}");
        assert!(
            fmu.logged(&["fmi2SetReal", what]),
            "vr {v}: {:?}",
            fmu.errors()
        );
    }
    assert_eq!(fmu.set_integer(vr::STEPS, 5), fmi2Status::Error);
    assert_eq!(fmu.set_boolean(vr::SATURATED, 1), fmi2Status::Error);
    assert_eq!(fmu.set_string(vr::STATUS, "x"), fmi2Status::Error);
    // Nothing changed and the instance is still usable.
    assert_eq!(fmu.get_real(vr::TAU), Ok(0.5));
    assert_eq!(fmu.state(), State::StepComplete);
}

#[test]
fn writes_before_and_during_initialisation() {
    let fmu = Fmu::<Lag>::new("b");
    // Instantiated: exact parameters and inputs; not outputs or calculated values.
    assert_eq!(fmu.set_real(vr::TAU, 2.0), fmi2Status::Ok);
    assert_eq!(fmu.set_real(vr::U, 1.0), fmi2Status::Ok);
    assert_eq!(fmu.set_real(vr::Y, 1.0), fmi2Status::Error);
    assert_eq!(fmu.set_real(vr::RATE, 1.0), fmi2Status::Error);
    assert_eq!(fmu.set_real(vr::X, 1.0), fmi2Status::Error);
    assert_eq!(fmu.setup(0.0), fmi2Status::Ok);
    assert_eq!(fmu.enter(), fmi2Status::Ok);
    // InitializationMode: exact variables and inputs; gets allowed (computed from parameters).
    assert_eq!(fmu.set_real(vr::Y0, 0.25), fmi2Status::Ok);
    assert_eq!(fmu.set_real(vr::TAU, 4.0), fmi2Status::Ok);
    assert_eq!(fmu.get_real(vr::RATE), Ok(0.25));
    assert_eq!(fmu.set_real(vr::Y, 1.0), fmi2Status::Error);
    assert_eq!(fmu.exit(), fmi2Status::Ok);
    assert_eq!(fmu.get_real(vr::Y), Ok(0.25));
}

#[test]
fn get_after_terminate_and_in_error() {
    let fmu = Fmu::<Lag>::new("g");
    fmu.init(0.0);
    assert_eq!(fmu.terminate(), fmi2Status::Ok);
    assert_eq!(fmu.get_real(vr::TAU), Ok(0.5));
    let fmu = Fmu::<Lag>::new("g2");
    fmu.init(0.0);
    assert_eq!(fmu.set_real(vr::U, f64::NAN), fmi2Status::Error);
    assert_eq!(
        fmu.state(),
        State::Error,
        "a model's refusal with Error enters Error"
    );
    assert!(fmu.logged(&["fmi2SetReal", "is not finite", "Error state"]));
    assert_eq!(fmu.get_real(vr::U), Ok(0.0));
}

#[test]
fn model_warnings_and_discards_keep_the_instance_usable() {
    let fmu = Fmu::<Lag>::new("wd");
    assert_eq!(fmu.set_integer(vr::MODE, 7), fmi2Status::Warning);
    assert!(fmu
        .records()
        .iter()
        .any(|r| r.category == "logStatusWarning" && r.message.contains("mode 7 clamped to 2")));
    assert_eq!(fmu.set_real(vr::TAU, -1.0), fmi2Status::Discard);
    assert_eq!(fmu.state(), State::Instantiated);
    fmu.init(0.0);
    assert_eq!(fmu.get_integer(vr::MODE), Ok(2));
    assert_eq!(fmu.get_real(vr::TAU), Ok(0.5));
}

#[test]
fn any_non_zero_boolean_is_true() {
    let fmu = Fmu::<Lag>::new("bool");
    for (raw, expected) in [
        (0, false),
        (1, true),
        (-1, true),
        (2, true),
        (i32::MAX, true),
    ] {
        assert_eq!(
            fmu.set_boolean(vr::TERMINATE_ON_DISCARD, raw),
            fmi2Status::Ok
        );
        fmu.setup(0.0);
        assert_eq!(fmu.enter(), fmi2Status::Ok);
        assert_eq!(
            fmu.get_boolean(vr::TERMINATE_ON_DISCARD),
            Ok(expected),
            "{raw}"
        );
        let mut out = [7];
        let s = unsafe {
            ffi::get_boolean::<Lag>(
                fmu.c,
                [vr::TERMINATE_ON_DISCARD].as_ptr(),
                1,
                out.as_mut_ptr(),
            )
        };
        assert_eq!(s, fmi2Status::Ok);
        assert_eq!(out[0], i32::from(expected), "fmi2True is 1");
        assert_eq!(fmu.reset(), fmi2Status::Ok);
    }
}

#[test]
fn string_pointers_stay_valid_until_the_next_call() {
    let fmu = Fmu::<Lag>::new("s");
    fmu.init(0.0);
    let vrs = [vr::LABEL, vr::STATUS];
    let mut out = [ptr::null(); 2];
    let s = unsafe { ffi::get_string::<Lag>(fmu.c, vrs.as_ptr(), 2, out.as_mut_ptr()) };
    assert_eq!(s, fmi2Status::Ok);
    // A set that changes the label must not have been able to move the strings we hold...
    let label = unsafe { CStr::from_ptr(out[0]) }
        .to_str()
        .unwrap()
        .to_owned();
    let status = unsafe { CStr::from_ptr(out[1]) }
        .to_str()
        .unwrap()
        .to_owned();
    assert_eq!(label, "lag");
    assert_eq!(status, "lag after 0 steps");
    // ...and a later get returns the new value.
    assert_eq!(fmu.set_string(vr::LABEL, "renamed"), fmi2Status::Ok);
    assert_eq!(fmu.get_string(vr::LABEL).as_deref(), Ok("renamed"));
}

#[test]
fn a_string_that_is_not_utf8_is_refused() {
    let fmu = Fmu::<Lag>::new("utf8");
    let bad = [0xffu8, 0xfe, 0];
    let s = unsafe {
        ffi::set_string::<Lag>(
            fmu.c,
            [vr::LABEL].as_ptr(),
            1,
            [bad.as_ptr().cast()].as_ptr(),
        )
    };
    assert_eq!(s, fmi2Status::Error);
    assert!(fmu.logged(&["fmi2SetString", "value[0] is NULL or not UTF-8"]));
    fmu.init(0.0);
    assert_eq!(fmu.get_string(vr::LABEL).as_deref(), Ok("lag"));
}
