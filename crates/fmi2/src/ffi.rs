//! The 34 FMI 2.0 functions as generic Rust functions; `export_fmu!` forwards each C symbol to
//! one of these. Here the C arguments are checked (NULL pointers, lengths) and turned into slices;
//! every entry runs inside `catch_unwind`, so a panic never crosses the C boundary.
//!
//! # Safety
//! Every function is `unsafe`: the master must pass pointers as the FMI 2.0 standard describes
//! (`c` returned by [`instantiate`] for the same `M` and not yet freed; arrays of at least the
//! given length, or NULL when the length is 0; NUL-terminated strings). The layer checks what it
//! can (NULL pointers, NULL arrays with a non-zero length, FMU-state handles) and refuses the rest
//! of the contract's breaches it can see with fmi2Error.
#![allow(clippy::missing_safety_doc)]

use crate::instance::{panic_text, Instance};
use crate::logging::{LogCategory, Logger};
use crate::model::{InstanceContext, Model};
use crate::resource;
use crate::snapshot;
use crate::state::{Api, Function, State};
use crate::types::*;
use crate::variables::{VarType, VariableIndex};
use std::ffi::{c_char, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

/// Tag at the start of every FMU-state handle, to refuse pointers that are not one.
const FMU_STATE_TAG: u64 = u64::from_le_bytes(*b"FMI2STAT");

/// What an `fmi2FMUstate` points to: an owned byte image (see [`crate::snapshot`]).
#[repr(C)]
struct FmuState {
    tag: u64,
    image: Vec<u8>,
}

pub(crate) fn c_str<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        // SAFETY: the master passes NUL-terminated strings (FMI 2.0 section 2.1.2).
        unsafe { CStr::from_ptr(p) }.to_str().ok()
    }
}

/// A slice of `n` elements at `p`; never built from NULL. `None` for NULL with `n > 0`.
pub(crate) unsafe fn slice_in<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: the master passes arrays of at least `n` elements.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

pub(crate) unsafe fn slice_out<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: as for `slice_in`; the master does not alias output arrays with inputs.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// Run `body` on the instance after the permission check, inside `catch_unwind`.
pub(crate) unsafe fn with_instance<M: Model>(
    c: fmi2Component,
    f: Function,
    body: impl FnOnce(&mut Instance<M>) -> fmi2Status,
) -> fmi2Status {
    if c.is_null() {
        // No instance, so no logger to explain through.
        return fmi2Status::Error;
    }
    let inst = c.cast::<Instance<M>>();
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `c` came from `instantiate::<M>` and the master calls one function at a time.
        let inst = unsafe { &mut *inst };
        if !f.allows(inst.state) {
            return inst.refuse(
                f,
                &format!(
                    "not allowed in state {} (illegal call sequence)",
                    inst.state.name()
                ),
            );
        }
        // Verbose: every call, by name and state (formatted only when on, into the logger's
        // buffer: no allocation).
        let (name, state) = (inst.fname(f), inst.state.name());
        inst.logger
            .log_fmt(LogCategory::All, format_args!("{name} in state {state}"));
        body(inst)
    }));
    result.unwrap_or_else(|payload| {
        let text = panic_text(payload.as_ref());
        // SAFETY: as above; the panicking borrow has ended.
        let inst = unsafe { &mut *inst };
        inst.state = State::Error;
        inst.logger.error(&format!(
            "{}: internal error (panic: {text}); the instance is now in the Error state",
            inst.fname(f)
        ));
        fmi2Status::Error
    })
}

// ------------------------------------------------------------------ no instance needed

/// `fmi2GetTypesPlatform`: `"default"` ([`TYPES_PLATFORM`]), a static string.
pub unsafe fn get_types_platform<M: Model>() -> *const c_char {
    TYPES_PLATFORM.as_ptr()
}

/// `fmi2GetVersion`: `"2.0"` ([`VERSION`]), a static string.
pub unsafe fn get_version<M: Model>() -> *const c_char {
    VERSION.as_ptr()
}

// ------------------------------------------------------------------ life cycle

/// `fmi2Instantiate`: a new instance of `M` with every variable at its start value, or NULL.
/// Refused (logged through the master's logger when there is one): NULL callbacks or logger, an
/// empty instance name, a type other than Co-Simulation, a GUID other than `M::GUID`, a model that
/// cannot be built. A resource location that is not a usable `file:` URI is not an error: the model
/// gets no resource folder.
pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let result = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return ptr::null_mut();
        }
        // SAFETY: non-NULL, and the master passes a valid struct (copied here, not kept).
        let callbacks = unsafe { *functions };
        let name = c_str(instance_name).unwrap_or("");
        let early = Logger::new(
            callbacks.logger,
            callbacks.component_environment,
            if name.is_empty() { "?" } else { name },
            logging_on != 0,
        );
        let refuse = |why: &str| {
            early.error(&format!("fmi2Instantiate: {why}; no instance created"));
            ptr::null_mut()
        };
        if callbacks.logger.is_none() {
            // FMI 2.0 requires a logger; without one nothing can be explained.
            return ptr::null_mut();
        }
        if instance_name.is_null() || name.is_empty() {
            return refuse("the instance name is NULL, empty or not UTF-8");
        }
        if fmu_type != FMI2_CO_SIMULATION {
            return refuse(&format!(
                "fmuType {fmu_type} requested; this FMU supports Co-Simulation (1) only"
            ));
        }
        match c_str(fmu_guid) {
            Some(g) if g == M::GUID => {}
            Some(g) => {
                return refuse(&format!(
                    "wrong GUID '{g}'; this FMU's GUID is '{}'",
                    M::GUID
                ))
            }
            None => return refuse("the GUID is NULL or not UTF-8"),
        }
        let location = if fmu_resource_location.is_null() {
            None
        } else {
            // SAFETY: non-NULL NUL-terminated string.
            Some(
                unsafe { CStr::from_ptr(fmu_resource_location) }
                    .to_string_lossy()
                    .into_owned(),
            )
        };
        let resource_dir = resource::resource_dir(location.as_deref());
        if resource_dir.is_none() {
            let given = location.as_deref().map_or_else(
                || "fmuResourceLocation NULL".to_owned(),
                |l| format!("fmuResourceLocation \"{l}\""),
            );
            early.debug(&format!(
                "fmi2Instantiate: no usable resources folder ({given})"
            ));
        }
        new_instance::<M>(early, name, location, resource_dir, Api::Fmi2)
    }));
    result.unwrap_or(ptr::null_mut())
}

/// The instance behind a checked instantiation (either API): the variable index, the model built
/// from its start values (a refusal or a panic logged), boxed as the C handle; NULL on failure.
pub(crate) fn new_instance<M: Model>(
    logger: Logger,
    name: &str,
    location: Option<String>,
    resource_dir: Option<std::path::PathBuf>,
    api: Api,
) -> *mut std::ffi::c_void {
    let f = Function::Instantiate.name_in(api);
    let variables = match VariableIndex::new(M::VARIABLES) {
        Ok(v) => v,
        Err((a, b)) => {
            logger.error(&format!(
                "{f}: the model's variable table gives '{}' and '{}' the same {} value \
                 reference {}; no instance created",
                a.name,
                b.name,
                api.type_name(a.ty),
                a.vr
            ));
            return ptr::null_mut();
        }
    };
    let ctx = InstanceContext {
        instance_name: name.to_owned(),
        resource_dir,
    };
    let model = match catch_unwind(AssertUnwindSafe(|| M::instantiate(&ctx, &logger))) {
        Ok(Ok(m)) => m,
        Ok(Err(e)) => {
            logger.error(&format!(
                "{f}: the model could not be built: {}",
                e.message()
            ));
            return ptr::null_mut();
        }
        Err(p) => {
            logger.error(&format!(
                "{f}: the model could not be built (panic: {})",
                panic_text(p.as_ref())
            ));
            return ptr::null_mut();
        }
    };
    logger.debug(&format!(
        "{f}: instance '{name}' of {}",
        M::MODEL_IDENTIFIER
    ));
    let inst = Instance::new(
        model,
        ctx,
        M::GUID.to_owned(),
        location,
        api,
        logger,
        variables,
    );
    Box::into_raw(Box::new(inst)).cast()
}

/// `fmi2FreeInstance`: drops the instance (NULL is ignored); a panic in the model's drop is caught.
pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    // Dropping a model is its own code: a panic there must not unwind into the master.
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `c` came from `instantiate::<M>`; the master frees it once.
        drop(unsafe { Box::from_raw(c.cast::<Instance<M>>()) });
    }));
}

/// `fmi2SetDebugLogging`: logging on or off for the named categories (`nCategories` = 0: all of
/// them); an unknown category name is refused with fmi2Error.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    with_instance::<M>(c, Function::SetDebugLogging, |inst| {
        let f = Function::SetDebugLogging;
        if n_categories == 0 {
            return inst.set_debug_logging(logging_on != 0, None);
        }
        let Some(ptrs) = (unsafe { slice_in(categories, n_categories) }) else {
            return inst.refuse(
                f,
                &format!("categories is NULL with nCategories = {n_categories}"),
            );
        };
        let mut names = Vec::with_capacity(ptrs.len());
        for (i, &p) in ptrs.iter().enumerate() {
            match c_str(p) {
                Some(n) => names.push(n),
                None => return inst.refuse(f, &format!("categories[{i}] is NULL or not UTF-8")),
            }
        }
        inst.set_debug_logging(logging_on != 0, Some(&names))
    })
}

/// `fmi2SetupExperiment`: hands the start time (finite) and the stop time (if defined: finite, not
/// before the start) to the model; the tolerance is ignored (the models step with their own fixed
/// schemes).
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    with_instance::<M>(c, Function::SetupExperiment, |inst| {
        inst.setup_experiment(start_time, (stop_time_defined != 0).then_some(stop_time))
    })
}

/// `fmi2EnterInitializationMode`.
pub unsafe fn enter_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(
        c,
        Function::EnterInitializationMode,
        Instance::enter_initialization_mode,
    )
}

/// `fmi2ExitInitializationMode`: the model computes its initial outputs; fixed parameters are
/// read-only from here on.
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(
        c,
        Function::ExitInitializationMode,
        Instance::exit_initialization_mode,
    )
}

/// `fmi2Terminate`: the simulation ended; reads, status queries, FMU-state functions, fmi2Reset
/// and fmi2FreeInstance remain allowed.
pub unsafe fn terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, Function::Terminate, Instance::terminate)
}

/// `fmi2Reset`: rebuilds the model from its start values; if that fails the instance enters Fatal.
pub unsafe fn reset<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, Function::Reset, Instance::reset)
}

// ------------------------------------------------------------------ variable access

macro_rules! arrays_or_refuse {
    ($inst:ident, $f:expr, $vr:ident, $nvr:ident, $value:ident, $slice:ident) => {{
        let vrs = unsafe { slice_in($vr, $nvr) };
        let values = unsafe { $slice($value, $nvr) };
        match (vrs, values) {
            (Some(v), Some(x)) => (v, x),
            (None, _) => return $inst.refuse($f, &format!("vr[] is NULL with nvr = {}", $nvr)),
            (_, None) => return $inst.refuse($f, &format!("value[] is NULL with nvr = {}", $nvr)),
        }
    }};
}

/// One typed get and one typed set, each checking its arrays and forwarding to the instance
/// with the model's accessor (and the C representation's conversion, for Booleans).
macro_rules! typed_access {
    (
        $(#[$get_doc:meta])* $get:ident, $get_f:ident,
        $(#[$set_doc:meta])* $set:ident, $set_f:ident,
        $ty:ident, $c:ty,
        get: |$m:ident, $r:ident| $read:expr,
        set: |$mm:ident, $rr:ident, $v:ident, $log:ident| $write:expr $(,)?
    ) => {
        $(#[$get_doc])*
        pub unsafe fn $get<M: Model>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut $c,
        ) -> fmi2Status {
            let f = Function::$get_f;
            with_instance::<M>(c, f, |inst| {
                let (vrs, out) = arrays_or_refuse!(inst, f, vr, nvr, value, slice_out);
                inst.get_values(f, VarType::$ty, vrs, out, |$m: &M, $r| $read)
            })
        }

        $(#[$set_doc])*
        pub unsafe fn $set<M: Model>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const $c,
        ) -> fmi2Status {
            let f = Function::$set_f;
            with_instance::<M>(c, f, |inst| {
                let (vrs, values) = arrays_or_refuse!(inst, f, vr, nvr, value, slice_in);
                inst.set_values(f, VarType::$ty, vrs, values, |$mm: &mut M, $rr, $v, $log| {
                    $write
                })
            })
        }
    };
}

typed_access!(
    /// `fmi2GetReal` of `nvr` values; unknown value references or ones of another type are
    /// refused with fmi2Error before the model is asked.
    get_real, GetReal,
    /// `fmi2SetReal` of `nvr` values; writes the standard forbids in the current state (an
    /// output, a calculated parameter, a fixed parameter after initialisation) are refused with
    /// fmi2Error, values the model refuses keep the old value.
    set_real, SetReal,
    Real, fmi2Real,
    get: |m, r| m.get_real(r),
    set: |m, r, v, log| m.set_real(r, v, log),
);

typed_access!(
    /// `fmi2GetInteger` of `nvr` values.
    get_integer, GetInteger,
    /// `fmi2SetInteger` of `nvr` values (rules as [`set_real`]).
    set_integer, SetInteger,
    Integer, fmi2Integer,
    get: |m, r| m.get_integer(r),
    set: |m, r, v, log| m.set_integer(r, v, log),
);

typed_access!(
    /// `fmi2GetBoolean` of `nvr` values (written as `FMI2_TRUE` / `FMI2_FALSE`).
    get_boolean, GetBoolean,
    /// `fmi2SetBoolean` of `nvr` values (any non-zero value is true, C truthiness, not only
    /// fmi2True).
    set_boolean, SetBoolean,
    Boolean, fmi2Boolean,
    get: |m, r| m.get_boolean(r).map(|b| if b { FMI2_TRUE } else { FMI2_FALSE }),
    set: |m, r, v, log| m.set_boolean(r, v != 0, log),
);

/// `fmi2GetString` of `nvr` values; the strings are owned by the instance and stay valid until its
/// next fmi2GetString or fmi2FreeInstance.
pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    let f = Function::GetString;
    with_instance::<M>(c, f, |inst| {
        let (vrs, out) = arrays_or_refuse!(inst, f, vr, nvr, value, slice_out);
        inst.get_strings(vrs, out)
    })
}

/// `fmi2SetString` of `nvr` values; a NULL or non-UTF-8 string is refused.
pub unsafe fn set_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    let f = Function::SetString;
    with_instance::<M>(c, f, |inst| {
        let (vrs, values) = arrays_or_refuse!(inst, f, vr, nvr, value, slice_in);
        if let Some(i) = values.iter().position(|&p| c_str(p).is_none()) {
            return inst.refuse(f, &format!("value[{i}] is NULL or not UTF-8"));
        }
        inst.set_values(f, VarType::String, vrs, values, |m, r, v, log| {
            m.set_string(r, c_str(v).unwrap_or_default(), log)
        })
    })
}

// ------------------------------------------------------------------ FMU state

/// The handle behind `s`, if it is one of ours.
unsafe fn state_ref<'a>(s: fmi2FMUstate) -> Option<&'a mut FmuState> {
    if s.is_null() {
        return None;
    }
    // SAFETY: the master passes a handle from fmi2GetFMUstate / fmi2DeSerializeFMUstate; the tag
    // catches the most likely misuse (a handle of another FMU) before its contents are used.
    let st = unsafe { &mut *s.cast::<FmuState>() };
    (st.tag == FMU_STATE_TAG).then_some(st)
}

/// Writes an image into the handle `*slot` with `fill`: into a new handle if `*slot` is NULL
/// (stored in `*slot`), else into the one it holds; `false`, nothing written, if that is not one
/// of ours.
unsafe fn store_image(slot: &mut fmi2FMUstate, fill: impl FnOnce(&mut Vec<u8>)) -> bool {
    if slot.is_null() {
        let mut image = Vec::new();
        fill(&mut image);
        *slot = Box::into_raw(Box::new(FmuState {
            tag: FMU_STATE_TAG,
            image,
        }))
        .cast();
        return true;
    }
    match unsafe { state_ref(*slot) } {
        Some(st) => {
            fill(&mut st.image);
            true
        }
        None => false,
    }
}

/// `fmi2GetFMUstate`: saves the instance (layer and model) into `*state`, a new handle if it is
/// NULL, otherwise overwriting the handle it holds. Refused in the Error state.
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    let f = Function::GetFmuState;
    with_instance::<M>(c, f, |inst| {
        if state.is_null() {
            return inst.refuse(f, "FMUstate is NULL");
        }
        // SAFETY: non-NULL pointer to the master's handle variable.
        let slot = unsafe { &mut *state };
        // The standard lets the master hand back a previous state to be overwritten.
        if !unsafe { store_image(slot, |image| inst.save_image(image)) } {
            return inst.refuse(f, "*FMUstate is not an FMU state of this FMU");
        }
        fmi2Status::Ok
    })
}

/// `fmi2SetFMUstate`: restores a state saved from an instance of this FMU (same model identifier
/// and GUID).
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    let f = Function::SetFmuState;
    with_instance::<M>(c, f, |inst| {
        if state.is_null() {
            return inst.refuse(f, "FMUstate is NULL");
        }
        match unsafe { state_ref(state) } {
            Some(st) => inst.restore_image(&st.image),
            None => inst.refuse(f, "FMUstate is not an FMU state of this FMU"),
        }
    })
}

/// `fmi2FreeFMUstate`: frees `*state` and sets it to NULL (NULL, or a NULL handle, is a no-op).
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    let f = Function::FreeFmuState;
    with_instance::<M>(c, f, |inst| {
        if state.is_null() {
            return fmi2Status::Ok;
        }
        // SAFETY: non-NULL pointer to the master's handle variable.
        let slot = unsafe { &mut *state };
        if slot.is_null() {
            return fmi2Status::Ok;
        }
        if unsafe { state_ref(*slot) }.is_none() {
            return inst.refuse(f, "*FMUstate is not an FMU state of this FMU");
        }
        // SAFETY: a handle made by `Box::into_raw` in this module, freed once (then NULLed).
        drop(unsafe { Box::from_raw(slot.cast::<FmuState>()) });
        *slot = ptr::null_mut();
        fmi2Status::Ok
    })
}

/// `fmi2SerializedFMUstateSize`: the byte length of a saved state's serialised image.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    let f = Function::SerializedFmuStateSize;
    with_instance::<M>(c, f, |inst| {
        if size.is_null() {
            return inst.refuse(f, "size is NULL");
        }
        match unsafe { state_ref(state) } {
            Some(st) => {
                // SAFETY: non-NULL pointer to the master's variable.
                unsafe { *size = st.image.len() };
                fmi2Status::Ok
            }
            None => inst.refuse(f, "FMUstate is NULL or not an FMU state of this FMU"),
        }
    })
}

/// `fmi2SerializeFMUstate`: copies the image (version, length and checksum framed) into the
/// master's buffer of exactly that size.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    serialized_state: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    let f = Function::SerializeFmuState;
    with_instance::<M>(c, f, |inst| {
        let Some(st) = (unsafe { state_ref(state) }) else {
            return inst.refuse(f, "FMUstate is NULL or not an FMU state of this FMU");
        };
        if size != st.image.len() {
            return inst.refuse(
                f,
                &format!("size {size} is not the serialized size {}", st.image.len()),
            );
        }
        let Some(out) = (unsafe { slice_out(serialized_state.cast::<u8>(), size) }) else {
            return inst.refuse(f, "serializedState is NULL");
        };
        out.copy_from_slice(&st.image);
        fmi2Status::Ok
    })
}

/// `fmi2DeSerializeFMUstate`: checks an image (tag, version, length, checksum, model identifier,
/// GUID) and stores it in `*state` (new handle if NULL).
pub unsafe fn de_serialize_fmu_state<M: Model>(
    c: fmi2Component,
    serialized_state: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    let f = Function::DeSerializeFmuState;
    with_instance::<M>(c, f, |inst| {
        if state.is_null() {
            return inst.refuse(f, "FMUstate is NULL");
        }
        let Some(bytes) = (unsafe { slice_in(serialized_state.cast::<u8>(), size) }) else {
            return inst.refuse(f, &format!("serializedState is NULL with size = {size}"));
        };
        if let Err(e) = snapshot::decode(bytes, M::MODEL_IDENTIFIER, M::GUID) {
            return inst.refuse(f, &e.to_string());
        }
        // SAFETY: non-NULL pointer to the master's handle variable.
        let slot = unsafe { &mut *state };
        let copied = unsafe {
            store_image(slot, |image| {
                image.clear();
                image.extend_from_slice(bytes);
            })
        };
        if !copied {
            return inst.refuse(f, "*FMUstate is not an FMU state of this FMU");
        }
        fmi2Status::Ok
    })
}

// ------------------------------------------------------------------ not supported

/// A function the FMU does not provide, allowed in the instance's state: fmi2Error, `why` logged.
unsafe fn refused<M: Model>(c: fmi2Component, f: Function, why: &str) -> fmi2Status {
    with_instance::<M>(c, f, |inst| inst.refuse(f, why))
}

/// `fmi2GetDirectionalDerivative`: refused with fmi2Error (providesDirectionalDerivative is false).
pub unsafe fn get_directional_derivative<M: Model>(
    c: fmi2Component,
    _v_unknown_ref: *const fmi2ValueReference,
    _n_unknown: usize,
    _v_known_ref: *const fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    refused::<M>(
        c,
        Function::GetDirectionalDerivative,
        "not supported (providesDirectionalDerivative is false)",
    )
}

/// `fmi2SetRealInputDerivatives`: refused with fmi2Error (canInterpolateInputs is false).
pub unsafe fn set_real_input_derivatives<M: Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    refused::<M>(
        c,
        Function::SetRealInputDerivatives,
        "not supported (canInterpolateInputs is false)",
    )
}

/// `fmi2GetRealOutputDerivatives`: refused with fmi2Error (maxOutputDerivativeOrder is 0).
pub unsafe fn get_real_output_derivatives<M: Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    refused::<M>(
        c,
        Function::GetRealOutputDerivatives,
        "not supported (maxOutputDerivativeOrder is 0)",
    )
}

/// `fmi2CancelStep`: always fmi2Error (steps are synchronous, so no step is ever pending).
pub unsafe fn cancel_step<M: Model>(c: fmi2Component) -> fmi2Status {
    // Its mask is empty: fmi2DoStep never returns fmi2Pending, so no step is ever in progress.
    with_instance::<M>(c, Function::CancelStep, |_| fmi2Status::Error)
}

// ------------------------------------------------------------------ stepping and status

/// `fmi2DoStep` from `currentCommunicationPoint` (s) over `communicationStepSize` (s, positive);
/// the communication point must be the instance's time within a relative 1e-9. Returns fmi2Discard
/// when the model stops early (see the status functions for where and why).
pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> fmi2Status {
    with_instance::<M>(c, Function::DoStep, |inst| {
        inst.do_step(current_communication_point, communication_step_size)
    })
}

fn unsupported_kind<M: Model>(inst: &Instance<M>, f: Function, kind: fmi2StatusKind) -> fmi2Status {
    inst.logger.debug(&format!(
        "{}: status kind {kind} is not provided (steps never return fmi2Pending)",
        f.name()
    ));
    fmi2Status::Discard
}

/// A status query: `value` checked, then written with what `known` answers for `kind`, or
/// fmi2Discard for a kind the layer does not provide.
unsafe fn status_query<M: Model, T>(
    c: fmi2Component,
    f: Function,
    kind: fmi2StatusKind,
    value: *mut T,
    known: impl FnOnce(&Instance<M>, fmi2StatusKind) -> Option<T>,
) -> fmi2Status {
    with_instance::<M>(c, f, |inst| {
        if value.is_null() {
            return inst.refuse(f, "value is NULL");
        }
        match known(inst, kind) {
            Some(v) => {
                // SAFETY: non-NULL pointer to the master's variable.
                unsafe { *value = v };
                fmi2Status::Ok
            }
            None => unsupported_kind(inst, f, kind),
        }
    })
}

/// The five status queries, each a [`status_query`] of its value type with what it answers.
macro_rules! status_functions {
    ($(
        $(#[$doc:meta])* $name:ident, $f:ident, $value:ty, |$inst:pat_param, $k:pat_param| $known:expr;
    )*) => {$(
        $(#[$doc])*
        pub unsafe fn $name<M: Model>(
            c: fmi2Component,
            kind: fmi2StatusKind,
            value: *mut $value,
        ) -> fmi2Status {
            status_query::<M, _>(c, Function::$f, kind, value, |$inst: &Instance<M>, $k| $known)
        }
    )*};
}

status_functions! {
    /// `fmi2GetStatus`: fmi2Discard for every kind (its kinds concern pending steps, and steps
    /// never return fmi2Pending).
    get_status, GetStatus, fmi2Status, |_, _| None;
    /// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime`, s, the time a discarded step stopped at (the
    /// instance's time otherwise); other kinds: fmi2Discard.
    get_real_status, GetRealStatus, fmi2Real, |inst, k| {
        (k == FMI2_LAST_SUCCESSFUL_TIME).then_some(inst.last_successful_time)
    };
    /// `fmi2GetIntegerStatus`: no Integer status kind exists; fmi2Discard.
    get_integer_status, GetIntegerStatus, fmi2Integer, |_, _| None;
    /// `fmi2GetBooleanStatus`: `fmi2Terminated`, true when the model asked the master to stop;
    /// other kinds: fmi2Discard.
    get_boolean_status, GetBooleanStatus, fmi2Boolean, |inst, k| {
        (k == FMI2_TERMINATED).then_some(if inst.terminated { FMI2_TRUE } else { FMI2_FALSE })
    };
    /// `fmi2GetStringStatus`: fmi2Discard (its one kind, `fmi2PendingStatus`, concerns pending
    /// steps).
    get_string_status, GetStringStatus, fmi2String, |_, _| None;
}
