//! FMI 3.0 Co-Simulation: every function of the FMI 3.0 API, so that importers resolve all symbols. Model
//! Exchange, Scheduled Execution, clocks and event mode are answered with Error and a message.

use super::{code, guard, refuse, slice, slice_mut, state, text, with_instance, write_out, Handle};
use crate::Exported;
use agv_fmu::instance::{Instance, Outcome, Status};
use agv_fmu::model::Model;
use agv_fmu::numbering::{Numbering, Reference};
use agv_fmu::variable::{Causality, Value, VarType};
use fmi_sys::fmi3::*;
use std::ffi::{c_char, CString};

#[no_mangle]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}
const _: fmi3GetVersionTYPE = Some(fmi3GetVersion);

/// A sink that forwards to the importer's logger (which may be absent: then nothing is logged).
fn sink(logger: fmi3LogMessageCallback, environment: fmi3InstanceEnvironment) -> agv_fmu::instance::LogSink {
    Box::new(move |status, category, message| {
        if let Some(log) = logger {
            let category = CString::new(category).unwrap_or_default();
            let message = CString::new(message.replace('\0', " ")).unwrap_or_default();
            // SAFETY: the importer's callback with its own environment and valid C strings.
            unsafe { log(environment, code(status), category.as_ptr(), message.as_ptr()) };
        }
    })
}

/// # Safety
/// Pointers as the FMI 3.0 standard requires of an importer.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instance_name: fmi3String,
    token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    _early_return_allowed: fmi3Boolean,
    _required_intermediate: *const fmi3ValueReference,
    _n_required_intermediate: usize,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _intermediate_update: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    guard(std::ptr::null_mut(), || {
        let log = sink(log_message, environment);
        let fail = |message: String| {
            log(Status::Error, "logStatusError", &format!("fmi3InstantiateCoSimulation: {message}"));
            std::ptr::null_mut()
        };
        let Some(name) = text(instance_name) else { return fail("instanceName is NULL".into()) };
        let expected = Exported::info().token();
        match text(token) {
            Some(t) if t == expected => {}
            other => return fail(format!("instantiationToken {other:?} does not match this binary's {expected}")),
        }
        if event_mode_used {
            return fail("event mode is not supported (hasEventMode is false)".into());
        }
        Handle::new_instance(Instance::new(name, log, logging_on, Numbering::Fmi3))
    })
}
const _: fmi3InstantiateCoSimulationTYPE = Some(fmi3InstantiateCoSimulation);

/// Model Exchange is not provided: logs and returns NULL.
///
/// # Safety
/// Pointers as the standard requires.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    _name: fmi3String,
    _token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    _logging_on: fmi3Boolean,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    guard(std::ptr::null_mut(), || {
        sink(log_message, environment)(
            Status::Error,
            "logStatusError",
            "fmi3InstantiateModelExchange: this FMU supports Co-Simulation only",
        );
        std::ptr::null_mut()
    })
}
const _: fmi3InstantiateModelExchangeTYPE = Some(fmi3InstantiateModelExchange);

/// Scheduled Execution is not provided: logs and returns NULL.
///
/// # Safety
/// Pointers as the standard requires.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    _name: fmi3String,
    _token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    _logging_on: fmi3Boolean,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _clock_update: fmi3ClockUpdateCallback,
    _lock: fmi3LockPreemptionCallback,
    _unlock: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    guard(std::ptr::null_mut(), || {
        sink(log_message, environment)(
            Status::Error,
            "logStatusError",
            "fmi3InstantiateScheduledExecution: this FMU supports Co-Simulation only",
        );
        std::ptr::null_mut()
    })
}
const _: fmi3InstantiateScheduledExecutionTYPE = Some(fmi3InstantiateScheduledExecution);

/// # Safety
/// `instance` from fmi3InstantiateCoSimulation, not used afterwards.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    guard((), || Handle::free(instance))
}
const _: fmi3FreeInstanceTYPE = Some(fmi3FreeInstance);

/// # Safety
/// Pointers as the standard requires.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    logging_on: fmi3Boolean,
    n: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    with_instance(instance, "fmi3SetDebugLogging", |inst| {
        let names: Vec<String> =
            slice(categories, n, "categories")?.iter().map(|&c| text(c).unwrap_or_default()).collect();
        inst.set_debug_logging(logging_on, &names)
    })
}
const _: fmi3SetDebugLoggingTYPE = Some(fmi3SetDebugLogging);

/// # Safety
/// `instance` from fmi3InstantiateCoSimulation.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    _tolerance_defined: fmi3Boolean,
    _tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    let stop_time = stop_time_defined.then_some(stop_time);
    with_instance(instance, "fmi3EnterInitializationMode", |inst| {
        inst.setup_experiment(start_time, stop_time)?;
        inst.enter_initialization()
    })
}
const _: fmi3EnterInitializationModeTYPE = Some(fmi3EnterInitializationMode);

/// # Safety
/// `instance` from fmi3InstantiateCoSimulation.
#[no_mangle]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
    with_instance(instance, "fmi3ExitInitializationMode", |inst| inst.exit_initialization())
}
const _: fmi3ExitInitializationModeTYPE = Some(fmi3ExitInitializationMode);

/// # Safety
/// `instance` from fmi3InstantiateCoSimulation.
#[no_mangle]
pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
    with_instance(instance, "fmi3Terminate", |inst| inst.terminate())
}
const _: fmi3TerminateTYPE = Some(fmi3Terminate);

/// # Safety
/// `instance` from fmi3InstantiateCoSimulation.
#[no_mangle]
pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
    with_instance(instance, "fmi3Reset", |inst| inst.reset())
}
const _: fmi3ResetTYPE = Some(fmi3Reset);

/// Checks that as many values as value references are passed (FMI 3 passes both counts).
fn same_count(n_vr: usize, n_values: usize) -> Outcome<()> {
    if n_vr == n_values {
        Ok(())
    } else {
        refuse(format!("{n_vr} value references but {n_values} values (all variables here are scalars)"))
    }
}

/// # Safety
/// Arrays as the standard requires.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFloat64(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    with_instance(instance, "fmi3GetFloat64", |inst| {
        same_count(n_vr, n_values)?;
        let out = slice_mut(values, n_values, "values")?;
        for (slot, &r) in out.iter_mut().zip(slice(vr, n_vr, "valueReferences")?) {
            *slot = inst.get(r, VarType::Real)?.real();
        }
        Ok(())
    })
}
const _: fmi3GetFloat64TYPE = Some(fmi3GetFloat64);

/// Gets `n_vr` values of type `ty` converted by `convert` (the FMI 3 getter's arguments, passed through).
#[allow(clippy::too_many_arguments)]
unsafe fn get<T>(
    instance: fmi3Instance,
    function: &str,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut T,
    n_values: usize,
    ty: VarType,
    convert: fn(Value) -> T,
) -> fmi3Status {
    with_instance(instance, function, |inst| {
        same_count(n_vr, n_values)?;
        let out = slice_mut(values, n_values, "values")?;
        for (slot, &r) in out.iter_mut().zip(slice(vr, n_vr, "valueReferences")?) {
            *slot = convert(inst.get(r, ty)?);
        }
        Ok(())
    })
}

/// # Safety
/// Arrays as the standard requires.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt32(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut fmi3Int32,
    n_values: usize,
) -> fmi3Status {
    get(instance, "fmi3GetInt32", vr, n_vr, values, n_values, VarType::Integer, |v| {
        if let Value::Integer(i) = v {
            i
        } else {
            0
        }
    })
}
const _: fmi3GetInt32TYPE = Some(fmi3GetInt32);

/// # Safety
/// Arrays as the standard requires.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetBoolean(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    get(instance, "fmi3GetBoolean", vr, n_vr, values, n_values, VarType::Boolean, |v| matches!(v, Value::Boolean(true)))
}
const _: fmi3GetBooleanTYPE = Some(fmi3GetBoolean);

/// Sets `values` converted by `convert`; the time variable cannot be set.
unsafe fn set<T: Copy>(
    instance: fmi3Instance,
    function: &str,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *const T,
    n_values: usize,
    convert: fn(T) -> Value,
) -> fmi3Status {
    with_instance(instance, function, |inst| {
        same_count(n_vr, n_values)?;
        for (&r, &v) in slice(vr, n_vr, "valueReferences")?.iter().zip(slice(values, n_values, "values")?) {
            inst.set(r, convert(v))?;
        }
        Ok(())
    })
}

/// # Safety
/// Arrays as the standard requires.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFloat64(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *const fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    set(instance, "fmi3SetFloat64", vr, n_vr, values, n_values, Value::Real)
}
const _: fmi3SetFloat64TYPE = Some(fmi3SetFloat64);

/// # Safety
/// Arrays as the standard requires.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt32(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *const fmi3Int32,
    n_values: usize,
) -> fmi3Status {
    set(instance, "fmi3SetInt32", vr, n_vr, values, n_values, Value::Integer)
}
const _: fmi3SetInt32TYPE = Some(fmi3SetInt32);

/// # Safety
/// Arrays as the standard requires.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetBoolean(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *const fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    set(instance, "fmi3SetBoolean", vr, n_vr, values, n_values, Value::Boolean)
}
const _: fmi3SetBooleanTYPE = Some(fmi3SetBoolean);

/// Get and set of types this model has no variables of: fine for zero value references, Error otherwise.
macro_rules! absent_type {
    ($($name:ident : $ty:ident, $what:literal ( $($arg:ident : $argty:ty),* );)*) => {$(
        /// # Safety
        /// `instance` from fmi3InstantiateCoSimulation.
        #[no_mangle]
        pub unsafe extern "C" fn $name(instance: fmi3Instance, vr: *const fmi3ValueReference, n_vr: usize $(, $arg: $argty)*) -> fmi3Status {
            $(let _ = $arg;)*
            with_instance(instance, stringify!($name), |_| match slice(vr, n_vr, "valueReferences")?.first() {
                None => Ok(()),
                Some(r) => refuse(format!("value reference {r} is not a {}: this model has no {} variables", $what, $what)),
            })
        }
        const _: $ty = Some($name);
    )*};
}

absent_type! {
    fmi3GetFloat32: fmi3GetFloat32TYPE, "Float32" (values: *mut fmi3Float32, n: usize);
    fmi3GetInt8: fmi3GetInt8TYPE, "Int8" (values: *mut fmi3Int8, n: usize);
    fmi3GetUInt8: fmi3GetUInt8TYPE, "UInt8" (values: *mut fmi3UInt8, n: usize);
    fmi3GetInt16: fmi3GetInt16TYPE, "Int16" (values: *mut fmi3Int16, n: usize);
    fmi3GetUInt16: fmi3GetUInt16TYPE, "UInt16" (values: *mut fmi3UInt16, n: usize);
    fmi3GetUInt32: fmi3GetUInt32TYPE, "UInt32" (values: *mut fmi3UInt32, n: usize);
    fmi3GetInt64: fmi3GetInt64TYPE, "Int64" (values: *mut fmi3Int64, n: usize);
    fmi3GetUInt64: fmi3GetUInt64TYPE, "UInt64" (values: *mut fmi3UInt64, n: usize);
    fmi3GetString: fmi3GetStringTYPE, "String" (values: *mut fmi3String, n: usize);
    fmi3GetBinary: fmi3GetBinaryTYPE, "Binary" (sizes: *mut usize, values: *mut fmi3Binary, n: usize);
    fmi3GetClock: fmi3GetClockTYPE, "Clock" (values: *mut fmi3Clock);
    fmi3SetFloat32: fmi3SetFloat32TYPE, "Float32" (values: *const fmi3Float32, n: usize);
    fmi3SetInt8: fmi3SetInt8TYPE, "Int8" (values: *const fmi3Int8, n: usize);
    fmi3SetUInt8: fmi3SetUInt8TYPE, "UInt8" (values: *const fmi3UInt8, n: usize);
    fmi3SetInt16: fmi3SetInt16TYPE, "Int16" (values: *const fmi3Int16, n: usize);
    fmi3SetUInt16: fmi3SetUInt16TYPE, "UInt16" (values: *const fmi3UInt16, n: usize);
    fmi3SetUInt32: fmi3SetUInt32TYPE, "UInt32" (values: *const fmi3UInt32, n: usize);
    fmi3SetInt64: fmi3SetInt64TYPE, "Int64" (values: *const fmi3Int64, n: usize);
    fmi3SetUInt64: fmi3SetUInt64TYPE, "UInt64" (values: *const fmi3UInt64, n: usize);
    fmi3SetString: fmi3SetStringTYPE, "String" (values: *const fmi3String, n: usize);
    fmi3SetBinary: fmi3SetBinaryTYPE, "Binary" (sizes: *const usize, values: *const fmi3Binary, n: usize);
    fmi3SetClock: fmi3SetClockTYPE, "Clock" (values: *const fmi3Clock);
    fmi3GetIntervalDecimal: fmi3GetIntervalDecimalTYPE, "Clock" (intervals: *mut fmi3Float64, qualifiers: *mut fmi3IntervalQualifier);
    fmi3GetIntervalFraction: fmi3GetIntervalFractionTYPE, "Clock" (counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64, qualifiers: *mut fmi3IntervalQualifier);
    fmi3GetShiftDecimal: fmi3GetShiftDecimalTYPE, "Clock" (shifts: *mut fmi3Float64);
    fmi3GetShiftFraction: fmi3GetShiftFractionTYPE, "Clock" (counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64);
    fmi3SetIntervalDecimal: fmi3SetIntervalDecimalTYPE, "Clock" (intervals: *const fmi3Float64);
    fmi3SetIntervalFraction: fmi3SetIntervalFractionTYPE, "Clock" (counters: *const fmi3UInt64, resolutions: *const fmi3UInt64);
    fmi3SetShiftDecimal: fmi3SetShiftDecimalTYPE, "Clock" (shifts: *const fmi3Float64);
    fmi3SetShiftFraction: fmi3SetShiftFractionTYPE, "Clock" (counters: *const fmi3UInt64, resolutions: *const fmi3UInt64);
}

/// Functions of interfaces this FMU does not provide: Error with the reason.
macro_rules! unsupported {
    ($($name:ident : $ty:ident ( $($arg:ident : $argty:ty),* ) => $why:literal;)*) => {$(
        /// # Safety
        /// `instance` from fmi3InstantiateCoSimulation.
        #[no_mangle]
        pub unsafe extern "C" fn $name(instance: fmi3Instance $(, $arg: $argty)*) -> fmi3Status {
            $(let _ = $arg;)*
            with_instance(instance, stringify!($name), |_| refuse($why))
        }
        const _: $ty = Some($name);
    )*};
}

unsupported! {
    fmi3EnterEventMode: fmi3EnterEventModeTYPE () => "event mode is not supported (hasEventMode is false)";
    fmi3EnterStepMode: fmi3EnterStepModeTYPE () => "only needed with event mode, which is not supported";
    fmi3EnterConfigurationMode: fmi3EnterConfigurationModeTYPE () => "there are no structural parameters";
    fmi3ExitConfigurationMode: fmi3ExitConfigurationModeTYPE () => "there are no structural parameters";
    fmi3EvaluateDiscreteStates: fmi3EvaluateDiscreteStatesTYPE () => "event mode is not supported";
    fmi3UpdateDiscreteStates: fmi3UpdateDiscreteStatesTYPE (a: *mut fmi3Boolean, b: *mut fmi3Boolean, c: *mut fmi3Boolean, d: *mut fmi3Boolean, e: *mut fmi3Boolean, t: *mut fmi3Float64) => "event mode is not supported";
    fmi3EnterContinuousTimeMode: fmi3EnterContinuousTimeModeTYPE () => "Model Exchange is not supported";
    fmi3CompletedIntegratorStep: fmi3CompletedIntegratorStepTYPE (n: fmi3Boolean, e: *mut fmi3Boolean, t: *mut fmi3Boolean) => "Model Exchange is not supported";
    fmi3SetTime: fmi3SetTimeTYPE (t: fmi3Float64) => "Model Exchange is not supported";
    fmi3SetContinuousStates: fmi3SetContinuousStatesTYPE (x: *const fmi3Float64, n: usize) => "Model Exchange is not supported";
    fmi3GetContinuousStateDerivatives: fmi3GetContinuousStateDerivativesTYPE (x: *mut fmi3Float64, n: usize) => "Model Exchange is not supported";
    fmi3GetEventIndicators: fmi3GetEventIndicatorsTYPE (x: *mut fmi3Float64, n: usize) => "Model Exchange is not supported";
    fmi3GetContinuousStates: fmi3GetContinuousStatesTYPE (x: *mut fmi3Float64, n: usize) => "Model Exchange is not supported";
    fmi3GetNominalsOfContinuousStates: fmi3GetNominalsOfContinuousStatesTYPE (x: *mut fmi3Float64, n: usize) => "Model Exchange is not supported";
    fmi3GetNumberOfEventIndicators: fmi3GetNumberOfEventIndicatorsTYPE (n: *mut usize) => "Model Exchange is not supported";
    fmi3GetNumberOfContinuousStates: fmi3GetNumberOfContinuousStatesTYPE (n: *mut usize) => "Model Exchange is not supported";
    fmi3GetDirectionalDerivative: fmi3GetDirectionalDerivativeTYPE (u: *const fmi3ValueReference, nu: usize, k: *const fmi3ValueReference, nk: usize, s: *const fmi3Float64, ns: usize, v: *mut fmi3Float64, nv: usize) => "directional derivatives are not provided";
    fmi3GetAdjointDerivative: fmi3GetAdjointDerivativeTYPE (u: *const fmi3ValueReference, nu: usize, k: *const fmi3ValueReference, nk: usize, s: *const fmi3Float64, ns: usize, v: *mut fmi3Float64, nv: usize) => "adjoint derivatives are not provided";
    fmi3GetOutputDerivatives: fmi3GetOutputDerivativesTYPE (v: *const fmi3ValueReference, n: usize, o: *const fmi3Int32, x: *mut fmi3Float64, nx: usize) => "output derivatives are not provided (maxOutputDerivativeOrder is 0)";
    fmi3ActivateModelPartition: fmi3ActivateModelPartitionTYPE (c: fmi3ValueReference, t: fmi3Float64) => "Scheduled Execution is not supported";
}

/// # Safety
/// Out-pointers writable, as the standard requires.
#[no_mangle]
pub unsafe extern "C" fn fmi3DoStep(
    instance: fmi3Instance,
    current: fmi3Float64,
    step: fmi3Float64,
    _no_set_prior: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    with_instance(instance, "fmi3DoStep", |inst| {
        for (ptr, name) in [
            (event_handling_needed, "eventHandlingNeeded"),
            (terminate_simulation, "terminateSimulation"),
            (early_return, "earlyReturn"),
        ] {
            write_out(ptr, false, name)?;
        }
        let result = inst.do_step(current, step);
        write_out(last_successful_time, inst.time(), "lastSuccessfulTime")?;
        result
    })
}
const _: fmi3DoStepTYPE = Some(fmi3DoStep);

/// # Safety
/// `n` writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    instance: fmi3Instance,
    vr: fmi3ValueReference,
    n: *mut usize,
) -> fmi3Status {
    with_instance(instance, "fmi3GetNumberOfVariableDependencies", |_| {
        write_out(n, dependencies(vr)?.len(), "nDependencies")
    })
}
const _: fmi3GetNumberOfVariableDependenciesTYPE = Some(fmi3GetNumberOfVariableDependencies);

/// The inputs an output depends on, from the variable table.
/// The table rows of the inputs the output `vr` depends on, from the variable table.
fn dependencies(vr: fmi3ValueReference) -> Outcome<&'static [u32]> {
    let variables = &Exported::info().variables;
    let v = match Numbering::Fmi3.resolve(vr, variables.len()) {
        Reference::Row(row) => &variables[row],
        Reference::Time => return refuse("time is not an output: dependencies are given for outputs"),
        Reference::Unknown => return refuse(format!("unknown value reference {vr}")),
    };
    match v.causality {
        Causality::Output => Ok(&v.depends_on),
        _ => refuse(format!("{} is not an output: dependencies are given for outputs", v.name)),
    }
}

/// # Safety
/// Arrays of `n` elements, writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    instance: fmi3Instance,
    dependent: fmi3ValueReference,
    element_dependent: *mut usize,
    independents: *mut fmi3ValueReference,
    element_independent: *mut usize,
    kinds: *mut fmi3DependencyKind,
    n: usize,
) -> fmi3Status {
    with_instance(instance, "fmi3GetVariableDependencies", |_| {
        let deps = dependencies(dependent)?;
        if n != deps.len() {
            return refuse(format!("{} dependencies, asked for {n}", deps.len()));
        }
        let (a, b, c, d) = (
            slice_mut(element_dependent, n, "elementIndicesOfDependent")?,
            slice_mut(independents, n, "independents")?,
            slice_mut(element_independent, n, "elementIndicesOfIndependents")?,
            slice_mut(kinds, n, "dependencyKinds")?,
        );
        for (i, &dep) in deps.iter().enumerate() {
            (a[i], b[i], c[i], d[i]) = (0, Numbering::Fmi3.vr(dep as usize), 0, fmi3DependencyKind_fmi3Dependent);
        }
        Ok(())
    })
}
const _: fmi3GetVariableDependenciesTYPE = Some(fmi3GetVariableDependencies);

/// # Safety
/// `state` writable; `*state` NULL or a state of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFMUState(instance: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    with_instance(instance, "fmi3GetFMUState", |live| state::get(live, state))
}
const _: fmi3GetFMUStateTYPE = Some(fmi3GetFMUState);

/// # Safety
/// `state` a state of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFMUState(instance: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    with_instance(instance, "fmi3SetFMUState", |live| state::set(live, state))
}
const _: fmi3SetFMUStateTYPE = Some(fmi3SetFMUState);

/// # Safety
/// `state` writable; `*state` a state of this library or NULL.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeFMUState(instance: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    with_instance(instance, "fmi3FreeFMUState", |live| state::free(live, state))
}
const _: fmi3FreeFMUStateTYPE = Some(fmi3FreeFMUState);

/// # Safety
/// `size` writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    with_instance(instance, "fmi3SerializedFMUStateSize", |live| state::size(live, state, size))
}
const _: fmi3SerializedFMUStateSizeTYPE = Some(fmi3SerializedFMUStateSize);

/// # Safety
/// `bytes` writable for `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    state: fmi3FMUState,
    bytes: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    with_instance(instance, "fmi3SerializeFMUState", |live| state::serialize(live, state, bytes, size))
}
const _: fmi3SerializeFMUStateTYPE = Some(fmi3SerializeFMUState);

/// # Safety
/// `bytes` readable for `size` bytes, `state` writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    bytes: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    with_instance(instance, "fmi3DeserializeFMUState", |live| state::deserialize(live, bytes, size, state))
}
const _: fmi3DeserializeFMUStateTYPE = Some(fmi3DeserializeFMUState);
