//! The 75 FMI 3.0 C symbols of an FMU, each a one-line forward to [`crate::fmi3::ffi`];
//! invoked by `export_fmu!` beside the FMI 2.0 ones.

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

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetVersion() -> *const ::std::ffi::c_char {
                unsafe { ffi3::get_version::<$model>() }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                instance: fmi3Instance,
                logging_on: fmi3Boolean,
                n_categories: usize,
                categories: *const fmi3String,
            ) -> fmi3Status {
                unsafe {
                    ffi3::set_debug_logging::<$model>(
                        instance,
                        logging_on,
                        n_categories,
                        categories,
                    )
                }
            }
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
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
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
            ) -> fmi3Instance {
                unsafe {
                    ffi3::instantiate_co_simulation::<$model>(
                        instance_name,
                        token,
                        resource_path,
                        visible,
                        logging_on,
                        event_mode_used,
                        early_return_allowed,
                        required_intermediate_variables,
                        n_required_intermediate_variables,
                        environment,
                        log_message,
                        intermediate_update,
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
            pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
                unsafe { ffi3::free_instance::<$model>(instance) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                instance: fmi3Instance,
                tolerance_defined: fmi3Boolean,
                tolerance: f64,
                start_time: f64,
                stop_time_defined: fmi3Boolean,
                stop_time: f64,
            ) -> fmi3Status {
                unsafe {
                    ffi3::enter_initialization_mode::<$model>(
                        instance,
                        tolerance_defined,
                        tolerance,
                        start_time,
                        stop_time_defined,
                        stop_time,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitInitializationMode(
                instance: fmi3Instance,
            ) -> fmi3Status {
                unsafe { ffi3::exit_initialization_mode::<$model>(instance) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
                unsafe {
                    ffi3::unsupported::<$model>(
                        instance,
                        "fmi3EnterEventMode",
                        "this FMU has no event mode (hasEventMode false)",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
                unsafe { ffi3::terminate::<$model>(instance) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
                unsafe { ffi3::reset::<$model>(instance) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFloat32(
                instance: fmi3Instance,
                vrs: *const fmi3ValueReference,
                nvr: usize,
                _values: *mut ::std::ffi::c_void,
                _n_values: usize,
            ) -> fmi3Status {
                unsafe {
                    ffi3::no_variables_of_type::<$model>(
                        instance,
                        "fmi3GetFloat32",
                        "Float32",
                        vrs,
                        nvr,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFloat64(
                instance: fmi3Instance,
                vrs: *const fmi3ValueReference,
                nvr: usize,
                values: *mut fmi3Float64,
                n_values: usize,
            ) -> fmi3Status {
                unsafe { ffi3::get_float64::<$model>(instance, vrs, nvr, values, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt8(
                instance: fmi3Instance,
                vrs: *const fmi3ValueReference,
                nvr: usize,
                _values: *mut ::std::ffi::c_void,
                _n_values: usize,
            ) -> fmi3Status {
                unsafe {
                    ffi3::no_variables_of_type::<$model>(instance, "fmi3GetInt8", "Int8", vrs, nvr)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt8(
                instance: fmi3Instance,
                vrs: *const fmi3ValueReference,
                nvr: usize,
                _values: *mut ::std::ffi::c_void,
                _n_values: usize,
            ) -> fmi3Status {
                unsafe {
                    ffi3::no_variables_of_type::<$model>(
                        instance,
                        "fmi3GetUInt8",
                        "UInt8",
                        vrs,
                        nvr,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt16(
                instance: fmi3Instance,
                vrs: *const fmi3ValueReference,
                nvr: usize,
                _values: *mut ::std::ffi::c_void,
                _n_values: usize,
            ) -> fmi3Status {
                unsafe {
                    ffi3::no_variables_of_type::<$model>(
                        instance,
                        "fmi3GetInt16",
                        "Int16",
                        vrs,
                        nvr,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt16(
                instance: fmi3Instance,
                vrs: *const fmi3ValueReference,
                nvr: usize,
                _values: *mut ::std::ffi::c_void,
                _n_values: usize,
            ) -> fmi3Status {
                unsafe {
                    ffi3::no_variables_of_type::<$model>(
                        instance,
                        "fmi3GetUInt16",
                        "UInt16",
                        vrs,
                        nvr,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt32(
                instance: fmi3Instance,
                vrs: *const fmi3ValueReference,
                nvr: usize,
                values: *mut fmi3Int32,
                n_values: usize,
            ) -> fmi3Status {
                unsafe { ffi3::get_int32::<$model>(instance, vrs, nvr, values, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt32(
                instance: fmi3Instance,
                vrs: *const fmi3ValueReference,
                nvr: usize,
                _values: *mut ::std::ffi::c_void,
                _n_values: usize,
            ) -> fmi3Status {
                unsafe {
                    ffi3::no_variables_of_type::<$model>(
                        instance,
                        "fmi3GetUInt32",
                        "UInt32",
                        vrs,
                        nvr,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt64(
                instance: fmi3Instance,
                vrs: *const fmi3ValueReference,
                nvr: usize,
                _values: *mut ::std::ffi::c_void,
                _n_values: usize,
            ) -> fmi3Status {
                unsafe {
                    ffi3::no_variables_of_type::<$model>(
                        instance,
                        "fmi3GetInt64",
                        "Int64",
                        vrs,
                        nvr,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt64(
                instance: fmi3Instance,
                vrs: *const fmi3ValueReference,
                nvr: usize,
                _values: *mut ::std::ffi::c_void,
                _n_values: usize,
            ) -> fmi3Status {
                unsafe {
                    ffi3::no_variables_of_type::<$model>(
                        instance,
                        "fmi3GetUInt64",
                        "UInt64",
                        vrs,
                        nvr,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBoolean(
                instance: fmi3Instance,
                vrs: *const fmi3ValueReference,
                nvr: usize,
                values: *mut fmi3Boolean,
                n_values: usize,
            ) -> fmi3Status {
                unsafe { ffi3::get_boolean::<$model>(instance, vrs, nvr, values, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetString(
                instance: fmi3Instance,
                vrs: *const fmi3ValueReference,
                nvr: usize,
                values: *mut fmi3String,
                n_values: usize,
            ) -> fmi3Status {
                unsafe { ffi3::get_string::<$model>(instance, vrs, nvr, values, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBinary(
                instance: fmi3Instance,
                vrs: *const fmi3ValueReference,
                nvr: usize,
                _value_sizes: *mut usize,
                _values: *mut ::std::ffi::c_void,
                _n_values: usize,
            ) -> fmi3Status {
                unsafe {
                    ffi3::no_variables_of_type::<$model>(
                        instance,
                        "fmi3GetBinary",
                        "Binary",
                        vrs,
                        nvr,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetClock(
                instance: fmi3Instance,
                vrs: *const fmi3ValueReference,
                nvr: usize,
                _values: *mut fmi3Boolean,
            ) -> fmi3Status {
                unsafe {
                    ffi3::no_variables_of_type::<$model>(
                        instance,
                        "fmi3GetClock",
                        "Clock",
                        vrs,
                        nvr,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFloat32(
                instance: fmi3Instance,
                vrs: *const fmi3ValueReference,
                nvr: usize,
                _values: *const ::std::ffi::c_void,
                _n_values: usize,
            ) -> fmi3Status {
                unsafe {
                    ffi3::no_variables_of_type::<$model>(
                        instance,
                        "fmi3SetFloat32",
                        "Float32",
                        vrs,
                        nvr,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFloat64(
                instance: fmi3Instance,
                vrs: *const fmi3ValueReference,
                nvr: usize,
                values: *const fmi3Float64,
                n_values: usize,
            ) -> fmi3Status {
                unsafe { ffi3::set_float64::<$model>(instance, vrs, nvr, values, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt8(
                instance: fmi3Instance,
                vrs: *const fmi3ValueReference,
                nvr: usize,
                _values: *const ::std::ffi::c_void,
                _n_values: usize,
            ) -> fmi3Status {
                unsafe {
                    ffi3::no_variables_of_type::<$model>(instance, "fmi3SetInt8", "Int8", vrs, nvr)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt8(
                instance: fmi3Instance,
                vrs: *const fmi3ValueReference,
                nvr: usize,
                _values: *const ::std::ffi::c_void,
                _n_values: usize,
            ) -> fmi3Status {
                unsafe {
                    ffi3::no_variables_of_type::<$model>(
                        instance,
                        "fmi3SetUInt8",
                        "UInt8",
                        vrs,
                        nvr,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt16(
                instance: fmi3Instance,
                vrs: *const fmi3ValueReference,
                nvr: usize,
                _values: *const ::std::ffi::c_void,
                _n_values: usize,
            ) -> fmi3Status {
                unsafe {
                    ffi3::no_variables_of_type::<$model>(
                        instance,
                        "fmi3SetInt16",
                        "Int16",
                        vrs,
                        nvr,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt16(
                instance: fmi3Instance,
                vrs: *const fmi3ValueReference,
                nvr: usize,
                _values: *const ::std::ffi::c_void,
                _n_values: usize,
            ) -> fmi3Status {
                unsafe {
                    ffi3::no_variables_of_type::<$model>(
                        instance,
                        "fmi3SetUInt16",
                        "UInt16",
                        vrs,
                        nvr,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt32(
                instance: fmi3Instance,
                vrs: *const fmi3ValueReference,
                nvr: usize,
                values: *const fmi3Int32,
                n_values: usize,
            ) -> fmi3Status {
                unsafe { ffi3::set_int32::<$model>(instance, vrs, nvr, values, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt32(
                instance: fmi3Instance,
                vrs: *const fmi3ValueReference,
                nvr: usize,
                _values: *const ::std::ffi::c_void,
                _n_values: usize,
            ) -> fmi3Status {
                unsafe {
                    ffi3::no_variables_of_type::<$model>(
                        instance,
                        "fmi3SetUInt32",
                        "UInt32",
                        vrs,
                        nvr,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt64(
                instance: fmi3Instance,
                vrs: *const fmi3ValueReference,
                nvr: usize,
                _values: *const ::std::ffi::c_void,
                _n_values: usize,
            ) -> fmi3Status {
                unsafe {
                    ffi3::no_variables_of_type::<$model>(
                        instance,
                        "fmi3SetInt64",
                        "Int64",
                        vrs,
                        nvr,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt64(
                instance: fmi3Instance,
                vrs: *const fmi3ValueReference,
                nvr: usize,
                _values: *const ::std::ffi::c_void,
                _n_values: usize,
            ) -> fmi3Status {
                unsafe {
                    ffi3::no_variables_of_type::<$model>(
                        instance,
                        "fmi3SetUInt64",
                        "UInt64",
                        vrs,
                        nvr,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBoolean(
                instance: fmi3Instance,
                vrs: *const fmi3ValueReference,
                nvr: usize,
                values: *const fmi3Boolean,
                n_values: usize,
            ) -> fmi3Status {
                unsafe { ffi3::set_boolean::<$model>(instance, vrs, nvr, values, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetString(
                instance: fmi3Instance,
                vrs: *const fmi3ValueReference,
                nvr: usize,
                values: *const fmi3String,
                n_values: usize,
            ) -> fmi3Status {
                unsafe { ffi3::set_string::<$model>(instance, vrs, nvr, values, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBinary(
                instance: fmi3Instance,
                vrs: *const fmi3ValueReference,
                nvr: usize,
                _value_sizes: *const usize,
                _values: *const ::std::ffi::c_void,
                _n_values: usize,
            ) -> fmi3Status {
                unsafe {
                    ffi3::no_variables_of_type::<$model>(
                        instance,
                        "fmi3SetBinary",
                        "Binary",
                        vrs,
                        nvr,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetClock(
                instance: fmi3Instance,
                vrs: *const fmi3ValueReference,
                nvr: usize,
                _values: *const fmi3Boolean,
            ) -> fmi3Status {
                unsafe {
                    ffi3::no_variables_of_type::<$model>(
                        instance,
                        "fmi3SetClock",
                        "Clock",
                        vrs,
                        nvr,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
                instance: fmi3Instance,
                _vr: fmi3ValueReference,
                _n: *mut usize,
            ) -> fmi3Status {
                unsafe {
                    ffi3::unsupported::<$model>(
                        instance,
                        "fmi3GetNumberOfVariableDependencies",
                        "variable dependencies are not provided (see ModelStructure)",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetVariableDependencies(
                instance: fmi3Instance,
                _dependent: fmi3ValueReference,
                _element_indices_of_dependent: *mut usize,
                _independents: *mut fmi3ValueReference,
                _element_indices_of_independents: *mut usize,
                _dependency_kinds: *mut ::std::ffi::c_int,
                _n: usize,
            ) -> fmi3Status {
                unsafe {
                    ffi3::unsupported::<$model>(
                        instance,
                        "fmi3GetVariableDependencies",
                        "variable dependencies are not provided (see ModelStructure)",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFMUState(
                instance: fmi3Instance,
                state: *mut fmi3FMUState,
            ) -> fmi3Status {
                unsafe { ffi3::get_fmu_state::<$model>(instance, state) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFMUState(
                instance: fmi3Instance,
                state: fmi3FMUState,
            ) -> fmi3Status {
                unsafe { ffi3::set_fmu_state::<$model>(instance, state) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeFMUState(
                instance: fmi3Instance,
                state: *mut fmi3FMUState,
            ) -> fmi3Status {
                unsafe { ffi3::free_fmu_state::<$model>(instance, state) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                instance: fmi3Instance,
                state: fmi3FMUState,
                size: *mut usize,
            ) -> fmi3Status {
                unsafe { ffi3::serialized_fmu_state_size::<$model>(instance, state, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                instance: fmi3Instance,
                state: fmi3FMUState,
                serialized: *mut fmi3Byte,
                size: usize,
            ) -> fmi3Status {
                unsafe { ffi3::serialize_fmu_state::<$model>(instance, state, serialized, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                instance: fmi3Instance,
                serialized: *const fmi3Byte,
                size: usize,
                state: *mut fmi3FMUState,
            ) -> fmi3Status {
                unsafe { ffi3::deserialize_fmu_state::<$model>(instance, serialized, size, state) }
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
            pub unsafe extern "C" fn fmi3GetAdjointDerivative(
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
                unsafe {
                    ffi3::unsupported::<$model>(
                        instance,
                        "fmi3GetAdjointDerivative",
                        "not supported (providesAdjointDerivatives is false)",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterConfigurationMode(
                instance: fmi3Instance,
            ) -> fmi3Status {
                unsafe {
                    ffi3::unsupported::<$model>(
                        instance,
                        "fmi3EnterConfigurationMode",
                        "this FMU has no structural parameters (no configuration mode)",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitConfigurationMode(
                instance: fmi3Instance,
            ) -> fmi3Status {
                unsafe {
                    ffi3::unsupported::<$model>(
                        instance,
                        "fmi3ExitConfigurationMode",
                        "this FMU has no structural parameters (no configuration mode)",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalDecimal(
                instance: fmi3Instance,
                _vrs: *const fmi3ValueReference,
                _nvr: usize,
                _intervals: *mut f64,
                _qualifiers: *mut ::std::ffi::c_int,
            ) -> fmi3Status {
                unsafe {
                    ffi3::unsupported::<$model>(
                        instance,
                        "fmi3GetIntervalDecimal",
                        "this FMU has no clocks",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalFraction(
                instance: fmi3Instance,
                _vrs: *const fmi3ValueReference,
                _nvr: usize,
                _counters: *mut u64,
                _resolutions: *mut u64,
                _qualifiers: *mut ::std::ffi::c_int,
            ) -> fmi3Status {
                unsafe {
                    ffi3::unsupported::<$model>(
                        instance,
                        "fmi3GetIntervalFraction",
                        "this FMU has no clocks",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftDecimal(
                instance: fmi3Instance,
                _vrs: *const fmi3ValueReference,
                _nvr: usize,
                _shifts: *mut f64,
            ) -> fmi3Status {
                unsafe {
                    ffi3::unsupported::<$model>(
                        instance,
                        "fmi3GetShiftDecimal",
                        "this FMU has no clocks",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftFraction(
                instance: fmi3Instance,
                _vrs: *const fmi3ValueReference,
                _nvr: usize,
                _counters: *mut u64,
                _resolutions: *mut u64,
            ) -> fmi3Status {
                unsafe {
                    ffi3::unsupported::<$model>(
                        instance,
                        "fmi3GetShiftFraction",
                        "this FMU has no clocks",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalDecimal(
                instance: fmi3Instance,
                _vrs: *const fmi3ValueReference,
                _nvr: usize,
                _intervals: *const f64,
            ) -> fmi3Status {
                unsafe {
                    ffi3::unsupported::<$model>(
                        instance,
                        "fmi3SetIntervalDecimal",
                        "this FMU has no clocks",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalFraction(
                instance: fmi3Instance,
                _vrs: *const fmi3ValueReference,
                _nvr: usize,
                _counters: *const u64,
                _resolutions: *const u64,
            ) -> fmi3Status {
                unsafe {
                    ffi3::unsupported::<$model>(
                        instance,
                        "fmi3SetIntervalFraction",
                        "this FMU has no clocks",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftDecimal(
                instance: fmi3Instance,
                _vrs: *const fmi3ValueReference,
                _nvr: usize,
                _shifts: *const f64,
            ) -> fmi3Status {
                unsafe {
                    ffi3::unsupported::<$model>(
                        instance,
                        "fmi3SetShiftDecimal",
                        "this FMU has no clocks",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftFraction(
                instance: fmi3Instance,
                _vrs: *const fmi3ValueReference,
                _nvr: usize,
                _counters: *const u64,
                _resolutions: *const u64,
            ) -> fmi3Status {
                unsafe {
                    ffi3::unsupported::<$model>(
                        instance,
                        "fmi3SetShiftFraction",
                        "this FMU has no clocks",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(
                instance: fmi3Instance,
            ) -> fmi3Status {
                unsafe {
                    ffi3::unsupported::<$model>(
                        instance,
                        "fmi3EvaluateDiscreteStates",
                        "this FMU has no event mode (hasEventMode false)",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
                instance: fmi3Instance,
                _discrete_states_need_update: *mut fmi3Boolean,
                _terminate_simulation: *mut fmi3Boolean,
                _nominals_changed: *mut fmi3Boolean,
                _values_changed: *mut fmi3Boolean,
                _next_event_time_defined: *mut fmi3Boolean,
                _next_event_time: *mut f64,
            ) -> fmi3Status {
                unsafe {
                    ffi3::unsupported::<$model>(
                        instance,
                        "fmi3UpdateDiscreteStates",
                        "this FMU has no event mode (hasEventMode false)",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(
                instance: fmi3Instance,
            ) -> fmi3Status {
                unsafe {
                    ffi3::unsupported::<$model>(
                        instance,
                        "fmi3EnterContinuousTimeMode",
                        "this FMU supports Co-Simulation only (no Model Exchange)",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
                instance: fmi3Instance,
                _no_set_prior: fmi3Boolean,
                _enter_event_mode: *mut fmi3Boolean,
                _terminate_simulation: *mut fmi3Boolean,
            ) -> fmi3Status {
                unsafe {
                    ffi3::unsupported::<$model>(
                        instance,
                        "fmi3CompletedIntegratorStep",
                        "this FMU supports Co-Simulation only (no Model Exchange)",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetTime(instance: fmi3Instance, _time: f64) -> fmi3Status {
                unsafe {
                    ffi3::unsupported::<$model>(
                        instance,
                        "fmi3SetTime",
                        "this FMU supports Co-Simulation only (no Model Exchange)",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetContinuousStates(
                instance: fmi3Instance,
                _states: *const f64,
                _n: usize,
            ) -> fmi3Status {
                unsafe {
                    ffi3::unsupported::<$model>(
                        instance,
                        "fmi3SetContinuousStates",
                        "this FMU supports Co-Simulation only (no Model Exchange)",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
                instance: fmi3Instance,
                _derivatives: *mut f64,
                _n: usize,
            ) -> fmi3Status {
                unsafe {
                    ffi3::unsupported::<$model>(
                        instance,
                        "fmi3GetContinuousStateDerivatives",
                        "this FMU supports Co-Simulation only (no Model Exchange)",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetEventIndicators(
                instance: fmi3Instance,
                _indicators: *mut f64,
                _n: usize,
            ) -> fmi3Status {
                unsafe {
                    ffi3::unsupported::<$model>(
                        instance,
                        "fmi3GetEventIndicators",
                        "this FMU supports Co-Simulation only (no Model Exchange)",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStates(
                instance: fmi3Instance,
                _states: *mut f64,
                _n: usize,
            ) -> fmi3Status {
                unsafe {
                    ffi3::unsupported::<$model>(
                        instance,
                        "fmi3GetContinuousStates",
                        "this FMU supports Co-Simulation only (no Model Exchange)",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
                instance: fmi3Instance,
                _nominals: *mut f64,
                _n: usize,
            ) -> fmi3Status {
                unsafe {
                    ffi3::unsupported::<$model>(
                        instance,
                        "fmi3GetNominalsOfContinuousStates",
                        "this FMU supports Co-Simulation only (no Model Exchange)",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
                instance: fmi3Instance,
                _n: *mut usize,
            ) -> fmi3Status {
                unsafe {
                    ffi3::unsupported::<$model>(
                        instance,
                        "fmi3GetNumberOfEventIndicators",
                        "this FMU supports Co-Simulation only (no Model Exchange)",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
                instance: fmi3Instance,
                _n: *mut usize,
            ) -> fmi3Status {
                unsafe {
                    ffi3::unsupported::<$model>(
                        instance,
                        "fmi3GetNumberOfContinuousStates",
                        "this FMU supports Co-Simulation only (no Model Exchange)",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterStepMode(instance: fmi3Instance) -> fmi3Status {
                unsafe {
                    ffi3::unsupported::<$model>(
                        instance,
                        "fmi3EnterStepMode",
                        "this FMU has no event mode: fmi3ExitInitializationMode enters Step Mode",
                    )
                }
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
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DoStep(
                instance: fmi3Instance,
                current_communication_point: f64,
                communication_step_size: f64,
                no_set_fmu_state_prior_to_current_point: fmi3Boolean,
                event_handling_needed: *mut fmi3Boolean,
                terminate_simulation: *mut fmi3Boolean,
                early_return: *mut fmi3Boolean,
                last_successful_time: *mut f64,
            ) -> fmi3Status {
                unsafe {
                    ffi3::do_step::<$model>(
                        instance,
                        current_communication_point,
                        communication_step_size,
                        no_set_fmu_state_prior_to_current_point,
                        event_handling_needed,
                        terminate_simulation,
                        early_return,
                        last_successful_time,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ActivateModelPartition(
                instance: fmi3Instance,
                _clock_reference: fmi3ValueReference,
                _activation_time: f64,
            ) -> fmi3Status {
                unsafe {
                    ffi3::unsupported::<$model>(
                        instance,
                        "fmi3ActivateModelPartition",
                        "this FMU supports Co-Simulation only (no Scheduled Execution)",
                    )
                }
            }
        };
    };
}
