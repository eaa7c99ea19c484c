//! The C ABI: FMI 2.0 and FMI 3.0 Co-Simulation entry points for the model of this build ([`crate::Exported`]).
//! Every entry point catches panics and checks its pointers; what goes wrong is answered with a status code and
//! a message through the importer's logger.

mod fmi2;
mod fmi3;
mod state;

use crate::instance::{Instance, Outcome, Problem, Status};
use crate::Exported;
use std::ffi::{c_char, c_void, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Marks a live instance, so that a stale or foreign pointer is refused rather than used (as far as it can be).
const INSTANCE_MAGIC: u64 = 0x4147_565f_494e_5354;
/// Marks an FMU state made by this library.
const STATE_MAGIC: u64 = 0x4147_565f_5354_4154;

/// A value handed to the importer as `void*`, marked so that a pointer that is not one of ours is refused.
pub(crate) struct Tagged<T, const MAGIC: u64> {
    magic: u64,
    /// The value.
    pub value: T,
}

/// What the importer holds as its instance pointer.
pub(crate) type Handle = Tagged<Instance<Exported>, INSTANCE_MAGIC>;
/// What the importer holds as an FMU state pointer: the serialized snapshot.
pub(crate) type StateBox = Tagged<Vec<u8>, STATE_MAGIC>;

impl<T, const MAGIC: u64> Tagged<T, MAGIC> {
    /// Boxes `value` and returns the pointer handed to the importer.
    pub fn into_raw(value: T) -> *mut c_void {
        Box::into_raw(Box::new(Tagged::<T, MAGIC> { magic: MAGIC, value })) as *mut c_void
    }

    /// The value behind an importer's pointer, or `None` for NULL or a pointer that is not one of ours.
    ///
    /// # Safety
    /// `ptr` must be NULL or point to readable memory of at least this type's size.
    pub unsafe fn from_raw<'a>(ptr: *mut c_void) -> Option<&'a mut Self> {
        let tagged = (ptr as *mut Self).as_mut()?;
        (tagged.magic == MAGIC).then_some(tagged)
    }

    /// Frees a value made by [`Tagged::into_raw`].
    ///
    /// # Safety
    /// `ptr` must come from `into_raw` and not be used again.
    pub unsafe fn free(ptr: *mut c_void) {
        if let Some(tagged) = Self::from_raw(ptr) {
            tagged.magic = 0;
            drop(Box::from_raw(tagged as *mut Self));
        }
    }
}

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

/// The text of a panic payload.
fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// Runs `f` on the instance behind `ptr`: NULL or foreign pointers get Error, problems are logged, a panic is
/// caught, logged and answered with Error.
///
/// # Safety
/// As [`Handle::from_raw`].
pub(crate) unsafe fn with_instance(ptr: *mut c_void, function: &str, f: impl FnOnce(&mut Instance<Exported>) -> Outcome<()>) -> u32 {
    let Some(handle) = Handle::from_raw(ptr) else {
        return code(Status::Error);
    };
    let instance = &mut handle.value;
    let result = catch_unwind(AssertUnwindSafe(|| f(instance)));
    let outcome = match result {
        Ok(outcome) => outcome,
        Err(payload) => Err(Problem { status: Status::Error, message: format!("internal error: {}", panic_message(payload.as_ref())) }),
    };
    match handle.value.report(function, outcome) {
        Ok(()) => code(Status::Ok),
        Err(status) => code(status),
    }
}

/// Catches a panic in a function that has no instance to log to, answering `fallback`.
pub(crate) fn guard<R>(fallback: R, f: impl FnOnce() -> R) -> R {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or(fallback)
}

/// A C string as text, or None for NULL. Invalid UTF-8 is replaced, not refused.
///
/// # Safety
/// `ptr` must be NULL or a NUL-terminated string.
pub(crate) unsafe fn text(ptr: *const c_char) -> Option<String> {
    (!ptr.is_null()).then(|| CStr::from_ptr(ptr).to_string_lossy().into_owned())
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
