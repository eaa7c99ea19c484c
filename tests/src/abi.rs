//! The shipped FMU binaries driven through their C ABI (fmi-sys bindings), FMI 2 and FMI 3 behind one
//! interface, for the tests that call the entry points directly.
//!
//! The interface is safe on purpose although it passes raw pointers: the tests hand the FMU NULL, freed,
//! foreign and garbage pointers, and the FMU must refuse them without reading more than their first word.
#![allow(clippy::not_unsafe_ptr_arg_deref)]

use agv_fmi::numbering::Numbering;
use fmi_sys::fmi2::{self, Fmi2Binding};
use fmi_sys::fmi3::Fmi3Binding;
use std::cell::Cell;
use std::ffi::{c_char, c_void, CStr, CString};
use std::io::Read;
use std::path::PathBuf;

/// The shared library of a packaged FMU, extracted into a temporary folder of its own.
pub fn fmu_binary(version: &str, model: &str) -> PathBuf {
    let file = std::fs::File::open(crate::fmu(version, model)).unwrap();
    let mut archive = zip::ZipArchive::new(file).unwrap();
    let platform = if version == "2.0" { "linux64" } else { "x86_64-linux" };
    let mut bytes = Vec::new();
    archive.by_name(&format!("binaries/{platform}/{model}.so")).unwrap().read_to_end(&mut bytes).unwrap();
    let dir = crate::temp_dir(&format!("abi-{model}-{version}-{:?}", std::thread::current().id()));
    let path = dir.join(format!("{model}.so"));
    std::fs::write(&path, bytes).unwrap();
    path
}

/// `fmi3InstantiateCoSimulation` of `lib` with `token` and `logger`, no resources and no event mode, early return or
/// intermediate update.
///
/// # Safety
/// `lib` must be an FMI 3 Co-Simulation library.
pub unsafe fn instantiate_fmi3(
    lib: &Fmi3Binding,
    name: &CStr,
    token: &CStr,
    logger: fmi_sys::fmi3::fmi3LogMessageCallback,
) -> *mut c_void {
    let (visible, logging_on, event_mode_used, early_return_allowed) = (false, false, false, false);
    let (required_intermediate, n_required_intermediate, environment) = (std::ptr::null(), 0, std::ptr::null_mut());
    // SAFETY: every pointer is NULL or a live C string; the caller vouches for the library.
    unsafe {
        lib.fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            visible,
            logging_on,
            event_mode_used,
            early_return_allowed,
            required_intermediate,
            n_required_intermediate,
            environment,
            logger,
            None,
        )
    }
}

thread_local! {
    /// Messages the FMU logged on this thread: the loggers are called synchronously, on the caller's thread.
    static LOGGED: Cell<usize> = const { Cell::new(0) };
}

/// How many messages the FMU has logged on this thread so far.
pub fn logged() -> usize {
    LOGGED.with(Cell::get)
}

/// The FMI 2 logger. The FMU calls it as `logger(env, name, status, category, "%s", message)`; on x86-64 and
/// AArch64 System V a variadic call passes these pointer arguments as a plain one does, so a six-argument
/// function receives them (Rust cannot define variadic functions on stable).
unsafe extern "C" fn logger2(
    _env: fmi2::fmi2ComponentEnvironment,
    _name: fmi2::fmi2String,
    _status: fmi2::fmi2Status,
    _category: fmi2::fmi2String,
    _format: fmi2::fmi2String,
    _message: *const c_char,
) {
    LOGGED.with(|n| n.set(n.get() + 1));
}

unsafe extern "C" fn logger3(
    _env: *mut c_void,
    _status: fmi_sys::fmi3::fmi3Status,
    _category: *const c_char,
    _message: *const c_char,
) {
    LOGGED.with(|n| n.set(n.get() + 1));
}

/// An instance or FMU state pointer as the importer holds it.
pub type Ptr = *mut c_void;

/// The calls of one FMI version, with statuses as numbers (OK 0 .. Fatal 4). Value references are the table's
/// rows as FMI 2 numbers them (one past the last: FMI 3's `time`); [`Fmi3`] turns them into FMI 3's.
pub trait Api: Sync {
    /// A new Co-Simulation instance, or NULL.
    fn instantiate(&self, name: &CStr) -> Ptr;
    /// freeInstance.
    fn free(&self, i: Ptr);
    /// FMI 2 setupExperiment; FMI 3 keeps the start time for enterInitializationMode.
    fn setup(&self, i: Ptr, start: f64) -> Option<u32>;
    /// enterInitializationMode (FMI 3 with `start`).
    fn enter(&self, i: Ptr, start: f64) -> u32;
    /// exitInitializationMode.
    fn exit(&self, i: Ptr) -> u32;
    /// Sets Reals.
    fn set_real(&self, i: Ptr, vrs: &[u32], values: &[f64]) -> u32;
    /// Sets Integers.
    fn set_integer(&self, i: Ptr, vrs: &[u32], values: &[i32]) -> u32;
    /// Sets Booleans.
    fn set_boolean(&self, i: Ptr, vrs: &[u32], values: &[bool]) -> u32;
    /// Gets Reals.
    fn get_real(&self, i: Ptr, vrs: &[u32], values: &mut [f64]) -> u32;
    /// Gets Integers.
    fn get_integer(&self, i: Ptr, vrs: &[u32], values: &mut [i32]) -> u32;
    /// Gets Booleans.
    fn get_boolean(&self, i: Ptr, vrs: &[u32], values: &mut [bool]) -> u32;
    /// doStep.
    fn do_step(&self, i: Ptr, t: f64, h: f64) -> u32;
    /// terminate.
    fn terminate(&self, i: Ptr) -> u32;
    /// reset.
    fn reset(&self, i: Ptr) -> u32;
    /// getFMUState into `*state`.
    fn get_state(&self, i: Ptr, state: &mut Ptr) -> u32;
    /// setFMUState.
    fn set_state(&self, i: Ptr, state: Ptr) -> u32;
    /// freeFMUState.
    fn free_state(&self, i: Ptr, state: &mut Ptr) -> u32;
    /// serializedFMUStateSize then serializeFMUState.
    fn serialize(&self, i: Ptr, state: Ptr) -> (u32, Vec<u8>);
    /// deSerializeFMUState into `*state`.
    fn deserialize(&self, i: Ptr, bytes: &[u8], state: &mut Ptr) -> u32;
    /// setDebugLogging.
    fn debug_logging(&self, i: Ptr, on: bool, categories: &[&CStr]) -> u32;
}

/// The [`Api`] methods that are the same in both versions but for the names of their entry points: the end of
/// an instance's life, its FMU states and its logging, in the order of the [`Api`]'s declarations.
macro_rules! lifecycle_methods {
    (
        $terminate:ident, $reset:ident, $get:ident, $set:ident, $free:ident,
        $size:ident, $serialize:ident, $deserialize:ident, $logging:ident
    ) => {
        fn terminate(&self, i: Ptr) -> u32 {
            unsafe { self.lib.$terminate(i) }
        }
        fn reset(&self, i: Ptr) -> u32 {
            unsafe { self.lib.$reset(i) }
        }
        fn get_state(&self, i: Ptr, state: &mut Ptr) -> u32 {
            unsafe { self.lib.$get(i, state) }
        }
        fn set_state(&self, i: Ptr, state: Ptr) -> u32 {
            unsafe { self.lib.$set(i, state) }
        }
        fn free_state(&self, i: Ptr, state: &mut Ptr) -> u32 {
            unsafe { self.lib.$free(i, state) }
        }
        fn serialize(&self, i: Ptr, state: Ptr) -> (u32, Vec<u8>) {
            // SAFETY: `size` and `bytes` are live and as long as said.
            serialized(
                |size| unsafe { self.lib.$size(i, state, size) },
                |bytes| unsafe { self.lib.$serialize(i, state, bytes.as_mut_ptr().cast(), bytes.len()) },
            )
        }
        fn deserialize(&self, i: Ptr, bytes: &[u8], state: &mut Ptr) -> u32 {
            unsafe { self.lib.$deserialize(i, bytes.as_ptr().cast(), bytes.len(), state) }
        }
        fn debug_logging(&self, i: Ptr, on: bool, categories: &[&CStr]) -> u32 {
            let pointers: Vec<*const c_char> = categories.iter().map(|c| c.as_ptr()).collect();
            unsafe { self.lib.$logging(i, on.into(), pointers.len(), pointers.as_ptr()) }
        }
    };
}

/// The serialized state: its size from `size`, then its bytes from `write`; the first status that is not OK.
fn serialized(size: impl FnOnce(&mut usize) -> u32, write: impl FnOnce(&mut [u8]) -> u32) -> (u32, Vec<u8>) {
    let mut length = 0usize;
    let status = size(&mut length);
    if status != 0 {
        return (status, Vec::new());
    }
    let mut bytes = vec![0u8; length];
    (write(&mut bytes), bytes)
}

/// An FMU binary loaded for FMI 2.
pub struct Fmi2 {
    lib: Fmi2Binding,
    guid: CString,
    callbacks: Box<fmi2::fmi2CallbackFunctions>,
}

// SAFETY: the library keeps no global state; the callbacks hold a NULL environment and a thread-local counter.
unsafe impl Sync for Fmi2 {}
unsafe impl Send for Fmi2 {}

impl Fmi2 {
    /// Loads `model`'s FMI 2 binary; `guid` is the model's token.
    pub fn load(model: &str, guid: &str) -> Self {
        // SAFETY: the shipped FMU binary.
        let lib = unsafe { Fmi2Binding::new(fmu_binary("2.0", model)) }.unwrap();
        let callbacks = fmi2::fmi2CallbackFunctions {
            // SAFETY: see `logger2`.
            logger: Some(unsafe {
                std::mem::transmute::<
                    *const (),
                    unsafe extern "C" fn(
                        fmi2::fmi2ComponentEnvironment,
                        fmi2::fmi2String,
                        fmi2::fmi2Status,
                        fmi2::fmi2String,
                        fmi2::fmi2String,
                        ...
                    ),
                >(logger2 as *const ())
            }),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        };
        Fmi2 { lib, guid: CString::new(guid).unwrap(), callbacks: Box::new(callbacks) }
    }
}

// SAFETY (all methods): the arguments are valid pointers and lengths; the FMU is asked to check the rest.
impl Api for Fmi2 {
    fn instantiate(&self, name: &CStr) -> Ptr {
        unsafe {
            self.lib.fmi2Instantiate(
                name.as_ptr(),
                fmi2::fmi2Type_fmi2CoSimulation,
                self.guid.as_ptr(),
                c"file:///tmp".as_ptr(),
                &*self.callbacks,
                0,
                0,
            )
        }
    }
    fn free(&self, i: Ptr) {
        unsafe { self.lib.fmi2FreeInstance(i) }
    }
    fn setup(&self, i: Ptr, start: f64) -> Option<u32> {
        Some(unsafe { self.lib.fmi2SetupExperiment(i, 0, 0.0, start, 0, 0.0) })
    }
    fn enter(&self, i: Ptr, _start: f64) -> u32 {
        unsafe { self.lib.fmi2EnterInitializationMode(i) }
    }
    fn exit(&self, i: Ptr) -> u32 {
        unsafe { self.lib.fmi2ExitInitializationMode(i) }
    }
    fn set_real(&self, i: Ptr, vrs: &[u32], values: &[f64]) -> u32 {
        unsafe { self.lib.fmi2SetReal(i, vrs.as_ptr(), vrs.len().min(values.len()), values.as_ptr()) }
    }
    fn set_integer(&self, i: Ptr, vrs: &[u32], values: &[i32]) -> u32 {
        unsafe { self.lib.fmi2SetInteger(i, vrs.as_ptr(), vrs.len().min(values.len()), values.as_ptr()) }
    }
    fn set_boolean(&self, i: Ptr, vrs: &[u32], values: &[bool]) -> u32 {
        let ints: Vec<i32> = values.iter().map(|&b| b as i32).collect();
        unsafe { self.lib.fmi2SetBoolean(i, vrs.as_ptr(), vrs.len().min(ints.len()), ints.as_ptr()) }
    }
    fn get_real(&self, i: Ptr, vrs: &[u32], values: &mut [f64]) -> u32 {
        unsafe { self.lib.fmi2GetReal(i, vrs.as_ptr(), vrs.len().min(values.len()), values.as_mut_ptr()) }
    }
    fn get_integer(&self, i: Ptr, vrs: &[u32], values: &mut [i32]) -> u32 {
        unsafe { self.lib.fmi2GetInteger(i, vrs.as_ptr(), vrs.len().min(values.len()), values.as_mut_ptr()) }
    }
    fn get_boolean(&self, i: Ptr, vrs: &[u32], values: &mut [bool]) -> u32 {
        let mut ints = vec![0i32; values.len()];
        let status = unsafe { self.lib.fmi2GetBoolean(i, vrs.as_ptr(), vrs.len().min(ints.len()), ints.as_mut_ptr()) };
        for (b, v) in values.iter_mut().zip(ints) {
            *b = v != 0;
        }
        status
    }
    fn do_step(&self, i: Ptr, t: f64, h: f64) -> u32 {
        unsafe { self.lib.fmi2DoStep(i, t, h, 1) }
    }
    lifecycle_methods!(
        fmi2Terminate,
        fmi2Reset,
        fmi2GetFMUstate,
        fmi2SetFMUstate,
        fmi2FreeFMUstate,
        fmi2SerializedFMUstateSize,
        fmi2SerializeFMUstate,
        fmi2DeSerializeFMUstate,
        fmi2SetDebugLogging
    );
}

/// An FMU binary loaded for FMI 3.
pub struct Fmi3 {
    lib: Fmi3Binding,
    token: CString,
    /// Rows of the model's table: the [`Api`]'s references are rows, `rows` is FMI 3's `time`.
    rows: u32,
}

// SAFETY: as for [`Fmi2`].
unsafe impl Sync for Fmi3 {}
unsafe impl Send for Fmi3 {}

impl Fmi3 {
    /// Loads `model`'s FMI 3 binary; `token` is its instantiation token.
    pub fn load(model: &str, token: &str) -> Self {
        // SAFETY: the shipped FMU binary.
        let lib = unsafe { Fmi3Binding::new(fmu_binary("3.0", model)) }.unwrap();
        let (_, info) =
            agv_fmu::models::all().into_iter().find(|(_, info)| info.name == model).expect("a model of ours");
        Fmi3 { lib, token: CString::new(token).unwrap(), rows: info.variables.len() as u32 }
    }

    /// FMI 3's value references of the [`Api`]'s references (table rows; `rows` for `time`; anything else is
    /// kept unknown).
    fn references(&self, rows: &[u32]) -> Vec<u32> {
        rows.iter()
            .map(|&r| match r {
                r if r < self.rows => Numbering::Fmi3.vr(r as usize),
                r if r == self.rows => Numbering::Fmi3.time().expect("FMI 3 has time"),
                r => r.saturating_add(2),
            })
            .collect()
    }
}

// SAFETY (all methods): as for [`Fmi2`].
impl Api for Fmi3 {
    fn instantiate(&self, name: &CStr) -> Ptr {
        unsafe { instantiate_fmi3(&self.lib, name, &self.token, Some(logger3)) }
    }
    fn free(&self, i: Ptr) {
        unsafe { self.lib.fmi3FreeInstance(i) }
    }
    fn setup(&self, _i: Ptr, _start: f64) -> Option<u32> {
        None
    }
    fn enter(&self, i: Ptr, start: f64) -> u32 {
        unsafe { self.lib.fmi3EnterInitializationMode(i, false, 0.0, start, false, 0.0) }
    }
    fn exit(&self, i: Ptr) -> u32 {
        unsafe { self.lib.fmi3ExitInitializationMode(i) }
    }
    fn set_real(&self, i: Ptr, vrs: &[u32], values: &[f64]) -> u32 {
        unsafe { self.lib.fmi3SetFloat64(i, self.references(vrs).as_ptr(), vrs.len(), values.as_ptr(), values.len()) }
    }
    fn set_integer(&self, i: Ptr, vrs: &[u32], values: &[i32]) -> u32 {
        unsafe { self.lib.fmi3SetInt32(i, self.references(vrs).as_ptr(), vrs.len(), values.as_ptr(), values.len()) }
    }
    fn set_boolean(&self, i: Ptr, vrs: &[u32], values: &[bool]) -> u32 {
        unsafe { self.lib.fmi3SetBoolean(i, self.references(vrs).as_ptr(), vrs.len(), values.as_ptr(), values.len()) }
    }
    fn get_real(&self, i: Ptr, vrs: &[u32], values: &mut [f64]) -> u32 {
        unsafe {
            self.lib.fmi3GetFloat64(i, self.references(vrs).as_ptr(), vrs.len(), values.as_mut_ptr(), values.len())
        }
    }
    fn get_integer(&self, i: Ptr, vrs: &[u32], values: &mut [i32]) -> u32 {
        unsafe { self.lib.fmi3GetInt32(i, self.references(vrs).as_ptr(), vrs.len(), values.as_mut_ptr(), values.len()) }
    }
    fn get_boolean(&self, i: Ptr, vrs: &[u32], values: &mut [bool]) -> u32 {
        unsafe {
            self.lib.fmi3GetBoolean(i, self.references(vrs).as_ptr(), vrs.len(), values.as_mut_ptr(), values.len())
        }
    }
    fn do_step(&self, i: Ptr, t: f64, h: f64) -> u32 {
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
        unsafe { self.lib.fmi3DoStep(i, t, h, false, &mut event, &mut terminate, &mut early, &mut last) }
    }
    lifecycle_methods!(
        fmi3Terminate,
        fmi3Reset,
        fmi3GetFMUState,
        fmi3SetFMUState,
        fmi3FreeFMUState,
        fmi3SerializedFMUStateSize,
        fmi3SerializeFMUState,
        fmi3DeserializeFMUState,
        fmi3SetDebugLogging
    );
}
