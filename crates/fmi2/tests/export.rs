//! The FMU binary: `examples/lag_fmu.rs` built as a cdylib with `export_fmu!`, loaded with
//! dlopen, exports exactly the 34 FMI functions, and works through the C ABI.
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
fn exports_exactly_the_34_functions() {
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
    let mut expected: Vec<String> = FUNCTIONS.iter().map(|s| (*s).to_owned()).collect();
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
