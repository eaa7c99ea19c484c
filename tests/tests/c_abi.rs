//! The C ABI driven directly (fmi-sys bindings on the shipped binary): NULL pointers, calls out of order,
//! foreign pointers, and instances created, stepped and freed on different threads.

use agv_fmi::numbering::Numbering;
use agv_fmu_controller_model::INFO;
use agv_tests::abi::{fmu_binary, instantiate_fmi3};
use fmi_sys::fmi2::*;
use fmi_sys::fmi3::Fmi3Binding;
use std::ffi::{c_char, CStr, CString};
use std::sync::Mutex;

static MESSAGES: Mutex<Vec<String>> = Mutex::new(Vec::new());

/// An FMI 2 logger. The FMU calls it as `logger(env, name, status, category, "%s", message)`; on x86-64 and
/// AArch64 System V a variadic call passes these pointer arguments as a plain one does, so a six-argument
/// function receives the message (Rust cannot define variadic functions on stable).
unsafe extern "C" fn logger(
    _env: fmi2ComponentEnvironment,
    _name: fmi2String,
    _status: fmi2Status,
    _category: fmi2String,
    format: fmi2String,
    message: *const c_char,
) {
    assert_eq!(CStr::from_ptr(format).to_str().unwrap(), "%s");
    MESSAGES.lock().unwrap().push(CStr::from_ptr(message).to_string_lossy().into_owned());
}

fn callbacks() -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        // SAFETY: see `logger`.
        logger: Some(unsafe {
            std::mem::transmute::<
                *const (),
                unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...),
            >(logger as *const ())
        }),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    }
}

fn last_message() -> String {
    MESSAGES.lock().unwrap().last().cloned().unwrap_or_default()
}

struct Fmu2 {
    lib: Fmi2Binding,
    guid: CString,
    callbacks: Box<fmi2CallbackFunctions>,
}

// SAFETY: the library's functions may be called from any thread (no global state); the callbacks hold only a
// NULL environment and a thread-safe logger.
unsafe impl Send for Fmu2 {}
unsafe impl Sync for Fmu2 {}

impl Fmu2 {
    fn load() -> Self {
        // SAFETY: the shipped FMU binary.
        let lib = unsafe { Fmi2Binding::new(fmu_binary("2.0", "AgvController")) }.unwrap();
        Fmu2 { lib, guid: CString::new(INFO.token()).unwrap(), callbacks: Box::new(callbacks()) }
    }

    fn instantiate(&self, name: &str) -> fmi2Component {
        let name = CString::new(name).unwrap();
        unsafe {
            self.lib.fmi2Instantiate(
                name.as_ptr(),
                fmi2Type_fmi2CoSimulation,
                self.guid.as_ptr(),
                c"file:///tmp".as_ptr(),
                &*self.callbacks,
                0,
                0,
            )
        }
    }

    fn initialized(&self, name: &str) -> fmi2Component {
        let c = self.instantiate(name);
        assert!(!c.is_null());
        unsafe {
            assert_eq!(self.lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2Status_fmi2OK);
            assert_eq!(self.lib.fmi2EnterInitializationMode(c), fmi2Status_fmi2OK);
            assert_eq!(self.lib.fmi2ExitInitializationMode(c), fmi2Status_fmi2OK);
        }
        c
    }
}

#[test]
fn null_pointers_and_foreign_pointers_are_refused() {
    let f = Fmu2::load();
    unsafe {
        let lib = &f.lib;
        // No callbacks, or no logger: no instance, and nobody could be told why. A NULL name, a NULL GUID or
        // Model Exchange: no instance, and a message that says why.
        let no_logger = fmi2CallbackFunctions { logger: None, ..callbacks() };
        let (name, guid, null) = (c"x".as_ptr(), f.guid.as_ptr(), std::ptr::null::<std::ffi::c_char>());
        let (co_simulation, model_exchange) = (fmi2Type_fmi2CoSimulation, fmi2Type_fmi2ModelExchange);
        let refusals: [(_, _, _, *const fmi2CallbackFunctions, Option<&str>); 5] = [
            (name, co_simulation, guid, std::ptr::null(), None),
            (name, co_simulation, guid, &no_logger, None),
            (null, co_simulation, guid, &*f.callbacks, Some("instanceName is NULL")),
            (name, co_simulation, null, &*f.callbacks, Some("does not match")),
            (name, model_exchange, guid, &*f.callbacks, Some("Co-Simulation only")),
        ];
        for (name, kind, guid, callbacks, message) in refusals {
            assert!(lib.fmi2Instantiate(name, kind, guid, null, callbacks, 0, 0).is_null(), "{message:?}");
            if let Some(message) = message {
                assert!(last_message().contains(message), "{}", last_message());
            }
        }

        // NULL instance everywhere: Error, no crash.
        let null = std::ptr::null_mut();
        assert_eq!(lib.fmi2DoStep(null, 0.0, 0.1, 1), fmi2Status_fmi2Error);
        assert_eq!(lib.fmi2EnterInitializationMode(null), fmi2Status_fmi2Error);
        assert_eq!(lib.fmi2Reset(null), fmi2Status_fmi2Error);
        lib.fmi2FreeInstance(null);
        // A pointer that is not an instance of this library.
        let mut not_an_instance = [0u64; 16];
        assert_eq!(lib.fmi2Terminate(not_an_instance.as_mut_ptr() as fmi2Component), fmi2Status_fmi2Error);

        let c = f.initialized("nulls");
        let vrs = [INFO.vr("k1").unwrap(), INFO.vr("k2").unwrap()];
        let mut values = [0.0; 2];
        assert_eq!(lib.fmi2GetReal(c, std::ptr::null(), 2, values.as_mut_ptr()), fmi2Status_fmi2Error);
        assert!(last_message().contains("vr is NULL"), "{}", last_message());
        assert_eq!(lib.fmi2GetReal(c, vrs.as_ptr(), 2, std::ptr::null_mut()), fmi2Status_fmi2Error);
        assert_eq!(lib.fmi2SetInteger(c, vrs.as_ptr(), 1, std::ptr::null()), fmi2Status_fmi2Error);
        // Zero values with NULL arrays is fine.
        assert_eq!(lib.fmi2GetReal(c, std::ptr::null(), 0, std::ptr::null_mut()), fmi2Status_fmi2OK);
        assert_eq!(lib.fmi2GetFMUstate(c, std::ptr::null_mut()), fmi2Status_fmi2Error);
        assert_eq!(lib.fmi2SetFMUstate(c, std::ptr::null_mut()), fmi2Status_fmi2Error);
        assert_eq!(lib.fmi2SetFMUstate(c, not_an_instance.as_mut_ptr() as fmi2FMUstate), fmi2Status_fmi2Error);
        let mut size = 0usize;
        assert_eq!(lib.fmi2SerializedFMUstateSize(c, std::ptr::null_mut(), &mut size), fmi2Status_fmi2Error);
        assert_eq!(lib.fmi2DeSerializeFMUstate(c, std::ptr::null(), 10, std::ptr::null_mut()), fmi2Status_fmi2Error);
        let mut t = 0.0;
        assert_eq!(lib.fmi2GetRealStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut t), fmi2Status_fmi2OK);
        assert_eq!(
            lib.fmi2GetRealStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, std::ptr::null_mut()),
            fmi2Status_fmi2Error
        );
        // Unsupported functions answer Error with a reason.
        assert_eq!(lib.fmi2CancelStep(c), fmi2Status_fmi2Error);
        assert!(last_message().contains("no step to cancel"), "{}", last_message());
        assert_eq!(
            lib.fmi2GetDirectionalDerivative(
                c,
                std::ptr::null(),
                0,
                std::ptr::null(),
                0,
                std::ptr::null(),
                std::ptr::null_mut()
            ),
            fmi2Status_fmi2Error
        );
        // A '%' in a message reaches the logger as text, not as a format.
        let categories = [c"log%sEvents%n".as_ptr()];
        assert_eq!(lib.fmi2SetDebugLogging(c, 1, 1, categories.as_ptr()), fmi2Status_fmi2Error);
        assert!(last_message().contains("log%sEvents%n"), "{}", last_message());
        // The instance still works.
        assert_eq!(lib.fmi2DoStep(c, 0.0, 0.1, 1), fmi2Status_fmi2OK);
        lib.fmi2FreeInstance(c);
    }
}

#[test]
fn fmi3_null_pointers_are_refused() {
    // SAFETY: the shipped FMU binary.
    let lib = unsafe { Fmi3Binding::new(fmu_binary("3.0", "AgvController")) }.unwrap();
    let token = CString::new(INFO.token()).unwrap();
    unsafe {
        let i = instantiate_fmi3(&lib, c"i", &token, None);
        assert!(!i.is_null(), "a NULL logger is allowed in FMI 3");
        // doStep with NULL out-pointers: Error (3), for a NULL instance and for a real one.
        let (no, time) = (std::ptr::null_mut(), std::ptr::null_mut());
        let step_without_flags = |instance| lib.fmi3DoStep(instance, 0.0, 0.1, true, no, no, no, time);
        assert_eq!(step_without_flags(std::ptr::null_mut()), 3);
        assert_eq!(lib.fmi3EnterInitializationMode(i, false, 0.0, 0.0, false, 0.0), 0);
        assert_eq!(lib.fmi3ExitInitializationMode(i), 0);
        assert_eq!(step_without_flags(i), 3);
        let mut values = [0.0; 2];
        assert_eq!(lib.fmi3GetFloat64(i, std::ptr::null(), 2, values.as_mut_ptr(), 2), 3);
        // FMI 3 value references are positions in ModelVariables, time first: the table's row + 2.
        let vr3 = |name| Numbering::Fmi3.vr(INFO.vr(name).unwrap() as usize);
        let vrs = [vr3("k1"), vr3("k2")];
        assert_eq!(lib.fmi3GetFloat64(i, vrs.as_ptr(), 2, values.as_mut_ptr(), 1), 3);
        assert_eq!(lib.fmi3GetFloat64(i, vrs.as_ptr(), 2, values.as_mut_ptr(), 2), 0);
        assert_eq!(values, [9.0, 4000.0]);
        // Types the model does not have, and interfaces it does not provide.
        let mut f32s = [0.0f32; 1];
        assert_eq!(lib.fmi3GetFloat32(i, vrs.as_ptr(), 1, f32s.as_mut_ptr(), 1), 3);
        assert_eq!(lib.fmi3GetFloat32(i, std::ptr::null(), 0, std::ptr::null_mut(), 0), 0);
        assert_eq!(lib.fmi3EnterEventMode(i), 3);
        assert!(lib
            .fmi3InstantiateModelExchange(
                c"m".as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
                false,
                false,
                std::ptr::null_mut(),
                None
            )
            .is_null());
        let mut n = 0usize;
        assert_eq!(lib.fmi3GetNumberOfVariableDependencies(i, vr3("vCmd"), &mut n), 0);
        // The sensors it reads at a sample: the encoders, the gyro, the marker reader, the beacon receiver and the
        // measuring wheels, by their FMI 3 references.
        let mut sensors: Vec<u32> = INFO
            .variables
            .iter()
            .filter(|v| v.causality == agv_fmi::variable::Causality::Input)
            .map(|v| vr3(v.name))
            .collect();
        assert_eq!(n, sensors.len());
        assert_eq!(n, 21);
        let (mut element, mut independents, mut elements) = (vec![9usize; n], vec![0u32; n], vec![9usize; n]);
        let mut kinds = vec![9; n];
        let (a, b, c, d) = (element.as_mut_ptr(), independents.as_mut_ptr(), elements.as_mut_ptr(), kinds.as_mut_ptr());
        assert_eq!(lib.fmi3GetVariableDependencies(i, vr3("vCmd"), a, b, c, d, n), 0);
        sensors.sort_unstable();
        independents.sort_unstable();
        assert_eq!(independents, sensors, "vCmd depends on every sensor input, by their FMI 3 references");
        assert_eq!(lib.fmi3GetNumberOfVariableDependencies(i, vr3("refX"), &mut n), 0);
        assert_eq!(n, 0);
        assert_eq!(lib.fmi3GetNumberOfVariableDependencies(i, 1, &mut n), 3, "time is not an output");
        lib.fmi3FreeInstance(i);
        lib.fmi3FreeInstance(std::ptr::null_mut());
    }
}

/// A raw instance pointer that may cross threads: the FMU keeps no global state, so that is allowed.
struct SendPtr(fmi2Component);
unsafe impl Send for SendPtr {}

#[test]
fn instances_are_independent_across_threads() {
    let f = std::sync::Arc::new(Fmu2::load());
    // Created on this thread with different reference speeds.
    let speeds = [0.03, 0.05, 0.08];
    let instances: Vec<SendPtr> = speeds
        .iter()
        .map(|&speed| {
            let c = f.instantiate("thread");
            unsafe {
                f.lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
                assert_eq!(f.lib.fmi2SetReal(c, &INFO.vr("referenceSpeed").unwrap(), 1, &speed), fmi2Status_fmi2OK);
                f.lib.fmi2EnterInitializationMode(c);
                assert_eq!(f.lib.fmi2ExitInitializationMode(c), fmi2Status_fmi2OK);
            }
            SendPtr(c)
        })
        .collect();
    // Stepped on other threads, all at once.
    let ref_x = INFO.vr("refX").unwrap();
    let handles: Vec<_> = instances
        .into_iter()
        .map(|p| {
            let f = f.clone();
            std::thread::spawn(move || {
                let p = p;
                let c = p.0;
                for k in 0..100 {
                    let counts = [3 * k, 3 * k + k / 7];
                    unsafe {
                        f.lib.fmi2SetInteger(
                            c,
                            [INFO.vr("encoderLeft").unwrap(), INFO.vr("encoderRight").unwrap()].as_ptr(),
                            2,
                            counts.as_ptr(),
                        );
                        assert_eq!(f.lib.fmi2DoStep(c, k as f64 * 0.1, 0.1, 1), fmi2Status_fmi2OK);
                    }
                }
                let mut x = 0.0;
                unsafe { f.lib.fmi2GetReal(c, &ref_x, 1, &mut x) };
                (p, x)
            })
        })
        .collect();
    let results: Vec<(SendPtr, f64)> = handles.into_iter().map(|h| h.join().unwrap()).collect();
    // Each reference moved at its own speed: refX at t = 10 s is the library's, to the bit.
    for ((_, x), speed) in results.iter().zip(speeds) {
        let params = agv_controller::ControllerParams { reference_speed: speed, ..Default::default() };
        let expected = params.trajectory().unwrap().at(10.0).pose.x;
        assert_eq!(*x, expected, "refX for speed {speed}");
    }
    assert!(results[0].1 < results[1].1 && results[1].1 < results[2].1);
    // Freed on yet another thread.
    let f2 = f.clone();
    let pointers: Vec<SendPtr> = results.into_iter().map(|(p, _)| p).collect();
    std::thread::spawn(move || {
        let pointers = pointers;
        for p in pointers {
            unsafe { f2.lib.fmi2FreeInstance(p.0) };
        }
    })
    .join()
    .unwrap();
}
