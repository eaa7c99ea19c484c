//! What every entry point does around its work: find the instance behind the importer's pointer, catch a
//! panic, check the importer's arrays and out-pointers, and answer a status code with the problem logged.

use super::handle::{Handle, Live};
use crate::capture::capturing;
use crate::instance::{Outcome, Problem, Status};
use crate::variable::{Value, VarType};
use crate::Model;
use std::ffi::{c_char, c_void, CStr};

/// The numeric code of a status; FMI 2 and FMI 3 share them (OK 0 .. Fatal 4).
pub(crate) fn code(status: Status) -> u32 {
    match status {
        Status::Ok => 0,
        Status::Warning => 1,
        Status::Discard => 2,
        Status::Error => 3,
        Status::Fatal => 4,
    }
}

/// Entry points that run one transition of the instance's state machine and nothing else: `$name => $method`
/// is `$name(instance)`, running `$method` through [`with_instance`]; `$made_by` names the function that makes
/// the instance.
macro_rules! transitions {
    ($instance:ty, $status:ty, $made_by:literal; $($name:ident => $method:ident;)*) => {$(
        #[doc = concat!("# Safety\n`instance` from ", $made_by, ".")]
        pub unsafe fn $name<M: Model>(instance: $instance) -> $status {
            with_instance::<M>(instance, stringify!($name), |inst| inst.$method())
        }
    )*};
}
pub(crate) use transitions;

/// Runs `f` on the instance behind `ptr`. NULL or foreign pointers get Error; problems are logged. A panic is
/// caught and logged through the importer's logger, and leaves the instance broken: this and every later call
/// but freeInstance answer Fatal.
///
/// # Safety
/// As [`Handle::from_raw`].
pub(crate) unsafe fn with_instance<M: Model>(
    ptr: *mut c_void,
    function: &str,
    f: impl FnOnce(&mut Live<M>) -> Outcome<()>,
) -> u32 {
    let Some(handle) = Handle::<M>::from_raw(ptr) else {
        return code(Status::Error);
    };
    let live = &mut handle.value;
    let outcome = live.usable().and_then(|()| {
        capturing(|| f(live)).unwrap_or_else(|message| {
            live.break_down();
            Err(Problem {
                status: Status::Fatal,
                message: format!("internal error: {message}; the instance is unusable, only freeInstance is allowed"),
            })
        })
    });
    match live.report(function, outcome) {
        Ok(()) => code(Status::Ok),
        Err(status) => code(status),
    }
}

/// Catches a panic in a function that has no instance to log to, answering `fallback`.
pub(crate) fn guard<R>(fallback: R, f: impl FnOnce() -> R) -> R {
    capturing(f).unwrap_or(fallback)
}

/// A C string as text, or None for NULL. Invalid UTF-8 is replaced, not refused.
///
/// # Safety
/// `ptr` must be NULL or a NUL-terminated string.
pub(crate) unsafe fn text(ptr: *const c_char) -> Option<String> {
    (!ptr.is_null()).then(|| CStr::from_ptr(ptr).to_string_lossy().into_owned())
}

/// The log categories an importer names in setDebugLogging (FMI 2 and 3 alike).
///
/// # Safety
/// `ptr` must be NULL or point to `n` NULL or NUL-terminated strings.
pub(crate) unsafe fn log_categories(ptr: *const *const c_char, n: usize) -> Outcome<Vec<String>> {
    Ok(slice(ptr, n, "categories")?.iter().map(|&c| text(c).unwrap_or_default()).collect())
}

/// An importer's array as a slice; NULL is allowed only for an empty array.
///
/// # Safety
/// `ptr` must be NULL or point to `n` readable values.
pub(crate) unsafe fn slice<'a, T>(ptr: *const T, n: usize, what: &str) -> Outcome<&'a [T]> {
    if n == 0 {
        Ok(&[])
    } else if ptr.is_null() {
        Err(Problem { status: Status::Error, message: format!("{what} is NULL but {n} values were announced") })
    } else {
        Ok(std::slice::from_raw_parts(ptr, n))
    }
}

/// An importer's output array as a mutable slice; NULL is allowed only for an empty array.
///
/// # Safety
/// `ptr` must be NULL or point to `n` writable values.
pub(crate) unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize, what: &str) -> Outcome<&'a mut [T]> {
    if n == 0 {
        Ok(&mut [])
    } else if ptr.is_null() {
        Err(Problem { status: Status::Error, message: format!("{what} is NULL but {n} values were announced") })
    } else {
        Ok(std::slice::from_raw_parts_mut(ptr, n))
    }
}

/// A refused call's outcome.
pub(crate) fn refuse<T>(message: impl Into<String>) -> Outcome<T> {
    Err(Problem { status: Status::Error, message: message.into() })
}

/// Writes through an importer's out-pointer, refusing NULL.
///
/// # Safety
/// `ptr` must be NULL or writable.
pub(crate) unsafe fn write_out<T>(ptr: *mut T, value: T, what: &str) -> Outcome<()> {
    if ptr.is_null() {
        return refuse(format!("{what} is NULL"));
    }
    ptr.write(value);
    Ok(())
}

/// Reads the variables `vrs` of type `ty` into `out`, one each, converted by `convert`: the getters of both
/// FMI versions.
pub(crate) fn read_values<M: Model, T>(
    live: &mut Live<M>,
    vrs: &[u32],
    out: &mut [T],
    ty: VarType,
    convert: fn(Value) -> T,
) -> Outcome<()> {
    for (slot, &r) in out.iter_mut().zip(vrs) {
        *slot = convert(live.get(r, ty)?);
    }
    Ok(())
}

/// Sets the variables `vrs` to `values`, one each, converted by `convert`: the setters of both FMI versions.
pub(crate) fn write_values<M: Model, T: Copy>(
    live: &mut Live<M>,
    vrs: &[u32],
    values: &[T],
    convert: fn(T) -> Value,
) -> Outcome<()> {
    for (&r, &v) in vrs.iter().zip(values) {
        live.set(r, convert(v))?;
    }
    Ok(())
}

/// A function of an interface the FMU does not provide (`function`, of either FMI version): Error with the
/// reason `why`.
///
/// # Safety
/// `instance` NULL or from the library's instantiate.
pub unsafe fn unsupported<M: Model>(instance: *mut c_void, function: &str, why: &'static str) -> u32 {
    with_instance::<M>(instance, function, |_| refuse(why))
}
