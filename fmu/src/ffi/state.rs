//! FMU state get/set/free/serialize, shared by FMI 2 and FMI 3 (both hand out states as `void*`).

use super::{refuse, slice, slice_mut, write_out, StateBox};
use crate::instance::{Instance, Outcome};
use crate::Exported;
use std::ffi::c_void;

/// Takes the instance's state into `*state`, reusing the state already there if it is one of ours.
///
/// # Safety
/// `state` NULL or writable; `*state` NULL or a state of this library.
pub(crate) unsafe fn get(inst: &mut Instance<Exported>, state: *mut *mut c_void) -> Outcome<()> {
    if state.is_null() {
        return refuse("FMU state pointer is NULL");
    }
    let bytes = inst.snapshot()?;
    match StateBox::from_raw(*state) {
        // The importer hands back a state to overwrite.
        Some(existing) => existing.value = bytes,
        None => *state = StateBox::into_raw(bytes),
    }
    Ok(())
}

/// Restores the instance from `state`.
///
/// # Safety
/// `state` NULL or a pointer of at least a state's size.
pub(crate) unsafe fn set(inst: &mut Instance<Exported>, state: *mut c_void) -> Outcome<()> {
    match StateBox::from_raw(state) {
        None => refuse("FMU state is NULL or not a state of this FMU"),
        Some(s) => inst.restore(&s.value),
    }
}

/// Frees `*state` and sets it to NULL.
///
/// # Safety
/// `state` NULL or writable; `*state` NULL or a state of this library.
pub(crate) unsafe fn free(state: *mut *mut c_void) -> Outcome<()> {
    if state.is_null() {
        return refuse("FMU state pointer is NULL");
    }
    StateBox::free(*state);
    *state = std::ptr::null_mut();
    Ok(())
}

/// Writes the serialized size of `state`.
///
/// # Safety
/// `size` NULL or writable.
pub(crate) unsafe fn size(state: *mut c_void, size: *mut usize) -> Outcome<()> {
    match StateBox::from_raw(state) {
        None => refuse("FMU state is NULL or not a state of this FMU"),
        Some(s) => write_out(size, s.value.len(), "size"),
    }
}

/// Copies the serialized `state` into the importer's buffer of `size` bytes.
///
/// # Safety
/// `bytes` NULL or writable for `size` bytes.
pub(crate) unsafe fn serialize(state: *mut c_void, bytes: *mut u8, size: usize) -> Outcome<()> {
    let Some(s) = StateBox::from_raw(state) else { return refuse("FMU state is NULL or not a state of this FMU") };
    if size < s.value.len() {
        return refuse(format!("buffer of {size} bytes is smaller than the state's {}", s.value.len()));
    }
    slice_mut(bytes, s.value.len(), "serializedState")?.copy_from_slice(&s.value);
    Ok(())
}

/// Checks serialized bytes and makes (or refills) a state from them.
///
/// # Safety
/// `bytes` NULL or readable for `size` bytes; `state` NULL or writable.
pub(crate) unsafe fn deserialize(inst: &Instance<Exported>, bytes: *const u8, size: usize, state: *mut *mut c_void) -> Outcome<()> {
    let data = slice(bytes, size, "serializedState")?.to_vec();
    inst.check_snapshot(&data)?;
    if state.is_null() {
        return refuse("FMU state pointer is NULL");
    }
    match StateBox::from_raw(*state) {
        Some(existing) => existing.value = data,
        None => *state = StateBox::into_raw(data),
    }
    Ok(())
}
