//! The 75 FMI 3.0 C symbols of an FMU, each a one-line forward to [`crate::fmi3::ffi`];
//! invoked by `export_fmu!` beside the FMI 2.0 ones. The forwards that pass their arguments on
//! unchanged are written by [`__forward`](crate::__forward) from their C signatures, as the
//! FMI 2.0 ones; the symbols of one shape (the typed accessors, the refused functions) by one
//! arm of [`__fmi3_symbols`] each.

/// Define the 75 FMI 3.0 functions (`fmi3Functions.h`) of a cdylib for the model type `$model`.
/// Called by [`export_fmu!`](crate::export_fmu); not for use on its own.
#[doc(hidden)]
#[macro_export]
macro_rules! export_fmu3 {
    ($model:ty) => {
        const _: () = {
            use $crate::fmi3::ffi as ffi3;
            use $crate::fmi3::types::{
                fmi3Boolean, fmi3Byte, fmi3FMUState, fmi3Float64, fmi3Instance,
                fmi3InstanceEnvironment, fmi3Int32, fmi3IntermediateUpdateCallback,
                fmi3LogMessageCallback, fmi3Status, fmi3String, fmi3ValueReference,
            };
            use ::std::ffi::{c_int, c_void};

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                instance_name: fmi3String,
                _token: fmi3String,
                _resource_path: fmi3String,
                _visible: fmi3Boolean,
                _logging_on: fmi3Boolean,
                environment: fmi3InstanceEnvironment,
                log_message: Option<fmi3LogMessageCallback>,
            ) -> fmi3Instance {
                unsafe {
                    ffi3::instantiate_other::<$model>(
                        "fmi3InstantiateModelExchange",
                        instance_name,
                        environment,
                        log_message,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                instance_name: fmi3String,
                _token: fmi3String,
                _resource_path: fmi3String,
                _visible: fmi3Boolean,
                _logging_on: fmi3Boolean,
                environment: fmi3InstanceEnvironment,
                log_message: Option<fmi3LogMessageCallback>,
                _clock_update: *const ::std::ffi::c_void,
                _lock_preemption: *const ::std::ffi::c_void,
                _unlock_preemption: *const ::std::ffi::c_void,
            ) -> fmi3Instance {
                unsafe {
                    ffi3::instantiate_other::<$model>(
                        "fmi3InstantiateScheduledExecution",
                        instance_name,
                        environment,
                        log_message,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
                instance: fmi3Instance,
                _unknowns: *const fmi3ValueReference,
                _n_unknowns: usize,
                _knowns: *const fmi3ValueReference,
                _n_knowns: usize,
                _seed: *const f64,
                _n_seed: usize,
                _sensitivity: *mut f64,
                _n_sensitivity: usize,
            ) -> fmi3Status {
                unsafe { ffi3::get_directional_derivative::<$model>(instance) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetOutputDerivatives(
                instance: fmi3Instance,
                _vrs: *const fmi3ValueReference,
                _nvr: usize,
                _orders: *const i32,
                _values: *mut f64,
                _n_values: usize,
            ) -> fmi3Status {
                unsafe { ffi3::get_output_derivatives::<$model>(instance) }
            }
            $crate::__forward!($model;
                fmi3GetVersion = ffi3::get_version() -> *const ::std::ffi::c_char;
                fmi3SetDebugLogging = ffi3::set_debug_logging(
                    instance: fmi3Instance,
                    logging_on: fmi3Boolean,
                    n_categories: usize,
                    categories: *const fmi3String,
                ) -> fmi3Status;
                fmi3InstantiateCoSimulation = ffi3::instantiate_co_simulation(
                    instance_name: fmi3String,
                    token: fmi3String,
                    resource_path: fmi3String,
                    visible: fmi3Boolean,
                    logging_on: fmi3Boolean,
                    event_mode_used: fmi3Boolean,
                    early_return_allowed: fmi3Boolean,
                    required_intermediate_variables: *const fmi3ValueReference,
                    n_required_intermediate_variables: usize,
                    environment: fmi3InstanceEnvironment,
                    log_message: Option<fmi3LogMessageCallback>,
                    intermediate_update: Option<fmi3IntermediateUpdateCallback>,
                ) -> fmi3Instance;
                fmi3FreeInstance = ffi3::free_instance(instance: fmi3Instance);
                fmi3EnterInitializationMode = ffi3::enter_initialization_mode(
                    instance: fmi3Instance,
                    tolerance_defined: fmi3Boolean,
                    tolerance: f64,
                    start_time: f64,
                    stop_time_defined: fmi3Boolean,
                    stop_time: f64,
                ) -> fmi3Status;
                fmi3ExitInitializationMode =
                    ffi3::exit_initialization_mode(instance: fmi3Instance) -> fmi3Status;
                fmi3Terminate = ffi3::terminate(instance: fmi3Instance) -> fmi3Status;
                fmi3Reset = ffi3::reset(instance: fmi3Instance) -> fmi3Status;
                fmi3GetFMUState = ffi3::get_fmu_state(
                    instance: fmi3Instance,
                    state: *mut fmi3FMUState,
                ) -> fmi3Status;
                fmi3SetFMUState = ffi3::set_fmu_state(instance: fmi3Instance, state: fmi3FMUState)
                    -> fmi3Status;
                fmi3FreeFMUState = ffi3::free_fmu_state(
                    instance: fmi3Instance,
                    state: *mut fmi3FMUState,
                ) -> fmi3Status;
                fmi3SerializedFMUStateSize = ffi3::serialized_fmu_state_size(
                    instance: fmi3Instance,
                    state: fmi3FMUState,
                    size: *mut usize,
                ) -> fmi3Status;
                fmi3SerializeFMUState = ffi3::serialize_fmu_state(
                    instance: fmi3Instance,
                    state: fmi3FMUState,
                    serialized: *mut fmi3Byte,
                    size: usize,
                ) -> fmi3Status;
                fmi3DeserializeFMUState = ffi3::deserialize_fmu_state(
                    instance: fmi3Instance,
                    serialized: *const fmi3Byte,
                    size: usize,
                    state: *mut fmi3FMUState,
                ) -> fmi3Status;
                fmi3DoStep = ffi3::do_step(
                    instance: fmi3Instance,
                    current_communication_point: f64,
                    communication_step_size: f64,
                    no_set_fmu_state_prior_to_current_point: fmi3Boolean,
                    event_handling_needed: *mut fmi3Boolean,
                    terminate_simulation: *mut fmi3Boolean,
                    early_return: *mut fmi3Boolean,
                    last_successful_time: *mut f64,
                ) -> fmi3Status;
            );
            $crate::__fmi3_symbols!(typed $model;
                fmi3GetFloat64 get_float64 *mut fmi3Float64;
                fmi3GetInt32 get_int32 *mut fmi3Int32;
                fmi3GetBoolean get_boolean *mut fmi3Boolean;
                fmi3GetString get_string *mut fmi3String;
                fmi3SetFloat64 set_float64 *const fmi3Float64;
                fmi3SetInt32 set_int32 *const fmi3Int32;
                fmi3SetBoolean set_boolean *const fmi3Boolean;
                fmi3SetString set_string *const fmi3String;
            );
            $crate::__fmi3_symbols!(absent $model;
                fmi3GetFloat32 "Float32" (_values: *mut c_void, _n_values: usize);
                fmi3GetInt8 "Int8" (_values: *mut c_void, _n_values: usize);
                fmi3GetUInt8 "UInt8" (_values: *mut c_void, _n_values: usize);
                fmi3GetInt16 "Int16" (_values: *mut c_void, _n_values: usize);
                fmi3GetUInt16 "UInt16" (_values: *mut c_void, _n_values: usize);
                fmi3GetUInt32 "UInt32" (_values: *mut c_void, _n_values: usize);
                fmi3GetInt64 "Int64" (_values: *mut c_void, _n_values: usize);
                fmi3GetUInt64 "UInt64" (_values: *mut c_void, _n_values: usize);
                fmi3GetBinary "Binary" (_value_sizes: *mut usize, _values: *mut c_void, _n_values: usize);
                fmi3GetClock "Clock" (_values: *mut fmi3Boolean);
                fmi3SetFloat32 "Float32" (_values: *const c_void, _n_values: usize);
                fmi3SetInt8 "Int8" (_values: *const c_void, _n_values: usize);
                fmi3SetUInt8 "UInt8" (_values: *const c_void, _n_values: usize);
                fmi3SetInt16 "Int16" (_values: *const c_void, _n_values: usize);
                fmi3SetUInt16 "UInt16" (_values: *const c_void, _n_values: usize);
                fmi3SetUInt32 "UInt32" (_values: *const c_void, _n_values: usize);
                fmi3SetInt64 "Int64" (_values: *const c_void, _n_values: usize);
                fmi3SetUInt64 "UInt64" (_values: *const c_void, _n_values: usize);
                fmi3SetBinary "Binary" (_value_sizes: *const usize, _values: *const c_void, _n_values: usize);
                fmi3SetClock "Clock" (_values: *const fmi3Boolean);
            );
            $crate::__fmi3_symbols!(refused $model;
                fmi3EnterEventMode() "this FMU has no event mode (hasEventMode false)";
                fmi3GetNumberOfVariableDependencies(
                    _vr: fmi3ValueReference,
                    _n: *mut usize,
                ) "variable dependencies are not provided (see ModelStructure)";
                fmi3GetVariableDependencies(
                    _dependent: fmi3ValueReference,
                    _element_indices_of_dependent: *mut usize,
                    _independents: *mut fmi3ValueReference,
                    _element_indices_of_independents: *mut usize,
                    _dependency_kinds: *mut c_int,
                    _n: usize,
                ) "variable dependencies are not provided (see ModelStructure)";
                fmi3GetAdjointDerivative(
                    _unknowns: *const fmi3ValueReference,
                    _n_unknowns: usize,
                    _knowns: *const fmi3ValueReference,
                    _n_knowns: usize,
                    _seed: *const f64,
                    _n_seed: usize,
                    _sensitivity: *mut f64,
                    _n_sensitivity: usize,
                ) "not supported (providesAdjointDerivatives is false)";
                fmi3EnterConfigurationMode(
                ) "this FMU has no structural parameters (no configuration mode)";
                fmi3ExitConfigurationMode(
                ) "this FMU has no structural parameters (no configuration mode)";
                fmi3GetIntervalDecimal(
                    _vrs: *const fmi3ValueReference,
                    _nvr: usize,
                    _intervals: *mut f64,
                    _qualifiers: *mut c_int,
                ) "this FMU has no clocks";
                fmi3GetIntervalFraction(
                    _vrs: *const fmi3ValueReference,
                    _nvr: usize,
                    _counters: *mut u64,
                    _resolutions: *mut u64,
                    _qualifiers: *mut c_int,
                ) "this FMU has no clocks";
                fmi3GetShiftDecimal(
                    _vrs: *const fmi3ValueReference,
                    _nvr: usize,
                    _shifts: *mut f64,
                ) "this FMU has no clocks";
                fmi3GetShiftFraction(
                    _vrs: *const fmi3ValueReference,
                    _nvr: usize,
                    _counters: *mut u64,
                    _resolutions: *mut u64,
                ) "this FMU has no clocks";
                fmi3SetIntervalDecimal(
                    _vrs: *const fmi3ValueReference,
                    _nvr: usize,
                    _intervals: *const f64,
                ) "this FMU has no clocks";
                fmi3SetIntervalFraction(
                    _vrs: *const fmi3ValueReference,
                    _nvr: usize,
                    _counters: *const u64,
                    _resolutions: *const u64,
                ) "this FMU has no clocks";
                fmi3SetShiftDecimal(
                    _vrs: *const fmi3ValueReference,
                    _nvr: usize,
                    _shifts: *const f64,
                ) "this FMU has no clocks";
                fmi3SetShiftFraction(
                    _vrs: *const fmi3ValueReference,
                    _nvr: usize,
                    _counters: *const u64,
                    _resolutions: *const u64,
                ) "this FMU has no clocks";
                fmi3EvaluateDiscreteStates() "this FMU has no event mode (hasEventMode false)";
                fmi3UpdateDiscreteStates(
                    _discrete_states_need_update: *mut fmi3Boolean,
                    _terminate_simulation: *mut fmi3Boolean,
                    _nominals_changed: *mut fmi3Boolean,
                    _values_changed: *mut fmi3Boolean,
                    _next_event_time_defined: *mut fmi3Boolean,
                    _next_event_time: *mut f64,
                ) "this FMU has no event mode (hasEventMode false)";
                fmi3EnterContinuousTimeMode(
                ) "this FMU supports Co-Simulation only (no Model Exchange)";
                fmi3CompletedIntegratorStep(
                    _no_set_prior: fmi3Boolean,
                    _enter_event_mode: *mut fmi3Boolean,
                    _terminate_simulation: *mut fmi3Boolean,
                ) "this FMU supports Co-Simulation only (no Model Exchange)";
                fmi3SetTime(_time: f64) "this FMU supports Co-Simulation only (no Model Exchange)";
                fmi3SetContinuousStates(
                    _states: *const f64,
                    _n: usize,
                ) "this FMU supports Co-Simulation only (no Model Exchange)";
                fmi3GetContinuousStateDerivatives(
                    _derivatives: *mut f64,
                    _n: usize,
                ) "this FMU supports Co-Simulation only (no Model Exchange)";
                fmi3GetEventIndicators(
                    _indicators: *mut f64,
                    _n: usize,
                ) "this FMU supports Co-Simulation only (no Model Exchange)";
                fmi3GetContinuousStates(
                    _states: *mut f64,
                    _n: usize,
                ) "this FMU supports Co-Simulation only (no Model Exchange)";
                fmi3GetNominalsOfContinuousStates(
                    _nominals: *mut f64,
                    _n: usize,
                ) "this FMU supports Co-Simulation only (no Model Exchange)";
                fmi3GetNumberOfEventIndicators(
                    _n: *mut usize,
                ) "this FMU supports Co-Simulation only (no Model Exchange)";
                fmi3GetNumberOfContinuousStates(
                    _n: *mut usize,
                ) "this FMU supports Co-Simulation only (no Model Exchange)";
                fmi3EnterStepMode(
                ) "this FMU has no event mode: fmi3ExitInitializationMode enters Step Mode";
                fmi3ActivateModelPartition(
                    _clock_reference: fmi3ValueReference,
                    _activation_time: f64,
                ) "this FMU supports Co-Simulation only (no Scheduled Execution)";
            );
        };
    };
}

/// The FMI 3.0 symbols of one shape, for [`export_fmu3`]: `typed` forwards an accessor of a type
/// the FMUs have to its function in [`crate::fmi3::ffi`]; `absent` refuses an accessor of a type
/// they have no variable of; `refused` refuses a function the FMUs do not provide, with its reason.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_symbols {
    (typed $model:ty; $($name:ident $function:ident $values:ty;)*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: $crate::fmi3::types::fmi3Instance,
            vrs: *const $crate::fmi3::types::fmi3ValueReference,
            nvr: usize,
            values: $values,
            n_values: usize,
        ) -> $crate::fmi3::types::fmi3Status {
            unsafe { $crate::fmi3::ffi::$function::<$model>(instance, vrs, nvr, values, n_values) }
        }
    )*};
    (absent $model:ty; $($name:ident $type_name:literal ($($arg:ident: $ty:ty),* $(,)?);)*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: $crate::fmi3::types::fmi3Instance,
            vrs: *const $crate::fmi3::types::fmi3ValueReference,
            nvr: usize,
            $($arg: $ty),*
        ) -> $crate::fmi3::types::fmi3Status {
            unsafe {
                $crate::fmi3::ffi::no_variables_of_type::<$model>(
                    instance,
                    stringify!($name),
                    $type_name,
                    vrs,
                    nvr,
                )
            }
        }
    )*};
    (refused $model:ty; $($name:ident ($($arg:ident: $ty:ty),* $(,)?) $why:literal;)*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: $crate::fmi3::types::fmi3Instance,
            $($arg: $ty),*
        ) -> $crate::fmi3::types::fmi3Status {
            unsafe { $crate::fmi3::ffi::unsupported::<$model>(instance, stringify!($name), $why) }
        }
    )*};
}
