//! The permission table: every one of the 34 functions called in every state.
//!
//! For each (function, state) the test builds a fresh instance, drives it into the state through
//! the C API, calls the function with valid arguments, and checks the outcome against the table
//! written out below (independently of `Function::mask`, which is checked against it as well).
mod common;
use common::*;
use fmi2::types::*;
use fmi2::{ffi, Function, State};
use std::ffi::CStr;
use std::ptr;

/// Allowed states per function, written from the FMI 2.0.4 table (section 4.2.4) and the
/// project's documented choices (see `fmi2::state`).
fn expected_allowed(f: Function) -> &'static [State] {
    use State::*;
    const ALL_BUT_FATAL: &[State] = &[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ];
    const GETTERS: &[State] = &[
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ];
    const SETTERS: &[State] = &[Instantiated, InitializationMode, StepComplete];
    const STATUS: &[State] = &[StepComplete, StepFailed, Terminated, Error];
    match f {
        Function::GetTypesPlatform | Function::GetVersion | Function::Instantiate => &State::ALL,
        Function::FreeInstance => &State::ALL,
        Function::SetDebugLogging | Function::Reset => ALL_BUT_FATAL,
        Function::SetupExperiment | Function::EnterInitializationMode => &[Instantiated],
        Function::ExitInitializationMode => &[InitializationMode],
        Function::Terminate => &[StepComplete, StepFailed],
        Function::GetReal | Function::GetInteger | Function::GetBoolean | Function::GetString => {
            GETTERS
        }
        Function::SetReal | Function::SetInteger | Function::SetBoolean | Function::SetString => {
            SETTERS
        }
        Function::GetFmuState => &[
            Instantiated,
            InitializationMode,
            StepComplete,
            StepFailed,
            Terminated,
        ],
        Function::SetFmuState
        | Function::FreeFmuState
        | Function::SerializedFmuStateSize
        | Function::SerializeFmuState
        | Function::DeSerializeFmuState => ALL_BUT_FATAL,
        Function::GetDirectionalDerivative => GETTERS,
        Function::SetRealInputDerivatives => SETTERS,
        Function::GetRealOutputDerivatives => STATUS,
        Function::DoStep => &[StepComplete],
        Function::CancelStep => &[],
        Function::GetStatus
        | Function::GetRealStatus
        | Function::GetIntegerStatus
        | Function::GetBooleanStatus
        | Function::GetStringStatus => STATUS,
    }
}

/// The status a call with valid arguments returns where it is allowed.
fn expected_status(f: Function) -> fmi2Status {
    match f {
        Function::GetDirectionalDerivative
        | Function::SetRealInputDerivatives
        | Function::GetRealOutputDerivatives => fmi2Status::Error,
        Function::GetStatus | Function::GetIntegerStatus | Function::GetStringStatus => {
            fmi2Status::Discard
        }
        _ => fmi2Status::Ok,
    }
}

/// A fresh instance in `state`, driven there through the C API only.
fn instance_in(state: State) -> Fmu<Lag> {
    let fmu = Fmu::<Lag>::new("perm");
    let init = |fmu: &Fmu<Lag>| fmu.init(0.0);
    match state {
        State::Instantiated => {}
        State::InitializationMode => {
            assert_eq!(fmu.setup(0.0), fmi2Status::Ok);
            assert_eq!(fmu.enter(), fmi2Status::Ok);
        }
        State::StepComplete => init(&fmu),
        State::StepFailed => {
            assert_eq!(fmu.set_integer(vr::FAIL_AT, 1), fmi2Status::Ok);
            init(&fmu);
            assert_eq!(fmu.step(0.0, 0.1), fmi2Status::Discard);
        }
        State::Terminated => {
            init(&fmu);
            assert_eq!(fmu.terminate(), fmi2Status::Ok);
        }
        State::Error => {
            assert_eq!(
                fmu.set_boolean(vr::ERROR_ON_STEP, FMI2_TRUE),
                fmi2Status::Ok
            );
            init(&fmu);
            assert_eq!(fmu.step(0.0, 0.1), fmi2Status::Error);
        }
        State::Fatal => {
            FAIL_INSTANTIATE.with(|f| f.set(true));
            let s = fmu.reset();
            FAIL_INSTANTIATE.with(|f| f.set(false));
            assert_eq!(s, fmi2Status::Fatal);
        }
    }
    assert_eq!(fmu.state(), state, "could not reach {state:?}");
    fmu
}

/// A valid FMU-state handle made by another instance (handles are not tied to an instance).
fn fresh_handle(helper: &Fmu<Lag>) -> fmi2FMUstate {
    helper.get_state()
}

/// Call `f` on `fmu` with valid arguments; `None` for the functions without a status.
fn call(f: Function, fmu: &Fmu<Lag>, helper: &Fmu<Lag>) -> Option<fmi2Status> {
    let c = fmu.c;
    // Instances in StepComplete here have never stepped: their time is the start time, 0.
    let t = 0.0;
    unsafe {
        Some(match f {
            Function::GetTypesPlatform | Function::GetVersion | Function::Instantiate => {
                unreachable!("no instance needed")
            }
            Function::FreeInstance => return None,
            Function::SetDebugLogging => {
                ffi::set_debug_logging::<Lag>(c, FMI2_TRUE, 0, ptr::null())
            }
            Function::SetupExperiment => {
                ffi::setup_experiment::<Lag>(c, FMI2_FALSE, 0.0, 0.0, FMI2_FALSE, 0.0)
            }
            Function::EnterInitializationMode => ffi::enter_initialization_mode::<Lag>(c),
            Function::ExitInitializationMode => ffi::exit_initialization_mode::<Lag>(c),
            Function::Terminate => ffi::terminate::<Lag>(c),
            Function::Reset => ffi::reset::<Lag>(c),
            Function::GetReal => {
                let mut v = [0.0];
                ffi::get_real::<Lag>(c, [vr::TAU].as_ptr(), 1, v.as_mut_ptr())
            }
            Function::GetInteger => {
                let mut v = [0];
                ffi::get_integer::<Lag>(c, [vr::MODE].as_ptr(), 1, v.as_mut_ptr())
            }
            Function::GetBoolean => {
                let mut v = [0];
                ffi::get_boolean::<Lag>(c, [vr::PANIC_ON_STEP].as_ptr(), 1, v.as_mut_ptr())
            }
            Function::GetString => {
                let mut v = [ptr::null()];
                ffi::get_string::<Lag>(c, [vr::LABEL].as_ptr(), 1, v.as_mut_ptr())
            }
            // An input: settable in every state where fmi2SetXXX is allowed at all.
            Function::SetReal => ffi::set_real::<Lag>(c, [vr::U].as_ptr(), 1, [0.5].as_ptr()),
            // Tunable parameters: likewise.
            Function::SetInteger => {
                ffi::set_integer::<Lag>(c, [vr::MODE].as_ptr(), 1, [2].as_ptr())
            }
            Function::SetBoolean => {
                ffi::set_boolean::<Lag>(c, [vr::PANIC_ON_STEP].as_ptr(), 1, [0].as_ptr())
            }
            Function::SetString => {
                let s = c"renamed";
                ffi::set_string::<Lag>(c, [vr::LABEL].as_ptr(), 1, [s.as_ptr()].as_ptr())
            }
            Function::GetFmuState => {
                let mut s: fmi2FMUstate = ptr::null_mut();
                let st = ffi::get_fmu_state::<Lag>(c, &mut s);
                helper.free_state(s);
                st
            }
            Function::SetFmuState => {
                let s = fresh_handle(helper);
                let st = ffi::set_fmu_state::<Lag>(c, s);
                helper.free_state(s);
                st
            }
            Function::FreeFmuState => {
                let mut s = fresh_handle(helper);
                ffi::free_fmu_state::<Lag>(c, &mut s)
            }
            Function::SerializedFmuStateSize => {
                let s = fresh_handle(helper);
                let mut n = 0;
                let st = ffi::serialized_fmu_state_size::<Lag>(c, s, &mut n);
                helper.free_state(s);
                st
            }
            Function::SerializeFmuState => {
                let s = fresh_handle(helper);
                let bytes = helper.serialize(s);
                let mut buf = vec![0u8; bytes.len()];
                let st = ffi::serialize_fmu_state::<Lag>(c, s, buf.as_mut_ptr().cast(), buf.len());
                helper.free_state(s);
                st
            }
            Function::DeSerializeFmuState => {
                let s = fresh_handle(helper);
                let bytes = helper.serialize(s);
                helper.free_state(s);
                let mut out: fmi2FMUstate = ptr::null_mut();
                let st = ffi::de_serialize_fmu_state::<Lag>(
                    c,
                    bytes.as_ptr().cast(),
                    bytes.len(),
                    &mut out,
                );
                helper.free_state(out);
                st
            }
            Function::GetDirectionalDerivative => {
                let mut dv = [0.0];
                ffi::get_directional_derivative::<Lag>(
                    c,
                    [vr::Y].as_ptr(),
                    1,
                    [vr::U].as_ptr(),
                    1,
                    [1.0].as_ptr(),
                    dv.as_mut_ptr(),
                )
            }
            Function::SetRealInputDerivatives => ffi::set_real_input_derivatives::<Lag>(
                c,
                [vr::U].as_ptr(),
                1,
                [1].as_ptr(),
                [0.0].as_ptr(),
            ),
            Function::GetRealOutputDerivatives => {
                let mut v = [0.0];
                ffi::get_real_output_derivatives::<Lag>(
                    c,
                    [vr::Y].as_ptr(),
                    1,
                    [1].as_ptr(),
                    v.as_mut_ptr(),
                )
            }
            Function::DoStep => ffi::do_step::<Lag>(c, t, 0.1, FMI2_FALSE),
            Function::CancelStep => ffi::cancel_step::<Lag>(c),
            Function::GetStatus => {
                let mut v = fmi2Status::Ok;
                ffi::get_status::<Lag>(c, FMI2_DO_STEP_STATUS, &mut v)
            }
            Function::GetRealStatus => {
                let mut v = 0.0;
                ffi::get_real_status::<Lag>(c, FMI2_LAST_SUCCESSFUL_TIME, &mut v)
            }
            Function::GetIntegerStatus => {
                let mut v = 0;
                ffi::get_integer_status::<Lag>(c, FMI2_DO_STEP_STATUS, &mut v)
            }
            Function::GetBooleanStatus => {
                let mut v = 0;
                ffi::get_boolean_status::<Lag>(c, FMI2_TERMINATED, &mut v)
            }
            Function::GetStringStatus => {
                let mut v = ptr::null();
                ffi::get_string_status::<Lag>(c, FMI2_PENDING_STATUS, &mut v)
            }
        })
    }
}

#[test]
fn every_function_in_every_state() {
    let helper = Fmu::<Lag>::new("helper");
    helper.init(0.0);
    let mut cells = 0;
    for f in Function::ALL {
        if matches!(
            f,
            Function::GetTypesPlatform | Function::GetVersion | Function::Instantiate
        ) {
            continue;
        }
        for state in State::ALL {
            let allowed = expected_allowed(f).contains(&state);
            assert_eq!(
                f.allows(state),
                allowed,
                "mask of {} in {state:?}",
                f.name()
            );
            let fmu = instance_in(state);
            fmu.log.clear();
            if f == Function::FreeInstance {
                // Allowed everywhere; it returns nothing, so "no crash, no refusal" is the check.
                unsafe { ffi::free_instance::<Lag>(fmu.c) };
                std::mem::forget(fmu);
                cells += 1;
                continue;
            }
            let status = call(f, &fmu, &helper).expect("has a status");
            let refused = fmu.logged(&[f.name(), "not allowed in state", state.name()]);
            if allowed {
                assert!(
                    !refused,
                    "{} refused in {state:?}: {:?}",
                    f.name(),
                    fmu.errors()
                );
                assert_eq!(
                    status,
                    expected_status(f),
                    "{} in {state:?}: {:?}",
                    f.name(),
                    fmu.errors()
                );
                if status == fmi2Status::Error {
                    assert!(
                        fmu.logged(&[f.name(), "not supported"]),
                        "{:?}",
                        fmu.errors()
                    );
                }
            } else {
                assert_eq!(status, fmi2Status::Error, "{} in {state:?}", f.name());
                assert!(
                    refused,
                    "{} in {state:?} not logged: {:?}",
                    f.name(),
                    fmu.records()
                );
                assert_eq!(fmu.state(), state, "a refused call changed the state");
            }
            cells += 1;
        }
    }
    assert_eq!(cells, 31 * 7);
}

#[test]
fn version_and_platform_need_no_instance() {
    unsafe {
        assert_eq!(
            CStr::from_ptr(ffi::get_version::<Lag>()).to_str(),
            Ok("2.0")
        );
        assert_eq!(
            CStr::from_ptr(ffi::get_types_platform::<Lag>()).to_str(),
            Ok("default")
        );
    }
}

#[test]
fn null_component_is_an_error_everywhere() {
    let c = ptr::null_mut();
    unsafe {
        assert_eq!(ffi::do_step::<Lag>(c, 0.0, 0.1, 0), fmi2Status::Error);
        assert_eq!(ffi::reset::<Lag>(c), fmi2Status::Error);
        assert_eq!(ffi::terminate::<Lag>(c), fmi2Status::Error);
        assert_eq!(ffi::enter_initialization_mode::<Lag>(c), fmi2Status::Error);
        assert_eq!(
            ffi::get_real::<Lag>(c, ptr::null(), 0, ptr::null_mut()),
            fmi2Status::Error
        );
        ffi::free_instance::<Lag>(c);
    }
}
