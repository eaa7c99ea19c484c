//! FMU state get/set/free/serialize, shared by FMI 2 and FMI 3 (both hand out states as `void*`). An instance
//! keeps the list of the states it handed out: a pointer is used only if it is on that list, so a freed,
//! foreign or garbage pointer is refused without being read, and freeInstance frees what is left.

use super::call::{refuse, slice, slice_mut, write_out};
use super::handle::Live;
use crate::instance::Outcome;
use crate::Model;
use std::ffi::c_void;

/// The state behind `ptr` if this instance handed it out.
fn find<M: Model>(live: &Live<M>, ptr: *mut c_void) -> Option<*mut Vec<u8>> {
    live.states.iter().copied().find(|s| *s as *mut c_void == ptr)
}

/// The bytes of a state of this instance.
fn bytes<M: Model>(live: &Live<M>, ptr: *mut c_void) -> Outcome<&Vec<u8>> {
    match find(live, ptr) {
        // SAFETY: on the list, so made by Box::into_raw and not freed.
        Some(state) => Ok(unsafe { &*state }),
        None => refuse("FMU state is NULL, freed, or not a state of this instance"),
    }
}

/// Puts `data` into `*state`: into the state already there if it is one of ours, else into a new one.
///
/// # Safety
/// `state` NULL or writable.
unsafe fn store<M: Model>(live: &mut Live<M>, state: *mut *mut c_void, data: Vec<u8>) -> Outcome<()> {
    if state.is_null() {
        return refuse("FMU state pointer is NULL");
    }
    if (*state).is_null() {
        let fresh = Box::into_raw(Box::new(data));
        live.states.push(fresh);
        *state = fresh as *mut c_void;
        return Ok(());
    }
    match find(live, *state) {
        // SAFETY: on the list.
        Some(existing) => *existing = data,
        None => return refuse("*FMUState is neither NULL nor a state of this instance"),
    }
    Ok(())
}

/// Takes the instance's state into `*state`.
///
/// # Safety
/// `state` NULL or writable.
pub(crate) unsafe fn get<M: Model>(live: &mut Live<M>, state: *mut *mut c_void) -> Outcome<()> {
    let data = live.snapshot()?;
    store(live, state, data)
}

/// Restores the instance from `state`.
pub(crate) fn set<M: Model>(live: &mut Live<M>, state: *mut c_void) -> Outcome<()> {
    let data = bytes(live, state)?.clone();
    live.restore(&data)
}

/// Frees `*state` and sets it to NULL; NULL is ignored, as the standard says.
///
/// # Safety
/// `state` NULL or writable.
pub(crate) unsafe fn free<M: Model>(live: &mut Live<M>, state: *mut *mut c_void) -> Outcome<()> {
    if state.is_null() || (*state).is_null() {
        return Ok(());
    }
    let Some(found) = find(live, *state) else {
        return refuse("FMU state was freed already or is not a state of this instance");
    };
    live.states.retain(|s| *s != found);
    // SAFETY: it was on the list, and is no longer.
    drop(Box::from_raw(found));
    *state = std::ptr::null_mut();
    Ok(())
}

/// Writes the serialized size of `state`.
///
/// # Safety
/// `size` NULL or writable.
pub(crate) unsafe fn size<M: Model>(live: &Live<M>, state: *mut c_void, size: *mut usize) -> Outcome<()> {
    write_out(size, bytes(live, state)?.len(), "size")
}

/// Copies the serialized `state` into the importer's buffer of `size` bytes.
///
/// # Safety
/// `out` NULL or writable for `size` bytes.
pub(crate) unsafe fn serialize<M: Model>(live: &Live<M>, state: *mut c_void, out: *mut u8, size: usize) -> Outcome<()> {
    let data = bytes(live, state)?;
    if size < data.len() {
        return refuse(format!("buffer of {size} bytes is smaller than the state's {}", data.len()));
    }
    slice_mut(out, data.len(), "serializedState")?.copy_from_slice(data);
    Ok(())
}

/// Checks serialized bytes and makes (or refills) a state from them.
///
/// # Safety
/// `data` NULL or readable for `size` bytes; `state` NULL or writable.
pub(crate) unsafe fn deserialize<M: Model>(
    live: &mut Live<M>,
    data: *const u8,
    size: usize,
    state: *mut *mut c_void,
) -> Outcome<()> {
    let data = slice(data, size, "serializedState")?.to_vec();
    live.check_snapshot(&data)?;
    store(live, state, data)
}

/// The six FMU-state entry points of one FMI version, under its names (FMI 2 writes `FMUstate`, FMI 3
/// `FMUState`) and with its byte type: the same bodies for both. The caller's module has `Model`, `c_void`,
/// `with_instance` and this module as `state` in scope.
macro_rules! entry_points {
    ($byte:ty; $get:ident, $set:ident, $free:ident, $size:ident, $serialize:ident, $deserialize:ident) => {
        /// # Safety
        /// `state` writable; `*state` NULL or a state of this library.
        pub unsafe fn $get<M: Model>(instance: *mut c_void, state: *mut *mut c_void) -> u32 {
            with_instance::<M>(instance, stringify!($get), |live| state::get(live, state))
        }

        /// # Safety
        /// `state` a state of this library.
        pub unsafe fn $set<M: Model>(instance: *mut c_void, state: *mut c_void) -> u32 {
            with_instance::<M>(instance, stringify!($set), |live| state::set(live, state))
        }

        /// # Safety
        /// `state` writable; `*state` a state of this library or NULL.
        pub unsafe fn $free<M: Model>(instance: *mut c_void, state: *mut *mut c_void) -> u32 {
            with_instance::<M>(instance, stringify!($free), |live| state::free(live, state))
        }

        /// # Safety
        /// `size` writable.
        pub unsafe fn $size<M: Model>(instance: *mut c_void, state: *mut c_void, size: *mut usize) -> u32 {
            with_instance::<M>(instance, stringify!($size), |live| state::size(live, state, size))
        }

        /// # Safety
        /// `bytes` writable for `size` bytes.
        pub unsafe fn $serialize<M: Model>(
            instance: *mut c_void,
            state: *mut c_void,
            bytes: *mut $byte,
            size: usize,
        ) -> u32 {
            with_instance::<M>(instance, stringify!($serialize), |live| {
                state::serialize(live, state, bytes.cast(), size)
            })
        }

        /// # Safety
        /// `bytes` readable for `size` bytes, `state` writable.
        pub unsafe fn $deserialize<M: Model>(
            instance: *mut c_void,
            bytes: *const $byte,
            size: usize,
            state: *mut *mut c_void,
        ) -> u32 {
            with_instance::<M>(instance, stringify!($deserialize), |live| {
                state::deserialize(live, bytes.cast(), size, state)
            })
        }
    };
}
pub(super) use entry_points;
