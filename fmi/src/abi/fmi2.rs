//! FMI 2.0 Co-Simulation: the 34 common and co-simulation functions.
// The functions keep the standard's names: the export macro gives each C symbol the body of its namesake.
#![allow(non_upper_case_globals, non_snake_case)]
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
use crate::variable::{Value, VarType};
use fmi_sys::fmi2::*;
use std::ffi::{c_char, c_void, CString};

const OK: fmi2Status = fmi2Status_fmi2OK;

pub fn fmi2GetTypesPlatform<M: Model>() -> *const c_char {
    c"default".as_ptr()
}

pub fn fmi2GetVersion<M: Model>() -> *const c_char {
    c"2.0".as_ptr()
}

/// A sink that forwards to the importer's variadic logger as `"%s", message`, so that '%' in a message is safe.
fn sink(
    logger: unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...),
    environment: fmi2ComponentEnvironment,
    name: &str,
) -> crate::instance::LogSink {
    let name = CString::new(name.replace('\0', " ")).unwrap_or_default();
    Box::new(move |status, category, message| {
        let category = CString::new(category).unwrap_or_default();
        let message = CString::new(message.replace('\0', " ")).unwrap_or_default();
        // SAFETY: the importer's logger, called with its own environment and valid C strings.
        unsafe {
            logger(environment, name.as_ptr(), code(status), category.as_ptr(), c"%s".as_ptr(), message.as_ptr())
        };
    })
}

/// # Safety
/// Pointers as the FMI 2.0 standard requires of an importer.
pub unsafe fn fmi2Instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    _resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    guard(std::ptr::null_mut(), || {
        // Without a logger there is no one to tell what went wrong: refuse.
        let Some(callbacks) = functions.as_ref() else { return std::ptr::null_mut() };
        let Some(logger) = callbacks.logger else { return std::ptr::null_mut() };
        let name = text(instance_name).unwrap_or_default();
        let log = sink(logger, callbacks.componentEnvironment, &name);
        let fail = |message: String| {
            log(Status::Error, "logStatusError", &format!("fmi2Instantiate: {message}"));
            std::ptr::null_mut()
        };
        if instance_name.is_null() {
            return fail("instanceName is NULL".into());
        }
        if fmu_type != fmi2Type_fmi2CoSimulation {
            return fail(format!("{} supports Co-Simulation only (fmuType {fmu_type})", M::info().name));
        }
        let expected = M::info().token();
        match text(guid) {
            Some(g) if g == expected => {}
            other => {
                return fail(format!(
                    "GUID {other:?} does not match this binary's {expected}: the model description and binary differ"
                ))
            }
        }
        Handle::<M>::new_instance(Instance::new(name, log, logging_on != 0, crate::numbering::Numbering::Fmi2))
    })
}

/// # Safety
/// `c` from fmi2Instantiate, not used afterwards.
pub unsafe fn fmi2FreeInstance<M: Model>(c: fmi2Component) {
    guard((), || Handle::<M>::free(c))
}

/// # Safety
/// Pointers as the standard requires.
pub unsafe fn fmi2SetDebugLogging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2SetDebugLogging", |inst| {
        inst.set_debug_logging(logging_on != 0, &log_categories(categories, n)?)
    })
}

/// # Safety
/// `c` from fmi2Instantiate.
pub unsafe fn fmi2SetupExperiment<M: Model>(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    let stop_time = (stop_time_defined != 0).then_some(stop_time);
    with_instance::<M>(c, "fmi2SetupExperiment", |inst| inst.setup_experiment(start_time, stop_time))
}

transitions! { fmi2Component, fmi2Status, "fmi2Instantiate";
    fmi2EnterInitializationMode => enter_initialization;
    fmi2ExitInitializationMode => exit_initialization;
    fmi2Terminate => terminate;
    fmi2Reset => reset;
}

/// Gets `n` values of type `ty` converted by `convert`.
unsafe fn get<M: Model, T>(
    c: fmi2Component,
    function: &str,
    vr: *const fmi2ValueReference,
    n: usize,
    values: *mut T,
    ty: VarType,
    convert: fn(Value) -> T,
) -> fmi2Status {
    with_instance::<M>(c, function, |inst| {
        read_values(inst, slice(vr, n, "vr")?, slice_mut(values, n, "value")?, ty, convert)
    })
}

/// Sets `n` values converted by `convert`.
unsafe fn set<M: Model, T: Copy>(
    c: fmi2Component,
    function: &str,
    vr: *const fmi2ValueReference,
    n: usize,
    values: *const T,
    convert: fn(T) -> Value,
) -> fmi2Status {
    with_instance::<M>(c, function, |inst| write_values(inst, slice(vr, n, "vr")?, slice(values, n, "value")?, convert))
}

/// # Safety
/// Arrays of `n` elements, as the standard requires.
pub unsafe fn fmi2GetReal<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    get::<M, _>(c, "fmi2GetReal", vr, n, value, VarType::Real, Value::real)
}

/// # Safety
/// Arrays of `n` elements.
pub unsafe fn fmi2GetInteger<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    get::<M, _>(c, "fmi2GetInteger", vr, n, value, VarType::Integer, Value::integer)
}

/// # Safety
/// Arrays of `n` elements.
pub unsafe fn fmi2GetBoolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    get::<M, _>(c, "fmi2GetBoolean", vr, n, value, VarType::Boolean, |v| v.boolean() as fmi2Boolean)
}

/// # Safety
/// Arrays of `n` elements.
pub unsafe fn fmi2GetString<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    _value: *mut fmi2String,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2GetString", |_| no_strings(vr, n))
}

unsafe fn no_strings(vr: *const fmi2ValueReference, n: usize) -> Outcome<()> {
    match slice(vr, n, "vr")?.first() {
        None => Ok(()),
        Some(r) => refuse(format!("value reference {r} is not a String: this model has no String variables")),
    }
}

/// # Safety
/// Arrays of `n` elements.
pub unsafe fn fmi2SetReal<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    set::<M, _>(c, "fmi2SetReal", vr, n, value, Value::Real)
}

/// # Safety
/// Arrays of `n` elements.
pub unsafe fn fmi2SetInteger<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    set::<M, _>(c, "fmi2SetInteger", vr, n, value, Value::Integer)
}

/// # Safety
/// Arrays of `n` elements.
pub unsafe fn fmi2SetBoolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    set::<M, _>(c, "fmi2SetBoolean", vr, n, value, |b| Value::Boolean(b != 0))
}

/// # Safety
/// Arrays of `n` elements.
pub unsafe fn fmi2SetString<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    _value: *const fmi2String,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2SetString", |_| no_strings(vr, n))
}

// The FMU-state functions: one body for both versions (state.rs).
super::state::entry_points!(
    fmi2Byte;
    fmi2GetFMUstate, fmi2SetFMUstate, fmi2FreeFMUstate,
    fmi2SerializedFMUstateSize, fmi2SerializeFMUstate, fmi2DeSerializeFMUstate
);

/// # Safety
/// `c` from fmi2Instantiate.
pub unsafe fn fmi2DoStep<M: Model>(
    c: fmi2Component,
    current: fmi2Real,
    step: fmi2Real,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2DoStep", |inst| inst.do_step(current, step))
}

/// # Safety
/// `value` writable.
pub unsafe fn fmi2GetStatus<M: Model>(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status {
    with_instance::<M>(c, "fmi2GetStatus", |_| match kind {
        fmi2StatusKind_fmi2DoStepStatus => write_out(value, OK, "value"),
        _ => refuse(format!("status kind {kind} is not a fmi2Status kind")),
    })
}

/// # Safety
/// `value` writable.
pub unsafe fn fmi2GetRealStatus<M: Model>(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status {
    with_instance::<M>(c, "fmi2GetRealStatus", |inst| match kind {
        fmi2StatusKind_fmi2LastSuccessfulTime => write_out(value, inst.time(), "value"),
        _ => refuse(format!("status kind {kind} is not a Real status kind")),
    })
}

/// # Safety
/// `value` writable.
pub unsafe fn fmi2GetIntegerStatus<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2GetIntegerStatus", |_| {
        refuse(format!("status kind {kind}: there are no Integer status kinds"))
    })
}

/// # Safety
/// `value` writable.
pub unsafe fn fmi2GetBooleanStatus<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2GetBooleanStatus", |_| match kind {
        // The FMU never asks to end the simulation.
        fmi2StatusKind_fmi2Terminated => write_out(value, fmi2False as fmi2Boolean, "value"),
        _ => refuse(format!("status kind {kind} is not a Boolean status kind")),
    })
}

/// # Safety
/// `value` writable.
pub unsafe fn fmi2GetStringStatus<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2GetStringStatus", |_| refuse(format!("status kind {kind}: no String status is pending")))
}
