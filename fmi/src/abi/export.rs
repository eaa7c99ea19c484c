//! `export_fmu!`: a model's shared library in one line. The macro defines every FMI 2.0 and FMI 3.0
//! Co-Simulation function as a C symbol that forwards to its namesake in [`crate::abi::fmi2`] or
//! [`crate::abi::fmi3`] for the model given, and checks each symbol's type against the standard's headers
//! (fmi-sys's `...TYPE` definitions). This list is the only place that names the C symbols; their bodies are
//! written once, generic over the model.

/// Exports `$model` (a type implementing [`crate::Model`]) as an FMU's shared library, in a `cdylib` crate:
///
/// ```ignore
/// agv_fmi::export_fmu!(agv_fmu_plant_model::PlantModel);
/// ```
///
/// The crate's build script should limit the exported symbols to `fmi2*` and `fmi3*` (see
/// `fmi/cdylib/build.rs`).
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        const _: () = {
            use ::std::ffi::c_char;
            use $crate::abi::fmi_sys::fmi2::*;
            use $crate::abi::fmi_sys::fmi3::*;
            type Exported = $model;
            $crate::forward_generic! { $crate::abi::fmi2; Exported;
                fmi2GetTypesPlatform: fmi2GetTypesPlatformTYPE () -> *const c_char;
                fmi2GetVersion: fmi2GetVersionTYPE () -> *const c_char;
                fmi2Instantiate: fmi2InstantiateTYPE (
                    instance_name: fmi2String, fmu_type: fmi2Type, guid: fmi2String, resource_location: fmi2String,
                    functions: *const fmi2CallbackFunctions, visible: fmi2Boolean, logging_on: fmi2Boolean
                ) -> fmi2Component;
                fmi2FreeInstance: fmi2FreeInstanceTYPE (c: fmi2Component) -> ();
                fmi2SetDebugLogging: fmi2SetDebugLoggingTYPE (
                    c: fmi2Component, logging_on: fmi2Boolean, n: usize, categories: *const fmi2String
                ) -> fmi2Status;
                fmi2SetupExperiment: fmi2SetupExperimentTYPE (
                    c: fmi2Component, tolerance_defined: fmi2Boolean, tolerance: fmi2Real, start_time: fmi2Real,
                    stop_time_defined: fmi2Boolean, stop_time: fmi2Real
                ) -> fmi2Status;
                fmi2EnterInitializationMode: fmi2EnterInitializationModeTYPE (c: fmi2Component) -> fmi2Status;
                fmi2ExitInitializationMode: fmi2ExitInitializationModeTYPE (c: fmi2Component) -> fmi2Status;
                fmi2Terminate: fmi2TerminateTYPE (c: fmi2Component) -> fmi2Status;
                fmi2Reset: fmi2ResetTYPE (c: fmi2Component) -> fmi2Status;
                fmi2DoStep: fmi2DoStepTYPE (
                    c: fmi2Component, current: fmi2Real, step: fmi2Real, no_set_prior: fmi2Boolean
                ) -> fmi2Status;
            }
            $crate::forward_fmi2_values! { Exported;
                fmi2GetReal: fmi2GetRealTYPE, fmi2SetReal: fmi2SetRealTYPE, fmi2Real;
                fmi2GetInteger: fmi2GetIntegerTYPE, fmi2SetInteger: fmi2SetIntegerTYPE, fmi2Integer;
                fmi2GetBoolean: fmi2GetBooleanTYPE, fmi2SetBoolean: fmi2SetBooleanTYPE, fmi2Boolean;
                fmi2GetString: fmi2GetStringTYPE, fmi2SetString: fmi2SetStringTYPE, fmi2String;
            }
            $crate::forward_fmi2_statuses! { Exported;
                fmi2GetStatus: fmi2GetStatusTYPE, fmi2Status;
                fmi2GetRealStatus: fmi2GetRealStatusTYPE, fmi2Real;
                fmi2GetIntegerStatus: fmi2GetIntegerStatusTYPE, fmi2Integer;
                fmi2GetBooleanStatus: fmi2GetBooleanStatusTYPE, fmi2Boolean;
                fmi2GetStringStatus: fmi2GetStringStatusTYPE, fmi2String;
            }
            $crate::forward_generic! { $crate::abi::fmi3; Exported;
                fmi3GetVersion: fmi3GetVersionTYPE () -> *const c_char;
                fmi3InstantiateCoSimulation: fmi3InstantiateCoSimulationTYPE (
                    instance_name: fmi3String, token: fmi3String, resource_path: fmi3String, visible: fmi3Boolean,
                    logging_on: fmi3Boolean, event_mode_used: fmi3Boolean, early_return_allowed: fmi3Boolean,
                    required_intermediate: *const fmi3ValueReference, n_required_intermediate: usize,
                    environment: fmi3InstanceEnvironment, log_message: fmi3LogMessageCallback,
                    intermediate_update: fmi3IntermediateUpdateCallback
                ) -> fmi3Instance;
                fmi3FreeInstance: fmi3FreeInstanceTYPE (instance: fmi3Instance) -> ();
                fmi3SetDebugLogging: fmi3SetDebugLoggingTYPE (
                    instance: fmi3Instance, logging_on: fmi3Boolean, n: usize, categories: *const fmi3String
                ) -> fmi3Status;
                fmi3EnterInitializationMode: fmi3EnterInitializationModeTYPE (
                    instance: fmi3Instance, tolerance_defined: fmi3Boolean, tolerance: fmi3Float64,
                    start_time: fmi3Float64, stop_time_defined: fmi3Boolean, stop_time: fmi3Float64
                ) -> fmi3Status;
                fmi3ExitInitializationMode: fmi3ExitInitializationModeTYPE (instance: fmi3Instance) -> fmi3Status;
                fmi3Terminate: fmi3TerminateTYPE (instance: fmi3Instance) -> fmi3Status;
                fmi3Reset: fmi3ResetTYPE (instance: fmi3Instance) -> fmi3Status;
                fmi3DoStep: fmi3DoStepTYPE (
                    instance: fmi3Instance, current: fmi3Float64, step: fmi3Float64, no_set_prior: fmi3Boolean,
                    event_handling_needed: *mut fmi3Boolean, terminate_simulation: *mut fmi3Boolean,
                    early_return: *mut fmi3Boolean, last_successful_time: *mut fmi3Float64
                ) -> fmi3Status;
                fmi3GetNumberOfVariableDependencies: fmi3GetNumberOfVariableDependenciesTYPE (
                    instance: fmi3Instance, vr: fmi3ValueReference, n: *mut usize
                ) -> fmi3Status;
                fmi3GetVariableDependencies: fmi3GetVariableDependenciesTYPE (
                    instance: fmi3Instance, dependent: fmi3ValueReference, element_dependent: *mut usize,
                    independents: *mut fmi3ValueReference, element_independent: *mut usize,
                    kinds: *mut fmi3DependencyKind, n: usize
                ) -> fmi3Status;
            }
            $crate::forward_fmu_state! { Exported;
                $crate::abi::fmi2 => (fmi2Component, fmi2FMUstate, fmi2Byte, fmi2Status)
                    fmi2GetFMUstate: fmi2GetFMUstateTYPE, fmi2SetFMUstate: fmi2SetFMUstateTYPE,
                    fmi2FreeFMUstate: fmi2FreeFMUstateTYPE, fmi2DeSerializeFMUstate: fmi2DeSerializeFMUstateTYPE,
                    fmi2SerializedFMUstateSize: fmi2SerializedFMUstateSizeTYPE,
                    fmi2SerializeFMUstate: fmi2SerializeFMUstateTYPE;
                $crate::abi::fmi3 => (fmi3Instance, fmi3FMUState, fmi3Byte, fmi3Status)
                    fmi3GetFMUState: fmi3GetFMUStateTYPE, fmi3SetFMUState: fmi3SetFMUStateTYPE,
                    fmi3FreeFMUState: fmi3FreeFMUStateTYPE, fmi3DeserializeFMUState: fmi3DeserializeFMUStateTYPE,
                    fmi3SerializedFMUStateSize: fmi3SerializedFMUStateSizeTYPE,
                    fmi3SerializeFMUState: fmi3SerializeFMUStateTYPE;
            }
            $crate::forward_fmi3_values! { Exported;
                fmi3GetFloat64: fmi3GetFloat64TYPE, fmi3SetFloat64: fmi3SetFloat64TYPE, fmi3Float64;
                fmi3GetInt32: fmi3GetInt32TYPE, fmi3SetInt32: fmi3SetInt32TYPE, fmi3Int32;
                fmi3GetBoolean: fmi3GetBooleanTYPE, fmi3SetBoolean: fmi3SetBooleanTYPE, fmi3Boolean;
            }
            $crate::forward_co_simulation_only! { Exported;
                fmi3InstantiateModelExchange: fmi3InstantiateModelExchangeTYPE (
                    name: fmi3String, token: fmi3String, resource_path: fmi3String, visible: fmi3Boolean,
                    logging_on: fmi3Boolean, environment: fmi3InstanceEnvironment,
                    log_message: fmi3LogMessageCallback
                ) => (log_message, environment);
                fmi3InstantiateScheduledExecution: fmi3InstantiateScheduledExecutionTYPE (
                    name: fmi3String, token: fmi3String, resource_path: fmi3String, visible: fmi3Boolean,
                    logging_on: fmi3Boolean, environment: fmi3InstanceEnvironment,
                    log_message: fmi3LogMessageCallback, clock_update: fmi3ClockUpdateCallback,
                    lock: fmi3LockPreemptionCallback, unlock: fmi3UnlockPreemptionCallback
                ) => (log_message, environment);
            }
            $crate::forward_absent_arrays! { Exported;
                fmi3GetFloat32: fmi3GetFloat32TYPE, fmi3SetFloat32: fmi3SetFloat32TYPE, "Float32", fmi3Float32;
                fmi3GetInt8: fmi3GetInt8TYPE, fmi3SetInt8: fmi3SetInt8TYPE, "Int8", fmi3Int8;
                fmi3GetUInt8: fmi3GetUInt8TYPE, fmi3SetUInt8: fmi3SetUInt8TYPE, "UInt8", fmi3UInt8;
                fmi3GetInt16: fmi3GetInt16TYPE, fmi3SetInt16: fmi3SetInt16TYPE, "Int16", fmi3Int16;
                fmi3GetUInt16: fmi3GetUInt16TYPE, fmi3SetUInt16: fmi3SetUInt16TYPE, "UInt16", fmi3UInt16;
                fmi3GetUInt32: fmi3GetUInt32TYPE, fmi3SetUInt32: fmi3SetUInt32TYPE, "UInt32", fmi3UInt32;
                fmi3GetInt64: fmi3GetInt64TYPE, fmi3SetInt64: fmi3SetInt64TYPE, "Int64", fmi3Int64;
                fmi3GetUInt64: fmi3GetUInt64TYPE, fmi3SetUInt64: fmi3SetUInt64TYPE, "UInt64", fmi3UInt64;
                fmi3GetString: fmi3GetStringTYPE, fmi3SetString: fmi3SetStringTYPE, "String", fmi3String;
            }
            $crate::forward_absent_type! { Exported;
                fmi3GetBinary: fmi3GetBinaryTYPE, "Binary" (sizes: *mut usize, values: *mut fmi3Binary, n: usize);
                fmi3GetClock: fmi3GetClockTYPE, "Clock" (values: *mut fmi3Clock);
                fmi3SetBinary: fmi3SetBinaryTYPE, "Binary" (sizes: *const usize, values: *const fmi3Binary, n: usize);
                fmi3SetClock: fmi3SetClockTYPE, "Clock" (values: *const fmi3Clock);
                fmi3GetIntervalDecimal: fmi3GetIntervalDecimalTYPE, "Clock" (
                    intervals: *mut fmi3Float64, qualifiers: *mut fmi3IntervalQualifier
                );
                fmi3GetIntervalFraction: fmi3GetIntervalFractionTYPE, "Clock" (
                    counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64, qualifiers: *mut fmi3IntervalQualifier
                );
                fmi3GetShiftDecimal: fmi3GetShiftDecimalTYPE, "Clock" (shifts: *mut fmi3Float64);
                fmi3GetShiftFraction: fmi3GetShiftFractionTYPE, "Clock" (
                    counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64
                );
                fmi3SetIntervalDecimal: fmi3SetIntervalDecimalTYPE, "Clock" (intervals: *const fmi3Float64);
                fmi3SetIntervalFraction: fmi3SetIntervalFractionTYPE, "Clock" (
                    counters: *const fmi3UInt64, resolutions: *const fmi3UInt64
                );
                fmi3SetShiftDecimal: fmi3SetShiftDecimalTYPE, "Clock" (shifts: *const fmi3Float64);
                fmi3SetShiftFraction: fmi3SetShiftFractionTYPE, "Clock" (
                    counters: *const fmi3UInt64, resolutions: *const fmi3UInt64
                );
            }
            $crate::forward_unsupported! { Exported; fmi2Component, fmi2Status;
                fmi2GetDirectionalDerivative: fmi2GetDirectionalDerivativeTYPE (
                    unknown: *const fmi2ValueReference, n_unknown: usize, known: *const fmi2ValueReference,
                    n_known: usize, dv_known: *const fmi2Real, dv_unknown: *mut fmi2Real
                ) => "directional derivatives are not provided (providesDirectionalDerivative is false)";
                fmi2SetRealInputDerivatives: fmi2SetRealInputDerivativesTYPE (
                    vr: *const fmi2ValueReference, n: usize, order: *const fmi2Integer, value: *const fmi2Real
                ) => "input derivatives are not supported (canInterpolateInputs is false)";
                fmi2GetRealOutputDerivatives: fmi2GetRealOutputDerivativesTYPE (
                    vr: *const fmi2ValueReference, n: usize, order: *const fmi2Integer, value: *mut fmi2Real
                ) => "output derivatives are not provided (maxOutputDerivativeOrder is 0)";
                fmi2CancelStep: fmi2CancelStepTYPE ()
                    => "doStep always completes synchronously: there is no step to cancel";
            }
            $crate::forward_unsupported! { Exported; fmi3Instance, fmi3Status;
                fmi3EnterEventMode: fmi3EnterEventModeTYPE () => "event mode is not supported (hasEventMode is false)";
                fmi3EnterStepMode: fmi3EnterStepModeTYPE () => "only needed with event mode, which is not supported";
                fmi3EnterConfigurationMode: fmi3EnterConfigurationModeTYPE () => "there are no structural parameters";
                fmi3ExitConfigurationMode: fmi3ExitConfigurationModeTYPE () => "there are no structural parameters";
                fmi3EvaluateDiscreteStates: fmi3EvaluateDiscreteStatesTYPE () => "event mode is not supported";
                fmi3UpdateDiscreteStates: fmi3UpdateDiscreteStatesTYPE (
                    a: *mut fmi3Boolean, b: *mut fmi3Boolean, c: *mut fmi3Boolean, d: *mut fmi3Boolean,
                    e: *mut fmi3Boolean, t: *mut fmi3Float64
                ) => "event mode is not supported";
                fmi3GetDirectionalDerivative: fmi3GetDirectionalDerivativeTYPE (
                    u: *const fmi3ValueReference, nu: usize, k: *const fmi3ValueReference, nk: usize,
                    s: *const fmi3Float64, ns: usize, v: *mut fmi3Float64, nv: usize
                ) => "directional derivatives are not provided";
                fmi3GetAdjointDerivative: fmi3GetAdjointDerivativeTYPE (
                    u: *const fmi3ValueReference, nu: usize, k: *const fmi3ValueReference, nk: usize,
                    s: *const fmi3Float64, ns: usize, v: *mut fmi3Float64, nv: usize
                ) => "adjoint derivatives are not provided";
                fmi3GetOutputDerivatives: fmi3GetOutputDerivativesTYPE (
                    v: *const fmi3ValueReference, n: usize, o: *const fmi3Int32, x: *mut fmi3Float64, nx: usize
                ) => "output derivatives are not provided (maxOutputDerivativeOrder is 0)";
                fmi3ActivateModelPartition: fmi3ActivateModelPartitionTYPE (
                    c: fmi3ValueReference, t: fmi3Float64
                ) => "Scheduled Execution is not supported";
            }
            $crate::forward_model_exchange! { Exported;
                fmi3EnterContinuousTimeMode: fmi3EnterContinuousTimeModeTYPE ();
                fmi3CompletedIntegratorStep: fmi3CompletedIntegratorStepTYPE (
                    n: fmi3Boolean, e: *mut fmi3Boolean, t: *mut fmi3Boolean
                );
                fmi3SetTime: fmi3SetTimeTYPE (t: fmi3Float64);
                fmi3SetContinuousStates: fmi3SetContinuousStatesTYPE (x: *const fmi3Float64, n: usize);
                fmi3GetContinuousStateDerivatives: fmi3GetContinuousStateDerivativesTYPE (
                    x: *mut fmi3Float64, n: usize
                );
                fmi3GetEventIndicators: fmi3GetEventIndicatorsTYPE (x: *mut fmi3Float64, n: usize);
                fmi3GetContinuousStates: fmi3GetContinuousStatesTYPE (x: *mut fmi3Float64, n: usize);
                fmi3GetNominalsOfContinuousStates: fmi3GetNominalsOfContinuousStatesTYPE (
                    x: *mut fmi3Float64, n: usize
                );
                fmi3GetNumberOfEventIndicators: fmi3GetNumberOfEventIndicatorsTYPE (n: *mut usize);
                fmi3GetNumberOfContinuousStates: fmi3GetNumberOfContinuousStatesTYPE (n: *mut usize);
            }
        };
    };
}

/// C symbols `$name` that forward to `$path::$name::<$model>`.
#[doc(hidden)]
#[macro_export]
macro_rules! forward_generic {
    ($path:path; $model:ty; $($name:ident : $ty:ident ($($arg:ident : $argty:ty),*) -> $ret:ty;)*) => {$(
        /// # Safety
        /// Pointers as the FMI standard requires of an importer.
        #[no_mangle]
        pub unsafe extern "C" fn $name($($arg: $argty),*) -> $ret {
            use $path as abi;
            unsafe { abi::$name::<$model>($($arg),*) }
        }
        const _: $ty = Some($name);
    )*};
}

/// The six FMU-state functions of each FMI version (get, set, free, size, serialise, deserialise), forwarded as
/// [`forward_generic`] does. Both versions give them one shape over their own instance, state, byte and status
/// types, named in brackets after the module that implements them.
#[doc(hidden)]
#[macro_export]
macro_rules! forward_fmu_state {
    ($model:ty; $(
        $path:path => ($instance:ty, $state:ty, $byte:ty, $status:ty)
        $get:ident : $get_ty:ident, $set:ident : $set_ty:ident, $free:ident : $free_ty:ident,
        $deserialize:ident : $deserialize_ty:ident, $size:ident : $size_ty:ident,
        $serialize:ident : $serialize_ty:ident;
    )*) => {$(
        $crate::forward_generic! { $path; $model;
            $get: $get_ty (c: $instance, state: *mut $state) -> $status;
            $set: $set_ty (c: $instance, state: $state) -> $status;
            $free: $free_ty (c: $instance, state: *mut $state) -> $status;
            $size: $size_ty (c: $instance, state: $state, size: *mut usize) -> $status;
            $serialize: $serialize_ty (c: $instance, state: $state, bytes: *mut $byte, size: usize) -> $status;
            $deserialize: $deserialize_ty (c: $instance, bytes: *const $byte, size: usize, state: *mut $state)
                -> $status;
        }
    )*};
}

/// FMI 2 get and set pairs of one variable type, `(c, vr, n, value)`, forwarded as [`forward_generic`] does.
#[doc(hidden)]
#[macro_export]
macro_rules! forward_fmi2_values {
    ($model:ty; $($get:ident : $get_ty:ident, $set:ident : $set_ty:ident, $value:ty;)*) => {
        $crate::forward_generic! { $crate::abi::fmi2; $model; $(
            $get: $get_ty (c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *mut $value)
                -> fmi2Status;
            $set: $set_ty (c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *const $value)
                -> fmi2Status;
        )* }
    };
}

/// FMI 2 status queries of one value type, `(c, kind, value)`, forwarded as [`forward_generic`] does.
#[doc(hidden)]
#[macro_export]
macro_rules! forward_fmi2_statuses {
    ($model:ty; $($name:ident : $ty:ident, $value:ty;)*) => {
        $crate::forward_generic! { $crate::abi::fmi2; $model; $(
            $name: $ty (c: fmi2Component, kind: fmi2StatusKind, value: *mut $value) -> fmi2Status;
        )* }
    };
}

/// FMI 3 get and set pairs of one variable type, `(instance, vr, n_vr, values, n_values)`, forwarded as
/// [`forward_generic`] does.
#[doc(hidden)]
#[macro_export]
macro_rules! forward_fmi3_values {
    ($model:ty; $($get:ident : $get_ty:ident, $set:ident : $set_ty:ident, $value:ty;)*) => {
        $crate::forward_generic! { $crate::abi::fmi3; $model; $(
            $get: $get_ty (
                instance: fmi3Instance, vr: *const fmi3ValueReference, n_vr: usize, values: *mut $value,
                n_values: usize
            ) -> fmi3Status;
            $set: $set_ty (
                instance: fmi3Instance, vr: *const fmi3ValueReference, n_vr: usize, values: *const $value,
                n_values: usize
            ) -> fmi3Status;
        )* }
    };
}

/// FMI 3 instantiations of interfaces other than Co-Simulation: [`crate::abi::fmi3::co_simulation_only`], with
/// the importer's logger and environment named after `=>`.
#[doc(hidden)]
#[macro_export]
macro_rules! forward_co_simulation_only {
    ($model:ty; $($name:ident : $ty:ident ($($arg:ident : $argty:ty),*) => ($log:ident, $env:ident);)*) => {$(
        /// # Safety
        /// Pointers as the FMI standard requires of an importer.
        #[no_mangle]
        pub unsafe extern "C" fn $name($($arg: $argty),*) -> fmi3Instance {
            $(let _ = $arg;)*
            $crate::abi::fmi3::co_simulation_only($log, $env, stringify!($name))
        }
        const _: $ty = Some($name);
    )*};
}

/// FMI 3 get and set functions of types the models have no variables of: [`crate::abi::fmi3::absent_type`].
#[doc(hidden)]
#[macro_export]
macro_rules! forward_absent_type {
    ($model:ty; $($name:ident : $ty:ident, $what:literal ($($arg:ident : $argty:ty),*);)*) => {$(
        /// # Safety
        /// `instance` from fmi3InstantiateCoSimulation.
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            n_vr: usize
            $(, $arg: $argty)*
        ) -> fmi3Status {
            $(let _ = $arg;)*
            unsafe { $crate::abi::fmi3::absent_type::<$model>(instance, vr, n_vr, stringify!($name), $what) }
        }
        const _: $ty = Some($name);
    )*};
}

/// [`forward_absent_type`] for the array getters and setters of the types the FMUs have no variables of: each
/// pair written once, the getter taking `*mut` values and the setter `*const`.
#[doc(hidden)]
#[macro_export]
macro_rules! forward_absent_arrays {
    ($model:ty; $($get:ident : $get_ty:ident, $set:ident : $set_ty:ident, $what:literal, $elem:ty;)*) => {
        $crate::forward_absent_type! { $model;
            $($get: $get_ty, $what (values: *mut $elem, n: usize);
              $set: $set_ty, $what (values: *const $elem, n: usize);)*
        }
    };
}

/// FMI 3 Model Exchange functions, which a Co-Simulation-only FMU refuses: [`forward_unsupported`] with its
/// reason given once.
#[doc(hidden)]
#[macro_export]
macro_rules! forward_model_exchange {
    ($model:ty; $($name:ident : $ty:ident ($($arg:ident : $argty:ty),*);)*) => {
        $crate::forward_unsupported! { $model; fmi3Instance, fmi3Status;
            $($name: $ty ($($arg: $argty),*) => "Model Exchange is not supported";)*
        }
    };
}

/// Functions of interfaces the FMUs do not provide, of either version: [`crate::abi::call::unsupported`].
#[doc(hidden)]
#[macro_export]
macro_rules! forward_unsupported {
    (
        $model:ty; $instance:ty, $status:ty;
        $($name:ident : $ty:ident ($($arg:ident : $argty:ty),*) => $why:literal;)*
    ) => {$(
        /// # Safety
        /// `instance` from the library's instantiate.
        #[no_mangle]
        pub unsafe extern "C" fn $name(instance: $instance $(, $arg: $argty)*) -> $status {
            $(let _ = $arg;)*
            unsafe { $crate::abi::call::unsupported::<$model>(instance, stringify!($name), $why) }
        }
        const _: $ty = Some($name);
    )*};
}
