//! FMI 3.0 Co-Simulation: every function of the FMI 3.0 API, so that importers resolve all symbols. Model
//! Exchange, Scheduled Execution, clocks and event mode are answered with Error and a message.

// The functions keep the standard's names: the export macro gives each C symbol the body of its namesake.
#![allow(non_snake_case)]
// The signatures are the standard's, and every entry point is generic over the model so that the export
// macro treats them alike, those that need no model too.
#![allow(clippy::too_many_arguments, clippy::extra_unused_type_parameters)]

use super::call::{
    code, guard, log_categories, read_values, refuse, slice, slice_mut, text, transitions, with_instance, write_out,
    write_values,
};
use super::handle::Handle;
use super::state;
use crate::instance::{Instance, Outcome, Status};
use crate::model::Model;
use crate::numbering::{Numbering, Reference};
use crate::variable::{Causality, Value, VarType};
use fmi_sys::fmi3::*;
use std::ffi::{c_char, c_void, CString};

pub fn fmi3GetVersion<M: Model>() -> *const c_char {
    c"3.0".as_ptr()
}

/// A sink that forwards to the importer's logger (which may be absent: then nothing is logged).
fn sink(logger: fmi3LogMessageCallback, environment: fmi3InstanceEnvironment) -> crate::instance::LogSink {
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
pub unsafe fn fmi3InstantiateCoSimulation<M: Model>(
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
        let expected = M::info().token();
        match text(token) {
            Some(t) if t == expected => {}
            other => return fail(format!("instantiationToken {other:?} does not match this binary's {expected}")),
        }
        if event_mode_used {
            return fail("event mode is not supported (hasEventMode is false)".into());
        }
        Handle::<M>::new_instance(Instance::new(name, log, logging_on, Numbering::Fmi3))
    })
}

/// An instantiation of an interface other than Co-Simulation (`function`): logged, and NULL. The export macro
/// gives `fmi3InstantiateModelExchange` and `fmi3InstantiateScheduledExecution` this body.
pub fn co_simulation_only(
    log_message: fmi3LogMessageCallback,
    environment: fmi3InstanceEnvironment,
    function: &str,
) -> fmi3Instance {
    guard(std::ptr::null_mut(), || {
        let message = format!("{function}: this FMU supports Co-Simulation only");
        sink(log_message, environment)(Status::Error, "logStatusError", &message);
        std::ptr::null_mut()
    })
}

/// # Safety
/// `instance` from fmi3InstantiateCoSimulation, not used afterwards.
pub unsafe fn fmi3FreeInstance<M: Model>(instance: fmi3Instance) {
    guard((), || Handle::<M>::free(instance))
}

/// # Safety
/// Pointers as the standard requires.
pub unsafe fn fmi3SetDebugLogging<M: Model>(
    instance: fmi3Instance,
    logging_on: fmi3Boolean,
    n: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    with_instance::<M>(instance, "fmi3SetDebugLogging", |inst| {
        inst.set_debug_logging(logging_on, &log_categories(categories, n)?)
    })
}

/// # Safety
/// `instance` from fmi3InstantiateCoSimulation.
pub unsafe fn fmi3EnterInitializationMode<M: Model>(
    instance: fmi3Instance,
    _tolerance_defined: fmi3Boolean,
    _tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    let stop_time = stop_time_defined.then_some(stop_time);
    with_instance::<M>(instance, "fmi3EnterInitializationMode", |inst| {
        inst.setup_experiment(start_time, stop_time)?;
        inst.enter_initialization()
    })
}

transitions! { fmi3Instance, fmi3Status, "fmi3InstantiateCoSimulation";
    fmi3ExitInitializationMode => exit_initialization;
    fmi3Terminate => terminate;
    fmi3Reset => reset;
}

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
pub unsafe fn fmi3GetFloat64<M: Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    get::<M, _>(instance, "fmi3GetFloat64", vr, n_vr, values, n_values, VarType::Real, Value::real)
}

/// Gets `n_vr` values of type `ty` converted by `convert` (the FMI 3 getter's arguments, passed through).
#[allow(clippy::too_many_arguments)]
unsafe fn get<M: Model, T>(
    instance: fmi3Instance,
    function: &str,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut T,
    n_values: usize,
    ty: VarType,
    convert: fn(Value) -> T,
) -> fmi3Status {
    with_instance::<M>(instance, function, |inst| {
        same_count(n_vr, n_values)?;
        read_values(inst, slice(vr, n_vr, "valueReferences")?, slice_mut(values, n_values, "values")?, ty, convert)
    })
}

/// # Safety
/// Arrays as the standard requires.
pub unsafe fn fmi3GetInt32<M: Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut fmi3Int32,
    n_values: usize,
) -> fmi3Status {
    get::<M, _>(instance, "fmi3GetInt32", vr, n_vr, values, n_values, VarType::Integer, Value::integer)
}

/// # Safety
/// Arrays as the standard requires.
pub unsafe fn fmi3GetBoolean<M: Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    get::<M, _>(instance, "fmi3GetBoolean", vr, n_vr, values, n_values, VarType::Boolean, Value::boolean)
}

/// Sets `values` converted by `convert`; the time variable cannot be set.
unsafe fn set<M: Model, T: Copy>(
    instance: fmi3Instance,
    function: &str,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *const T,
    n_values: usize,
    convert: fn(T) -> Value,
) -> fmi3Status {
    with_instance::<M>(instance, function, |inst| {
        same_count(n_vr, n_values)?;
        write_values(inst, slice(vr, n_vr, "valueReferences")?, slice(values, n_values, "values")?, convert)
    })
}

/// # Safety
/// Arrays as the standard requires.
pub unsafe fn fmi3SetFloat64<M: Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *const fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    set::<M, _>(instance, "fmi3SetFloat64", vr, n_vr, values, n_values, Value::Real)
}

/// # Safety
/// Arrays as the standard requires.
pub unsafe fn fmi3SetInt32<M: Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *const fmi3Int32,
    n_values: usize,
) -> fmi3Status {
    set::<M, _>(instance, "fmi3SetInt32", vr, n_vr, values, n_values, Value::Integer)
}

/// # Safety
/// Arrays as the standard requires.
pub unsafe fn fmi3SetBoolean<M: Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *const fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    set::<M, _>(instance, "fmi3SetBoolean", vr, n_vr, values, n_values, Value::Boolean)
}

/// A get or set of a type this model has no variables of (`function`, of type `what`): fine for zero value
/// references, Error otherwise.
///
/// # Safety
/// `instance` from fmi3InstantiateCoSimulation; `vr` NULL or `n_vr` readable values.
pub unsafe fn absent_type<M: Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    function: &str,
    what: &str,
) -> fmi3Status {
    with_instance::<M>(instance, function, |_| match slice(vr, n_vr, "valueReferences")?.first() {
        None => Ok(()),
        Some(r) => refuse(format!("value reference {r} is not a {what}: this model has no {what} variables")),
    })
}

/// # Safety
/// Out-pointers writable, as the standard requires.
pub unsafe fn fmi3DoStep<M: Model>(
    instance: fmi3Instance,
    current: fmi3Float64,
    step: fmi3Float64,
    _no_set_prior: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    with_instance::<M>(instance, "fmi3DoStep", |inst| {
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

/// # Safety
/// `n` writable.
pub unsafe fn fmi3GetNumberOfVariableDependencies<M: Model>(
    instance: fmi3Instance,
    vr: fmi3ValueReference,
    n: *mut usize,
) -> fmi3Status {
    with_instance::<M>(instance, "fmi3GetNumberOfVariableDependencies", |_| {
        write_out(n, dependencies::<M>(vr)?.len(), "nDependencies")
    })
}

/// The inputs an output depends on, from the variable table.
/// The table rows of the inputs the output `vr` depends on, from the variable table.
fn dependencies<M: Model>(vr: fmi3ValueReference) -> Outcome<&'static [u32]> {
    let variables = &M::info().variables;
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
pub unsafe fn fmi3GetVariableDependencies<M: Model>(
    instance: fmi3Instance,
    dependent: fmi3ValueReference,
    element_dependent: *mut usize,
    independents: *mut fmi3ValueReference,
    element_independent: *mut usize,
    kinds: *mut fmi3DependencyKind,
    n: usize,
) -> fmi3Status {
    with_instance::<M>(instance, "fmi3GetVariableDependencies", |_| {
        let deps = dependencies::<M>(dependent)?;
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

// The FMU-state functions: one body for both versions (state.rs).
super::state::entry_points!(
    fmi3Byte;
    fmi3GetFMUState, fmi3SetFMUState, fmi3FreeFMUState,
    fmi3SerializedFMUStateSize, fmi3SerializeFMUState, fmi3DeserializeFMUState
);
