//! FMI 2.0 Co-Simulation: the 34 common and co-simulation functions.
#![allow(non_upper_case_globals)]

use super::{code, guard, refuse, slice, slice_mut, state, text, with_instance, write_out, Handle};
use crate::Exported;
use agv_fmu::instance::{Instance, Outcome, Status};
use agv_fmu::model::Model;
use agv_fmu::variable::{Value, VarType};
use fmi_sys::fmi2::*;
use std::ffi::{c_char, CString};

const OK: fmi2Status = fmi2Status_fmi2OK;

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}
const _: fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}
const _: fmi2GetVersionTYPE = Some(fmi2GetVersion);

/// A sink that forwards to the importer's variadic logger as `"%s", message`, so that '%' in a message is safe.
fn sink(
    logger: unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...),
    environment: fmi2ComponentEnvironment,
    name: &str,
) -> agv_fmu::instance::LogSink {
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
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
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
            return fail(format!("{} supports Co-Simulation only (fmuType {fmu_type})", Exported::info().name));
        }
        let expected = Exported::info().token();
        match text(guid) {
            Some(g) if g == expected => {}
            other => {
                return fail(format!(
                    "GUID {other:?} does not match this binary's {expected}: the model description and binary differ"
                ))
            }
        }
        Handle::new_instance(Instance::new(name, log, logging_on != 0, agv_fmu::numbering::Numbering::Fmi2))
    })
}
const _: fmi2InstantiateTYPE = Some(fmi2Instantiate);

/// # Safety
/// `c` from fmi2Instantiate, not used afterwards.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    guard((), || Handle::free(c))
}
const _: fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);

/// # Safety
/// Pointers as the standard requires.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    with_instance(c, "fmi2SetDebugLogging", |inst| {
        let names: Vec<String> =
            slice(categories, n, "categories")?.iter().map(|&c| text(c).unwrap_or_default()).collect();
        inst.set_debug_logging(logging_on != 0, &names)
    })
}
const _: fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);

/// # Safety
/// `c` from fmi2Instantiate.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    let stop_time = (stop_time_defined != 0).then_some(stop_time);
    with_instance(c, "fmi2SetupExperiment", |inst| inst.setup_experiment(start_time, stop_time))
}
const _: fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);

/// # Safety
/// `c` from fmi2Instantiate.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2EnterInitializationMode", |inst| inst.enter_initialization())
}
const _: fmi2EnterInitializationModeTYPE = Some(fmi2EnterInitializationMode);

/// # Safety
/// `c` from fmi2Instantiate.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2ExitInitializationMode", |inst| inst.exit_initialization())
}
const _: fmi2ExitInitializationModeTYPE = Some(fmi2ExitInitializationMode);

/// # Safety
/// `c` from fmi2Instantiate.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2Terminate", |inst| inst.terminate())
}
const _: fmi2TerminateTYPE = Some(fmi2Terminate);

/// # Safety
/// `c` from fmi2Instantiate.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2Reset", |inst| inst.reset())
}
const _: fmi2ResetTYPE = Some(fmi2Reset);

/// Gets `n` values of type `ty` converted by `convert`.
unsafe fn get<T>(
    c: fmi2Component,
    function: &str,
    vr: *const fmi2ValueReference,
    n: usize,
    values: *mut T,
    ty: VarType,
    convert: fn(Value) -> T,
) -> fmi2Status {
    with_instance(c, function, |inst| {
        let vrs = slice(vr, n, "vr")?;
        let out = slice_mut(values, n, "value")?;
        for (slot, &r) in out.iter_mut().zip(vrs) {
            *slot = convert(inst.get(r, ty)?);
        }
        Ok(())
    })
}

/// Sets `n` values converted by `convert`.
unsafe fn set<T: Copy>(
    c: fmi2Component,
    function: &str,
    vr: *const fmi2ValueReference,
    n: usize,
    values: *const T,
    convert: fn(T) -> Value,
) -> fmi2Status {
    with_instance(c, function, |inst| {
        let vrs = slice(vr, n, "vr")?;
        let input = slice(values, n, "value")?;
        for (&r, &v) in vrs.iter().zip(input) {
            inst.set(r, convert(v))?;
        }
        Ok(())
    })
}

/// # Safety
/// Arrays of `n` elements, as the standard requires.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    get(c, "fmi2GetReal", vr, n, value, VarType::Real, |v| if let Value::Real(r) = v { r } else { f64::NAN })
}
const _: fmi2GetRealTYPE = Some(fmi2GetReal);

/// # Safety
/// Arrays of `n` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    get(c, "fmi2GetInteger", vr, n, value, VarType::Integer, |v| if let Value::Integer(i) = v { i } else { 0 })
}
const _: fmi2GetIntegerTYPE = Some(fmi2GetInteger);

/// # Safety
/// Arrays of `n` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    get(c, "fmi2GetBoolean", vr, n, value, VarType::Boolean, |v| matches!(v, Value::Boolean(true)) as fmi2Boolean)
}
const _: fmi2GetBooleanTYPE = Some(fmi2GetBoolean);

/// # Safety
/// Arrays of `n` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    _value: *mut fmi2String,
) -> fmi2Status {
    with_instance(c, "fmi2GetString", |_| no_strings(vr, n))
}
const _: fmi2GetStringTYPE = Some(fmi2GetString);

unsafe fn no_strings(vr: *const fmi2ValueReference, n: usize) -> Outcome<()> {
    match slice(vr, n, "vr")?.first() {
        None => Ok(()),
        Some(r) => refuse(format!("value reference {r} is not a String: this model has no String variables")),
    }
}

/// # Safety
/// Arrays of `n` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    set(c, "fmi2SetReal", vr, n, value, Value::Real)
}
const _: fmi2SetRealTYPE = Some(fmi2SetReal);

/// # Safety
/// Arrays of `n` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    set(c, "fmi2SetInteger", vr, n, value, Value::Integer)
}
const _: fmi2SetIntegerTYPE = Some(fmi2SetInteger);

/// # Safety
/// Arrays of `n` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    set(c, "fmi2SetBoolean", vr, n, value, |b| Value::Boolean(b != 0))
}
const _: fmi2SetBooleanTYPE = Some(fmi2SetBoolean);

/// # Safety
/// Arrays of `n` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    _value: *const fmi2String,
) -> fmi2Status {
    with_instance(c, "fmi2SetString", |_| no_strings(vr, n))
}
const _: fmi2SetStringTYPE = Some(fmi2SetString);

/// # Safety
/// `state` writable; `*state` NULL or a state of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    with_instance(c, "fmi2GetFMUstate", |live| state::get(live, state))
}
const _: fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);

/// # Safety
/// `state` a state of this library.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    with_instance(c, "fmi2SetFMUstate", |live| state::set(live, state))
}
const _: fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);

/// # Safety
/// `state` writable; `*state` a state of this library or NULL.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    with_instance(c, "fmi2FreeFMUstate", |live| state::free(live, state))
}
const _: fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);

/// # Safety
/// `size` writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    with_instance(c, "fmi2SerializedFMUstateSize", |live| state::size(live, state, size))
}
const _: fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);

/// # Safety
/// `bytes` writable for `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    with_instance(c, "fmi2SerializeFMUstate", |live| state::serialize(live, state, bytes as *mut u8, size))
}
const _: fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);

/// # Safety
/// `bytes` readable for `size` bytes, `state` writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    with_instance(c, "fmi2DeSerializeFMUstate", |live| state::deserialize(live, bytes as *const u8, size, state))
}
const _: fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);

/// # Safety
/// `c` from fmi2Instantiate.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _unknown: *const fmi2ValueReference,
    _n_unknown: usize,
    _known: *const fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    with_instance(c, "fmi2GetDirectionalDerivative", |_| {
        refuse("directional derivatives are not provided (providesDirectionalDerivative is false)")
    })
}
const _: fmi2GetDirectionalDerivativeTYPE = Some(fmi2GetDirectionalDerivative);

/// # Safety
/// `c` from fmi2Instantiate.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _n: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    with_instance(c, "fmi2SetRealInputDerivatives", |_| {
        refuse("input derivatives are not supported (canInterpolateInputs is false)")
    })
}
const _: fmi2SetRealInputDerivativesTYPE = Some(fmi2SetRealInputDerivatives);

/// # Safety
/// `c` from fmi2Instantiate.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _n: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    with_instance(c, "fmi2GetRealOutputDerivatives", |_| {
        refuse("output derivatives are not provided (maxOutputDerivativeOrder is 0)")
    })
}
const _: fmi2GetRealOutputDerivativesTYPE = Some(fmi2GetRealOutputDerivatives);

/// # Safety
/// `c` from fmi2Instantiate.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    current: fmi2Real,
    step: fmi2Real,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    with_instance(c, "fmi2DoStep", |inst| inst.do_step(current, step))
}
const _: fmi2DoStepTYPE = Some(fmi2DoStep);

/// # Safety
/// `c` from fmi2Instantiate.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2CancelStep", |_| refuse("doStep always completes synchronously: there is no step to cancel"))
}
const _: fmi2CancelStepTYPE = Some(fmi2CancelStep);

/// # Safety
/// `value` writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status {
    with_instance(c, "fmi2GetStatus", |_| match kind {
        fmi2StatusKind_fmi2DoStepStatus => write_out(value, OK, "value"),
        _ => refuse(format!("status kind {kind} is not a fmi2Status kind")),
    })
}
const _: fmi2GetStatusTYPE = Some(fmi2GetStatus);

/// # Safety
/// `value` writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status {
    with_instance(c, "fmi2GetRealStatus", |inst| match kind {
        fmi2StatusKind_fmi2LastSuccessfulTime => write_out(value, inst.time(), "value"),
        _ => refuse(format!("status kind {kind} is not a Real status kind")),
    })
}
const _: fmi2GetRealStatusTYPE = Some(fmi2GetRealStatus);

/// # Safety
/// `value` writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    with_instance(c, "fmi2GetIntegerStatus", |_| {
        refuse(format!("status kind {kind}: there are no Integer status kinds"))
    })
}
const _: fmi2GetIntegerStatusTYPE = Some(fmi2GetIntegerStatus);

/// # Safety
/// `value` writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    with_instance(c, "fmi2GetBooleanStatus", |_| match kind {
        // The FMU never asks to end the simulation.
        fmi2StatusKind_fmi2Terminated => write_out(value, fmi2False as fmi2Boolean, "value"),
        _ => refuse(format!("status kind {kind} is not a Boolean status kind")),
    })
}
const _: fmi2GetBooleanStatusTYPE = Some(fmi2GetBooleanStatus);

/// # Safety
/// `value` writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    with_instance(c, "fmi2GetStringStatus", |_| refuse(format!("status kind {kind}: no String status is pending")))
}
const _: fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);
