//! The FMI 3.0 C types the layer uses (`fmi3PlatformTypes.h`, `fmi3FunctionTypes.h`), written by
//! hand. `fmi3Boolean` is C's `bool`: read from the master as a byte (any non-zero value is true),
//! so that a stray value is not undefined behaviour in Rust.
#![allow(non_camel_case_types)]

use std::ffi::{c_char, c_int, c_void};

/// `fmi3Instance`.
pub type fmi3Instance = *mut c_void;
/// `fmi3InstanceEnvironment`: the master's pointer, only handed back to its logger.
pub type fmi3InstanceEnvironment = *mut c_void;
/// `fmi3FMUState`.
pub type fmi3FMUState = *mut c_void;
/// `fmi3ValueReference`, unique across all types in FMI 3.0.
pub type fmi3ValueReference = u32;
/// `fmi3Float64`.
pub type fmi3Float64 = f64;
/// `fmi3Int32`.
pub type fmi3Int32 = i32;
/// `fmi3Boolean` (C `bool`), as the byte the master passes.
pub type fmi3Boolean = u8;
/// `fmi3String`.
pub type fmi3String = *const c_char;
/// `fmi3Byte`.
pub type fmi3Byte = u8;
/// `fmi3Status`, returned as a C `int` (same codes as `fmi2Status`, without Pending).
pub type fmi3Status = c_int;

/// `fmi3LogMessageCallback`.
pub type fmi3LogMessageCallback =
    unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String);
/// `fmi3IntermediateUpdateCallback` (never called: the FMU provides no intermediate update).
pub type fmi3IntermediateUpdateCallback = unsafe extern "C" fn(
    fmi3InstanceEnvironment,
    fmi3Float64,
    fmi3Boolean,
    fmi3Boolean,
    fmi3Boolean,
    fmi3Boolean,
    *mut fmi3Boolean,
    *mut fmi3Float64,
);

/// `fmi3True`.
pub const FMI3_TRUE: fmi3Boolean = 1;
/// `fmi3False`.
pub const FMI3_FALSE: fmi3Boolean = 0;

/// `fmi3Version`, returned by fmi3GetVersion.
pub const VERSION: &std::ffi::CStr = c"3.0";
