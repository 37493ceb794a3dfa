//! The FMU binary: `examples/lag_fmu.rs` built as a cdylib with `export_fmu!`, loaded with
//! dlopen, exports exactly the 34 FMI 2.0 and the 75 FMI 3.0 functions, and works through the
//! C ABI.
mod common;
use common::*;
use fmi2::types::*;
use fmi2_test_logger::LogCollector;
use std::ffi::{c_char, CStr};
use std::path::PathBuf;
use std::ptr;

const FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// Every function of FMI 3.0's `fmi3Functions.h` (the standard's header, in its order).
const FMI3_FUNCTIONS: [&str; 75] = [
    "fmi3GetVersion",
    "fmi3SetDebugLogging",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3EnterEventMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt8",
    "fmi3GetUInt8",
    "fmi3GetInt16",
    "fmi3GetUInt16",
    "fmi3GetInt32",
    "fmi3GetUInt32",
    "fmi3GetInt64",
    "fmi3GetUInt64",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3GetBinary",
    "fmi3GetClock",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt8",
    "fmi3SetUInt8",
    "fmi3SetInt16",
    "fmi3SetUInt16",
    "fmi3SetInt32",
    "fmi3SetUInt32",
    "fmi3SetInt64",
    "fmi3SetUInt64",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3SetBinary",
    "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
    "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives",
    "fmi3DoStep",
    "fmi3ActivateModelPartition",
];

/// `target/<profile>/examples/liblag_fmu.so`, next to this test's `deps/` folder.
fn library() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let profile_dir = exe.parent().unwrap().parent().unwrap();
    let lib = profile_dir.join("examples").join("liblag_fmu.so");
    assert!(
        lib.exists(),
        "{} missing: cargo test builds examples first",
        lib.display()
    );
    lib
}

#[test]
fn exports_exactly_the_34_fmi2_and_75_fmi3_functions() {
    let out = std::process::Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(library())
        .output()
        .expect("nm (binutils) runs");
    assert!(out.status.success());
    let mut names: Vec<String> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2).map(str::to_owned))
        .collect();
    names.sort();
    let mut expected: Vec<String> = FUNCTIONS
        .iter()
        .chain(FMI3_FUNCTIONS.iter())
        .map(|s| (*s).to_owned())
        .collect();
    expected.sort();
    assert_eq!(names, expected);
}

#[test]
fn works_through_the_c_abi() {
    type GetStr = unsafe extern "C" fn() -> *const c_char;
    type Instantiate = unsafe extern "C" fn(
        fmi2String,
        fmi2Type,
        fmi2String,
        fmi2String,
        *const fmi2CallbackFunctions,
        fmi2Boolean,
        fmi2Boolean,
    ) -> fmi2Component;
    type Setup =
        unsafe extern "C" fn(fmi2Component, fmi2Boolean, f64, f64, fmi2Boolean, f64) -> fmi2Status;
    type Comp = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
    type SetReal = unsafe extern "C" fn(fmi2Component, *const u32, usize, *const f64) -> fmi2Status;
    type GetReal = unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut f64) -> fmi2Status;
    type DoStep = unsafe extern "C" fn(fmi2Component, f64, f64, fmi2Boolean) -> fmi2Status;
    type Free = unsafe extern "C" fn(fmi2Component);
    unsafe {
        let lib = libloading::Library::new(library()).unwrap();
        for name in FUNCTIONS {
            assert!(lib.get::<*const ()>(name.as_bytes()).is_ok(), "{name}");
        }
        let version: libloading::Symbol<GetStr> = lib.get(b"fmi2GetVersion").unwrap();
        let platform: libloading::Symbol<GetStr> = lib.get(b"fmi2GetTypesPlatform").unwrap();
        assert_eq!(CStr::from_ptr(version()).to_str(), Ok("2.0"));
        assert_eq!(CStr::from_ptr(platform()).to_str(), Ok("default"));

        let instantiate: libloading::Symbol<Instantiate> = lib.get(b"fmi2Instantiate").unwrap();
        let setup: libloading::Symbol<Setup> = lib.get(b"fmi2SetupExperiment").unwrap();
        let enter: libloading::Symbol<Comp> = lib.get(b"fmi2EnterInitializationMode").unwrap();
        let exit: libloading::Symbol<Comp> = lib.get(b"fmi2ExitInitializationMode").unwrap();
        let set_real: libloading::Symbol<SetReal> = lib.get(b"fmi2SetReal").unwrap();
        let get_real: libloading::Symbol<GetReal> = lib.get(b"fmi2GetReal").unwrap();
        let do_step: libloading::Symbol<DoStep> = lib.get(b"fmi2DoStep").unwrap();
        let free: libloading::Symbol<Free> = lib.get(b"fmi2FreeInstance").unwrap();

        let log = LogCollector::new();
        let cb = callbacks_for(&log);
        let guid = std::ffi::CString::new(GUID).unwrap();
        let c = instantiate(
            c"so".as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            ptr::null(),
            &cb,
            0,
            1,
        );
        assert!(!c.is_null());
        assert_eq!(setup(c, 0, 0.0, 0.0, 0, 0.0), fmi2Status::Ok);
        assert_eq!(enter(c), fmi2Status::Ok);
        assert_eq!(exit(c), fmi2Status::Ok);
        assert_eq!(
            set_real(c, [vr::U].as_ptr(), 1, [1.0].as_ptr()),
            fmi2Status::Ok
        );
        assert_eq!(do_step(c, 0.0, 0.5, 0), fmi2Status::Ok);
        let mut y = [0.0];
        assert_eq!(
            get_real(c, [vr::Y].as_ptr(), 1, y.as_mut_ptr()),
            fmi2Status::Ok
        );
        // Unit step response of the lag (tau = 0.5 s) at t = 0.5 s: 1 - e^-1.
        assert!((y[0] - (1.0 - (-1.0f64).exp())).abs() < 1e-15, "{}", y[0]);
        // A refused call through the C ABI reaches the variadic logger.
        assert_eq!(do_step(c, 7.0, 0.5, 0), fmi2Status::Error);
        assert!(log.contains("fmi2DoStep: communication point 7"));
        free(c);
    }
}
