//! The C ABI: FMI 2.0 and FMI 3.0 Co-Simulation entry points for the model of this build ([`crate::Exported`]).
//! Every entry point catches panics and checks its pointers; what goes wrong is answered with a status code and
//! a message through the importer's logger.

mod fmi2;
mod fmi3;
mod state;

use crate::Exported;
use agv_fmu::capture::{capturing, install_panic_capture};
use agv_fmu::instance::{Instance, Outcome, Problem, Status};
use agv_fmu::Model;
use std::ffi::{c_char, c_void, CStr};
use std::ops::{Deref, DerefMut};

/// FNV-1a of a model's name and a salt: each model's library marks its instances with its own tag, so that an
/// instance of one model passed to another model's library is refused.
const fn tag(name: &str, salt: u64) -> u64 {
    let bytes = name.as_bytes();
    let mut hash = 0xcbf2_9ce4_8422_2325 ^ salt;
    let mut i = 0;
    while i < bytes.len() {
        hash ^= bytes[i] as u64;
        hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
        i += 1;
    }
    hash
}

/// Marks a live instance of this library's model, so that a stale or foreign pointer is refused rather than
/// used (as far as reading its first word allows).
const INSTANCE_MAGIC: u64 = tag(Exported::NAME, 0x494e_5354);

/// A value handed to the importer as `void*`, marked so that a pointer that is not one of ours is refused.
/// `repr(C)` puts the mark first, where it is read before anything else is trusted.
#[repr(C)]
pub(crate) struct Tagged<T, const MAGIC: u64> {
    magic: u64,
    /// The value.
    pub value: T,
}

/// An instance as the importer holds it: the instance and the FMU states it handed out, which it frees with
/// itself if the importer does not (the standard: freeInstance frees all the memory the FMU allocated).
pub(crate) struct Live {
    instance: Instance<Exported>,
    /// FMU states handed out and not freed. A state pointer is used only if it is in this list.
    pub states: Vec<*mut Vec<u8>>,
}

impl Deref for Live {
    type Target = Instance<Exported>;
    fn deref(&self) -> &Instance<Exported> {
        &self.instance
    }
}

impl DerefMut for Live {
    fn deref_mut(&mut self) -> &mut Instance<Exported> {
        &mut self.instance
    }
}

impl Drop for Live {
    fn drop(&mut self) {
        for state in self.states.drain(..) {
            // SAFETY: every pointer in the list came from Box::into_raw and was removed when freed.
            drop(unsafe { Box::from_raw(state) });
        }
    }
}

/// What the importer holds as its instance pointer.
pub(crate) type Handle = Tagged<Live, INSTANCE_MAGIC>;

impl Handle {
    /// A new instance's pointer.
    pub fn new_instance(instance: Instance<Exported>) -> *mut c_void {
        install_panic_capture();
        Self::into_raw(Live { instance, states: Vec::new() })
    }
}

impl<T, const MAGIC: u64> Tagged<T, MAGIC> {
    /// Boxes `value` and returns the pointer handed to the importer.
    pub fn into_raw(value: T) -> *mut c_void {
        Box::into_raw(Box::new(Tagged::<T, MAGIC> { magic: MAGIC, value })) as *mut c_void
    }

    /// The value behind an importer's pointer, or `None` for NULL or a pointer that is not one of ours.
    ///
    /// Only the mark is read (as a plain integer) before the pointer is taken for a value: a reference to
    /// memory that is not a valid value would let the compiler read more of it.
    ///
    /// # Safety
    /// `ptr` must be NULL or point to at least 8 readable, aligned bytes.
    pub unsafe fn from_raw<'a>(ptr: *mut c_void) -> Option<&'a mut Self> {
        if ptr.is_null() || !(ptr as usize).is_multiple_of(std::mem::align_of::<u64>()) {
            return None;
        }
        let magic = std::ptr::read_volatile(ptr as *const u64);
        (magic == MAGIC).then(|| &mut *(ptr as *mut Self))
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

/// Runs `f` on the instance behind `ptr`. NULL or foreign pointers get Error; problems are logged. A panic is
/// caught and logged through the importer's logger, and leaves the instance broken: this and every later call
/// but freeInstance answer Fatal.
///
/// # Safety
/// As [`Handle::from_raw`].
pub(crate) unsafe fn with_instance(ptr: *mut c_void, function: &str, f: impl FnOnce(&mut Live) -> Outcome<()>) -> u32 {
    let Some(handle) = Handle::from_raw(ptr) else {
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
