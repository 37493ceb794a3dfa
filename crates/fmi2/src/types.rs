//! The FMI 2.0 C types (`fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`), written by hand.
//!
//! Values the master passes in and that C declares as enums (`fmi2Type`, `fmi2StatusKind`) are
//! plain `c_int`s here: an out-of-range value from C must be a refusal, not undefined behaviour.
#![allow(non_camel_case_types)]

use std::ffi::{c_char, c_int, c_uint, c_void};

/// Opaque pointer to an FMU instance (the layer's `Box<Instance<M>>`).
pub type fmi2Component = *mut c_void;
/// Opaque pointer owned by the master, handed back on every logger call.
pub type fmi2ComponentEnvironment = *mut c_void;
/// Opaque pointer to a saved FMU state (the layer's owned byte image).
pub type fmi2FMUstate = *mut c_void;
/// `fmi2ValueReference`: a variable's handle, unique per base type.
pub type fmi2ValueReference = c_uint;
/// `fmi2Real`: a C `double`.
pub type fmi2Real = f64;
/// `fmi2Integer`: a C `int`.
pub type fmi2Integer = c_int;
/// `fmi2True` = 1, `fmi2False` = 0; the layer reads any non-zero value as true.
pub type fmi2Boolean = c_int;
/// `fmi2Char`: a C `char`.
pub type fmi2Char = c_char;
/// `fmi2String`: a NUL-terminated C string, UTF-8 (may be NULL where the standard allows).
pub type fmi2String = *const fmi2Char;
/// `fmi2Byte`: one byte of a serialised FMU state.
pub type fmi2Byte = c_char;

/// `fmi2True`.
pub const FMI2_TRUE: fmi2Boolean = 1;
/// `fmi2False`.
pub const FMI2_FALSE: fmi2Boolean = 0;

/// `fmi2Status`: the result of every status-returning function.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum fmi2Status {
    /// The call succeeded.
    Ok = 0,
    /// The call succeeded, with something the master should know (logged).
    Warning = 1,
    /// The call could not be completed (e.g. a step stopped early); the instance is still usable.
    Discard = 2,
    /// The call failed; the instance can only be reset or freed.
    Error = 3,
    /// The instance is unusable and can only be freed; the layer returns it when fmi2Reset could
    /// not rebuild the model.
    Fatal = 4,
    /// An asynchronous step is running; the layer steps synchronously and never returns it.
    Pending = 5,
}

/// `fmi2Type` as passed to `fmi2Instantiate` (a C enum: read as `c_int`).
pub type fmi2Type = c_int;
/// `fmi2ModelExchange`: refused by this Co-Simulation-only layer.
pub const FMI2_MODEL_EXCHANGE: fmi2Type = 0;
/// `fmi2CoSimulation`.
pub const FMI2_CO_SIMULATION: fmi2Type = 1;

/// `fmi2StatusKind` as passed to the `fmi2Get*Status` functions (a C enum: read as `c_int`).
pub type fmi2StatusKind = c_int;
/// `fmi2DoStepStatus`: the status of the last `fmi2DoStep`.
pub const FMI2_DO_STEP_STATUS: fmi2StatusKind = 0;
/// `fmi2PendingStatus`: the text of a pending step; refused here (steps never return fmi2Pending).
pub const FMI2_PENDING_STATUS: fmi2StatusKind = 1;
/// `fmi2LastSuccessfulTime`: where a discarded step stopped, s.
pub const FMI2_LAST_SUCCESSFUL_TIME: fmi2StatusKind = 2;
/// `fmi2Terminated`: whether the model asks the master to stop.
pub const FMI2_TERMINATED: fmi2StatusKind = 3;

/// `fmi2CallbackLogger`: C-variadic; the layer always calls it with `"%s"` and the text.
pub type fmi2CallbackLogger = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    ...
);
/// `fmi2CallbackAllocateMemory`: calloc-like (count, size); the layer allocates with Rust's
/// allocator and does not call it.
pub type fmi2CallbackAllocateMemory = unsafe extern "C" fn(usize, usize) -> *mut c_void;
/// `fmi2CallbackFreeMemory`: frees what the allocator returned (not called by the layer).
pub type fmi2CallbackFreeMemory = unsafe extern "C" fn(*mut c_void);
/// `fmi2StepFinished`: the callback of asynchronous steps (not called: steps are synchronous).
pub type fmi2StepFinished = unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status);

/// `fmi2CallbackFunctions`. Every member may be NULL in C, hence the `Option`s (same layout as a
/// nullable function pointer).
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct fmi2CallbackFunctions {
    /// The master's logger; NULL: the layer cannot log and refuses to instantiate.
    pub logger: Option<fmi2CallbackLogger>,
    /// The master's allocator (NULL allowed).
    pub allocate_memory: Option<fmi2CallbackAllocateMemory>,
    /// The master's deallocator (NULL allowed).
    pub free_memory: Option<fmi2CallbackFreeMemory>,
    /// Asynchronous step callback (NULL allowed).
    pub step_finished: Option<fmi2StepFinished>,
    /// Handed back as the first argument of every logger call.
    pub component_environment: fmi2ComponentEnvironment,
}

/// `fmi2TypesPlatform` of the standard's default header.
pub const TYPES_PLATFORM: &std::ffi::CStr = c"default";
/// `fmi2Version`.
pub const VERSION: &std::ffi::CStr = c"2.0";
