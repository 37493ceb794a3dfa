//! The FMI 3.0 Co-Simulation functions as generic Rust functions; `export_fmu!` forwards each
//! `fmi3*` C symbol to one of these. They drive the same [`Instance`] and state machine as the
//! FMI 2.0 functions ([`crate::ffi`]): where the two APIs have the same call (terminate, reset,
//! the FMU-state functions, strings) the FMI 2.0 function is called, and the instance names
//! every function by its FMI 3.0 name in the log.
//!
//! What FMI 3.0 adds is refused with fmi3Error and a log line, as its flags in the model
//! description say: no event mode, no intermediate update, no clocks, no Model Exchange or
//! Scheduled Execution, no directional or adjoint derivatives, no variables of the other types
//! (Float32, Int8-UInt64, Binary, Clock).
//!
//! # Safety
//! As [`crate::ffi`]: the master passes pointers as the FMI 3.0 standard describes.
#![allow(clippy::missing_safety_doc)]

use super::types::*;
use super::TIME_VALUE_REFERENCE;
use crate::ffi::{self, c_str, new_instance, slice_in, slice_out, with_instance};
use crate::instance::Instance;
use crate::logging::Logger;
use crate::model::Model;
use crate::state::{Api, Function};
use crate::types::fmi2Status;
use crate::variables::VarType;
use std::ffi::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;
use std::ptr;

fn status(s: fmi2Status) -> fmi3Status {
    // fmi3Status has fmi2Status's codes for OK ... Fatal; the layer never returns Pending.
    s as fmi3Status
}

const ERROR: fmi3Status = fmi2Status::Error as fmi3Status;
const OK: fmi3Status = fmi2Status::Ok as fmi3Status;

// ------------------------------------------------------------------ no instance needed

/// `fmi3GetVersion`: `"3.0"`, a static string.
pub unsafe fn get_version<M: Model>() -> *const c_char {
    VERSION.as_ptr()
}

// ------------------------------------------------------------------ life cycle

/// `fmi3InstantiateCoSimulation`: a new instance of `M`, or NULL. Refused (logged when the master
/// gave a logger): an empty instance name, a token other than `M::GUID`, event mode requested
/// (hasEventMode is false), a model that cannot be built. `resourcePath` is a local folder
/// (FMI 3.0: a path, not a URI); one that does not exist leaves the model without resources.
/// Early return and intermediate variables are not offered, so their arguments are ignored.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_co_simulation<M: Model>(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    _early_return_allowed: fmi3Boolean,
    _required_intermediate_variables: *const fmi3ValueReference,
    _n_required_intermediate_variables: usize,
    instance_environment: fmi3InstanceEnvironment,
    log_message: Option<fmi3LogMessageCallback>,
    _intermediate_update: Option<fmi3IntermediateUpdateCallback>,
) -> fmi3Instance {
    let result = catch_unwind(AssertUnwindSafe(|| {
        let name = c_str(instance_name).unwrap_or("");
        let logger = Logger::new_fmi3(
            log_message,
            instance_environment,
            if name.is_empty() { "?" } else { name },
            logging_on != 0,
        );
        let refuse = |why: &str| {
            logger.error(&format!(
                "fmi3InstantiateCoSimulation: {why}; no instance created"
            ));
            ptr::null_mut()
        };
        if name.is_empty() {
            return refuse("the instance name is NULL, empty or not UTF-8");
        }
        match c_str(instantiation_token) {
            Some(t) if t == M::GUID => {}
            Some(t) => {
                return refuse(&format!(
                    "wrong instantiationToken '{t}'; this FMU's is '{}'",
                    M::GUID
                ))
            }
            None => return refuse("the instantiationToken is NULL or not UTF-8"),
        }
        if event_mode_used != 0 {
            return refuse(
                "eventModeUsed is true, but this FMU has no event mode (hasEventMode false)",
            );
        }
        let location = c_str(resource_path).map(str::to_owned);
        let resource_dir = location
            .as_deref()
            .map(PathBuf::from)
            .filter(|p| p.is_dir());
        if resource_dir.is_none() {
            logger.debug(&format!(
                "fmi3InstantiateCoSimulation: no usable resources folder (resourcePath {})",
                location
                    .as_deref()
                    .map_or("NULL".to_owned(), |l| format!("\"{l}\""))
            ));
        }
        new_instance::<M>(logger, name, location, resource_dir, Api::Fmi3)
    }));
    result.unwrap_or(ptr::null_mut())
}

/// `fmi3InstantiateModelExchange` / `fmi3InstantiateScheduledExecution`: NULL, logged (the FMU
/// is Co-Simulation only).
pub unsafe fn instantiate_other<M: Model>(
    function: &str,
    instance_name: fmi3String,
    instance_environment: fmi3InstanceEnvironment,
    log_message: Option<fmi3LogMessageCallback>,
) -> fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let logger = Logger::new_fmi3(
            log_message,
            instance_environment,
            c_str(instance_name).unwrap_or("?"),
            false,
        );
        logger.error(&format!(
            "{function}: this FMU supports Co-Simulation only; no instance created"
        ));
    }));
    ptr::null_mut()
}

/// `fmi3FreeInstance`.
pub unsafe fn free_instance<M: Model>(instance: fmi3Instance) {
    unsafe { ffi::free_instance::<M>(instance) }
}

/// `fmi3SetDebugLogging`: as fmi2SetDebugLogging.
pub unsafe fn set_debug_logging<M: Model>(
    instance: fmi3Instance,
    logging_on: fmi3Boolean,
    n_categories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    status(unsafe {
        ffi::set_debug_logging::<M>(
            instance,
            i32::from(logging_on != 0),
            n_categories,
            categories,
        )
    })
}

/// `fmi3EnterInitializationMode`: FMI 2.0's fmi2SetupExperiment and
/// fmi2EnterInitializationMode in one call (start time finite, stop time if defined not before
/// it; the tolerance is ignored).
pub unsafe fn enter_initialization_mode<M: Model>(
    instance: fmi3Instance,
    _tolerance_defined: fmi3Boolean,
    _tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    status(with_instance::<M>(
        instance,
        Function::EnterInitializationMode,
        |inst| {
            let setup =
                inst.setup_experiment(start_time, (stop_time_defined != 0).then_some(stop_time));
            if setup > fmi2Status::Warning {
                return setup;
            }
            setup.max(inst.enter_initialization_mode())
        },
    ))
}

/// `fmi3ExitInitializationMode`: without event mode the instance goes to Step Mode.
pub unsafe fn exit_initialization_mode<M: Model>(instance: fmi3Instance) -> fmi3Status {
    status(unsafe { ffi::exit_initialization_mode::<M>(instance) })
}

/// `fmi3Terminate`.
pub unsafe fn terminate<M: Model>(instance: fmi3Instance) -> fmi3Status {
    status(unsafe { ffi::terminate::<M>(instance) })
}

/// `fmi3Reset`.
pub unsafe fn reset<M: Model>(instance: fmi3Instance) -> fmi3Status {
    status(unsafe { ffi::reset::<M>(instance) })
}

// ------------------------------------------------------------------ variable access

/// The value-reference and value arrays of a typed get or set, checked: every variable of the
/// project is a scalar, so `nValues` must equal `nValueReferences`.
macro_rules! arrays {
    ($inst:ident, $f:expr, $vrs:ident, $nvr:ident, $values:ident, $nvalues:ident, $slice:ident) => {{
        if $nvalues != $nvr {
            return $inst.refuse(
                $f,
                &format!(
                    "nValues = {} but nValueReferences = {}: every variable of this FMU is a \
                     scalar",
                    $nvalues, $nvr
                ),
            );
        }
        match (unsafe { slice_in($vrs, $nvr) }, unsafe {
            $slice($values, $nvr)
        }) {
            (Some(v), Some(x)) => (v, x),
            (None, _) => {
                return $inst.refuse(
                    $f,
                    &format!("valueReferences is NULL with nValueReferences = {}", $nvr),
                )
            }
            (_, None) => {
                return $inst.refuse($f, &format!("values is NULL with nValues = {}", $nvalues))
            }
        }
    }};
}

/// One typed get and one typed set of FMI 3.0, each checking its arrays and forwarding to the
/// instance with the model's accessor; the getter also sees the instance's time (for `time`).
macro_rules! typed_access {
    (
        $(#[$get_doc:meta])* $get:ident, $get_f:ident,
        $(#[$set_doc:meta])* $set:ident, $set_f:ident,
        $ty:ident, $c:ty,
        get: |$m:ident, $r:ident, $t:ident| $read:expr,
        set: |$mm:ident, $rr:ident, $v:ident, $log:ident| $write:expr $(,)?
    ) => {
        $(#[$get_doc])*
        pub unsafe fn $get<M: Model>(
            instance: fmi3Instance,
            vrs: *const fmi3ValueReference,
            nvr: usize,
            values: *mut $c,
            n_values: usize,
        ) -> fmi3Status {
            let f = Function::$get_f;
            status(with_instance::<M>(instance, f, |inst| {
                let (vrs, out) = arrays!(inst, f, vrs, nvr, values, n_values, slice_out);
                let $t = inst.time;
                inst.get_values(f, VarType::$ty, vrs, out, |$m: &M, $r| $read)
            }))
        }

        $(#[$set_doc])*
        pub unsafe fn $set<M: Model>(
            instance: fmi3Instance,
            vrs: *const fmi3ValueReference,
            nvr: usize,
            values: *const $c,
            n_values: usize,
        ) -> fmi3Status {
            let f = Function::$set_f;
            status(with_instance::<M>(instance, f, |inst| {
                let (vrs, values) = arrays!(inst, f, vrs, nvr, values, n_values, slice_in);
                inst.set_values(f, VarType::$ty, vrs, values, |$mm: &mut M, $rr, $v, $log| {
                    $write
                })
            }))
        }
    };
}

typed_access!(
    /// `fmi3GetFloat64`: the model's Real variables, and `time` (value reference
    /// [`TIME_VALUE_REFERENCE`]) as the instance's current time.
    get_float64, GetReal,
    /// `fmi3SetFloat64`: the FMI 2.0 write rules (a refused write changes nothing); `time` is
    /// never set.
    set_float64, SetReal,
    Real, fmi3Float64,
    get: |m, r, t| if r == TIME_VALUE_REFERENCE { Ok(t) } else { m.get_real(r) },
    set: |m, r, v, log| m.set_real(r, v, log),
);

typed_access!(
    /// `fmi3GetInt32`.
    get_int32, GetInteger,
    /// `fmi3SetInt32`.
    set_int32, SetInteger,
    Integer, fmi3Int32,
    get: |m, r, _t| m.get_integer(r),
    set: |m, r, v, log| m.set_integer(r, v, log),
);

typed_access!(
    /// `fmi3GetBoolean` (written as `fmi3True` / `fmi3False`).
    get_boolean, GetBoolean,
    /// `fmi3SetBoolean` (any non-zero byte is true).
    set_boolean, SetBoolean,
    Boolean, fmi3Boolean,
    get: |m, r, _t| m.get_boolean(r).map(|b| if b { FMI3_TRUE } else { FMI3_FALSE }),
    set: |m, r, v, log| m.set_boolean(r, v != 0, log),
);

/// `fmi3GetString`: the strings stay valid until the instance's next fmi3GetString.
pub unsafe fn get_string<M: Model>(
    instance: fmi3Instance,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3String,
    n_values: usize,
) -> fmi3Status {
    let f = Function::GetString;
    status(with_instance::<M>(instance, f, |inst| {
        let (vrs, out) = arrays!(inst, f, vrs, nvr, values, n_values, slice_out);
        inst.get_strings(vrs, out)
    }))
}

/// `fmi3SetString`: a NULL or non-UTF-8 string is refused.
pub unsafe fn set_string<M: Model>(
    instance: fmi3Instance,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3String,
    n_values: usize,
) -> fmi3Status {
    if n_values != nvr {
        let f = Function::SetString;
        return status(unsafe {
            with_instance::<M>(instance, f, |inst| {
                inst.refuse(
                    f,
                    &format!("nValues = {n_values} but nValueReferences = {nvr}: every variable of this FMU is a scalar"),
                )
            })
        });
    }
    status(unsafe { ffi::set_string::<M>(instance, vrs, nvr, values) })
}

// ------------------------------------------------------------------ FMU state (as FMI 2.0)

/// `fmi3GetFMUState`: the same image as fmi2GetFMUstate ([`crate::snapshot`]).
pub unsafe fn get_fmu_state<M: Model>(
    instance: fmi3Instance,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    status(unsafe { ffi::get_fmu_state::<M>(instance, state) })
}

/// `fmi3SetFMUState`.
pub unsafe fn set_fmu_state<M: Model>(instance: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    status(unsafe { ffi::set_fmu_state::<M>(instance, state) })
}

/// `fmi3FreeFMUState`.
pub unsafe fn free_fmu_state<M: Model>(
    instance: fmi3Instance,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    status(unsafe { ffi::free_fmu_state::<M>(instance, state) })
}

/// `fmi3SerializedFMUStateSize`.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    instance: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    status(unsafe { ffi::serialized_fmu_state_size::<M>(instance, state, size) })
}

/// `fmi3SerializeFMUState`: the versioned, checksummed image of FMI 2.0.
pub unsafe fn serialize_fmu_state<M: Model>(
    instance: fmi3Instance,
    state: fmi3FMUState,
    serialized_state: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    status(unsafe { ffi::serialize_fmu_state::<M>(instance, state, serialized_state.cast(), size) })
}

/// `fmi3DeserializeFMUState`.
pub unsafe fn deserialize_fmu_state<M: Model>(
    instance: fmi3Instance,
    serialized_state: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    status(unsafe {
        ffi::de_serialize_fmu_state::<M>(instance, serialized_state.cast(), size, state)
    })
}

// ------------------------------------------------------------------ stepping

/// `fmi3DoStep`: as fmi2DoStep. Never asks for event handling and never returns early; after a
/// discarded step `terminateSimulation` says whether the model can go on and `lastSuccessfulTime`
/// where it stopped.
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: Model>(
    instance: fmi3Instance,
    current_communication_point: fmi3Float64,
    communication_step_size: fmi3Float64,
    _no_set_fmu_state_prior_to_current_point: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    let f = Function::DoStep;
    status(with_instance::<M>(instance, f, |inst| {
        if event_handling_needed.is_null()
            || terminate_simulation.is_null()
            || early_return.is_null()
            || last_successful_time.is_null()
        {
            return inst.refuse(
                f,
                "eventHandlingNeeded, terminateSimulation, earlyReturn and lastSuccessfulTime \
                 must not be NULL",
            );
        }
        let s = inst.do_step(current_communication_point, communication_step_size);
        // SAFETY: non-NULL pointers to the master's variables.
        unsafe {
            *event_handling_needed = FMI3_FALSE;
            *early_return = FMI3_FALSE;
            *terminate_simulation = if s == fmi2Status::Discard && inst.terminated {
                FMI3_TRUE
            } else {
                FMI3_FALSE
            };
            *last_successful_time = inst.last_successful_time;
        }
        s
    }))
}

// ------------------------------------------------------------------ not provided

/// `fmi3GetDirectionalDerivative`: refused (providesDirectionalDerivatives is false).
pub unsafe fn get_directional_derivative<M: Model>(instance: fmi3Instance) -> fmi3Status {
    status(unsafe {
        ffi::get_directional_derivative::<M>(
            instance,
            ptr::null(),
            0,
            ptr::null(),
            0,
            ptr::null(),
            ptr::null_mut(),
        )
    })
}

/// `fmi3GetOutputDerivatives`: refused (maxOutputDerivativeOrder is 0).
pub unsafe fn get_output_derivatives<M: Model>(instance: fmi3Instance) -> fmi3Status {
    status(unsafe {
        ffi::get_real_output_derivatives::<M>(
            instance,
            ptr::null(),
            0,
            ptr::null(),
            ptr::null_mut(),
        )
    })
}

/// A function of FMI 3.0 this FMU does not provide: fmi3Error with `why` logged, the instance's
/// state unchanged (as every refusal the layer finds itself).
pub unsafe fn unsupported<M: Model>(
    instance: fmi3Instance,
    function: &str,
    why: &str,
) -> fmi3Status {
    if instance.is_null() {
        return ERROR;
    }
    let inst = instance.cast::<Instance<M>>();
    // Logging is the master's code: a panic there must not unwind into it either.
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `instance` came from `instantiate_co_simulation::<M>`.
        let inst = unsafe { &*inst };
        inst.logger.error(&format!("{function}: {why}"));
    }));
    ERROR
}

/// A typed get or set of a type the FMU has no variable of (Float32, Int8 ... UInt64, Binary,
/// Clock): fmi3OK for an empty call, otherwise refused naming the first value reference.
pub unsafe fn no_variables_of_type<M: Model>(
    instance: fmi3Instance,
    function: &str,
    type_name: &str,
    vrs: *const fmi3ValueReference,
    nvr: usize,
) -> fmi3Status {
    if nvr == 0 && !instance.is_null() {
        return OK;
    }
    let first = unsafe { slice_in(vrs, nvr) }.and_then(|v| v.first().copied());
    let why = match first {
        Some(vr) => format!(
            "no {type_name} variable has value reference {vr} (this FMU's variables are Float64, \
             Int32, Boolean and String)"
        ),
        None => format!("valueReferences is NULL with nValueReferences = {nvr}"),
    };
    unsafe { unsupported::<M>(instance, function, &why) }
}
