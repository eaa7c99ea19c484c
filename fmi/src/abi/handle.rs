//! What the importer holds as `void*`: an instance of the exported model, marked so that a NULL, stale or
//! foreign pointer is refused before it is used.

use crate::instance::Instance;
use crate::Model;
use std::ffi::c_void;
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

/// The mark of a live instance of model `M`.
const fn instance_magic<M: Model>() -> u64 {
    tag(M::NAME, 0x494e_5354)
}

/// An instance as the importer holds it: the instance and the FMU states it handed out, which it frees with
/// itself if the importer does not (the standard: freeInstance frees all the memory the FMU allocated).
pub(crate) struct Live<M: Model> {
    instance: Instance<M>,
    /// FMU states handed out and not freed. A state pointer is used only if it is in this list.
    pub states: Vec<*mut Vec<u8>>,
}

impl<M: Model> Deref for Live<M> {
    type Target = Instance<M>;
    fn deref(&self) -> &Instance<M> {
        &self.instance
    }
}

impl<M: Model> DerefMut for Live<M> {
    fn deref_mut(&mut self) -> &mut Instance<M> {
        &mut self.instance
    }
}

impl<M: Model> Drop for Live<M> {
    fn drop(&mut self) {
        for state in self.states.drain(..) {
            // SAFETY: every pointer in the list came from Box::into_raw and was removed when freed.
            drop(unsafe { Box::from_raw(state) });
        }
    }
}

/// A live instance handed to the importer as `void*`. `repr(C)` puts the mark first, where it is read before
/// anything else is trusted.
#[repr(C)]
pub(crate) struct Handle<M: Model> {
    magic: u64,
    /// The instance.
    pub value: Live<M>,
}

impl<M: Model> Handle<M> {
    /// A new instance's pointer.
    pub fn new_instance(instance: Instance<M>) -> *mut c_void {
        crate::capture::install_panic_capture();
        let live = Live { instance, states: Vec::new() };
        Box::into_raw(Box::new(Handle { magic: instance_magic::<M>(), value: live })) as *mut c_void
    }

    /// The handle behind an importer's pointer, or `None` for NULL or a pointer that is not one of ours.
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
        (magic == instance_magic::<M>()).then(|| &mut *(ptr as *mut Self))
    }

    /// Frees a handle made by [`Handle::new_instance`].
    ///
    /// # Safety
    /// `ptr` must come from `new_instance` and not be used again.
    pub unsafe fn free(ptr: *mut c_void) {
        if let Some(handle) = Self::from_raw(ptr) {
            handle.magic = 0;
            drop(Box::from_raw(handle as *mut Self));
        }
    }
}
