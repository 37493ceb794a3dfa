//! `export_fmu!`: the 34 FMI 2.0 C symbols of an FMU, each a one-line forward to [`crate::ffi`],
//! and the 75 FMI 3.0 ones ([`crate::export_fmu3`]). Every forward of either version is written
//! by [`__forward`] from its C signature.

/// Define the 34 FMI 2.0 Co-Simulation functions and the 75 FMI 3.0 functions of a cdylib for the
/// model type `$model`.
///
/// Invoke it once, at the crate root of the FMU crate:
/// ```ignore
/// fmi2::export_fmu!(MyModel);
/// ```
/// Each symbol forwards to the generic function of the same name in [`crate::ffi`], so that all
/// logic is ordinary, tested Rust; nothing else is exported.
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        const _: () = {
            use ::std::ffi::c_char;
            use $crate::ffi;
            use $crate::types::{
                fmi2Boolean, fmi2Byte, fmi2CallbackFunctions, fmi2Component, fmi2FMUstate,
                fmi2Integer, fmi2Real, fmi2Status, fmi2String, fmi2Type, fmi2ValueReference,
            };

            $crate::__forward!($model;
                fmi2GetTypesPlatform = ffi::get_types_platform() -> *const c_char;
                fmi2GetVersion = ffi::get_version() -> *const c_char;
                fmi2SetDebugLogging = ffi::set_debug_logging(
                    c: fmi2Component,
                    logging_on: fmi2Boolean,
                    n: usize,
                    categories: *const fmi2String,
                ) -> fmi2Status;
                fmi2Instantiate = ffi::instantiate(
                    instance_name: fmi2String,
                    fmu_type: fmi2Type,
                    guid: fmi2String,
                    resource_location: fmi2String,
                    functions: *const fmi2CallbackFunctions,
                    visible: fmi2Boolean,
                    logging_on: fmi2Boolean,
                ) -> fmi2Component;
                fmi2FreeInstance = ffi::free_instance(c: fmi2Component);
                fmi2SetupExperiment = ffi::setup_experiment(
                    c: fmi2Component,
                    tolerance_defined: fmi2Boolean,
                    tolerance: fmi2Real,
                    start_time: fmi2Real,
                    stop_time_defined: fmi2Boolean,
                    stop_time: fmi2Real,
                ) -> fmi2Status;
                fmi2EnterInitializationMode =
                    ffi::enter_initialization_mode(c: fmi2Component) -> fmi2Status;
                fmi2ExitInitializationMode =
                    ffi::exit_initialization_mode(c: fmi2Component) -> fmi2Status;
                fmi2Terminate = ffi::terminate(c: fmi2Component) -> fmi2Status;
                fmi2Reset = ffi::reset(c: fmi2Component) -> fmi2Status;
                fmi2GetFMUstate = ffi::get_fmu_state(
                    c: fmi2Component,
                    state: *mut fmi2FMUstate,
                ) -> fmi2Status;
                fmi2SetFMUstate = ffi::set_fmu_state(c: fmi2Component, state: fmi2FMUstate)
                    -> fmi2Status;
                fmi2FreeFMUstate = ffi::free_fmu_state(
                    c: fmi2Component,
                    state: *mut fmi2FMUstate,
                ) -> fmi2Status;
                fmi2SerializedFMUstateSize = ffi::serialized_fmu_state_size(
                    c: fmi2Component,
                    state: fmi2FMUstate,
                    size: *mut usize,
                ) -> fmi2Status;
                fmi2SerializeFMUstate = ffi::serialize_fmu_state(
                    c: fmi2Component,
                    state: fmi2FMUstate,
                    serialized: *mut fmi2Byte,
                    size: usize,
                ) -> fmi2Status;
                fmi2DeSerializeFMUstate = ffi::de_serialize_fmu_state(
                    c: fmi2Component,
                    serialized: *const fmi2Byte,
                    size: usize,
                    state: *mut fmi2FMUstate,
                ) -> fmi2Status;
                fmi2GetDirectionalDerivative = ffi::get_directional_derivative(
                    c: fmi2Component,
                    v_unknown: *const fmi2ValueReference,
                    n_unknown: usize,
                    v_known: *const fmi2ValueReference,
                    n_known: usize,
                    dv_known: *const fmi2Real,
                    dv_unknown: *mut fmi2Real,
                ) -> fmi2Status;
                fmi2SetRealInputDerivatives = ffi::set_real_input_derivatives(
                    c: fmi2Component,
                    vr: *const fmi2ValueReference,
                    nvr: usize,
                    order: *const fmi2Integer,
                    value: *const fmi2Real,
                ) -> fmi2Status;
                fmi2GetRealOutputDerivatives = ffi::get_real_output_derivatives(
                    c: fmi2Component,
                    vr: *const fmi2ValueReference,
                    nvr: usize,
                    order: *const fmi2Integer,
                    value: *mut fmi2Real,
                ) -> fmi2Status;
                fmi2DoStep = ffi::do_step(
                    c: fmi2Component,
                    t: fmi2Real,
                    h: fmi2Real,
                    no_set_prior: fmi2Boolean,
                ) -> fmi2Status;
                fmi2CancelStep = ffi::cancel_step(c: fmi2Component) -> fmi2Status;
            );
            $crate::__forward!(typed2 $model;
                fmi2GetReal get_real *mut fmi2Real;
                fmi2GetInteger get_integer *mut fmi2Integer;
                fmi2GetBoolean get_boolean *mut fmi2Boolean;
                fmi2GetString get_string *mut fmi2String;
                fmi2SetReal set_real *const fmi2Real;
                fmi2SetInteger set_integer *const fmi2Integer;
                fmi2SetBoolean set_boolean *const fmi2Boolean;
                fmi2SetString set_string *const fmi2String;
            );
            $crate::__forward!(status2 $model;
                fmi2GetStatus get_status fmi2Status;
                fmi2GetRealStatus get_real_status fmi2Real;
                fmi2GetIntegerStatus get_integer_status fmi2Integer;
                fmi2GetBooleanStatus get_boolean_status fmi2Boolean;
                fmi2GetStringStatus get_string_status fmi2String;
            );
        };
        $crate::export_fmu3!($model);
    };
}

/// One `#[no_mangle] extern "C"` symbol per line, each forwarding its arguments unchanged to the
/// generic function it names (`module::function::<$model>`: `ffi`, or `ffi3` for
/// [`crate::fmi3::ffi`], which the invoking block imports), for
/// [`export_fmu!`] and [`export_fmu3`](crate::export_fmu3). `typed2` and `status2` write the
/// FMI 2.0 symbols of one signature each (the typed get / set, the status queries) from their
/// name, function and value type.
#[doc(hidden)]
#[macro_export]
macro_rules! __forward {
    (typed2 $model:ty; $($name:ident $function:ident $values:ty;)*) => {
        $crate::__forward!($model; $(
            $name = ffi::$function(
                c: $crate::types::fmi2Component,
                vr: *const $crate::types::fmi2ValueReference,
                nvr: usize,
                value: $values,
            ) -> $crate::types::fmi2Status;
        )*);
    };
    (status2 $model:ty; $($name:ident $function:ident $value:ty;)*) => {
        $crate::__forward!($model; $(
            $name = ffi::$function(
                c: $crate::types::fmi2Component,
                kind: $crate::types::fmi2StatusKind,
                value: *mut $value,
            ) -> $crate::types::fmi2Status;
        )*);
    };
    ($model:ty; $(
        $name:ident = $module:ident::$function:ident($($arg:ident: $ty:ty),* $(,)?) $(-> $ret:ty)?;
    )*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $name($($arg: $ty),*) $(-> $ret)? {
            unsafe { $module::$function::<$model>($($arg),*) }
        }
    )*};
}
