//! Panics inside FMI calls, caught and told through the importer's logger: a hook keeps the message and place
//! of a panic on the calling thread instead of printing it to the importer's stderr.

use std::cell::{Cell, RefCell};
use std::panic::{catch_unwind, AssertUnwindSafe};

thread_local! {
    /// True while this thread runs an FMI call: its panics are captured, not printed.
    static CAPTURING: Cell<bool> = const { Cell::new(false) };
    /// The message and place of the last captured panic.
    static CAPTURED: RefCell<Option<String>> = const { RefCell::new(None) };
}

/// Installs, once, a panic hook that keeps the message of a panic inside an FMI call for the importer's logger
/// instead of writing it to the importer's stderr. Panics elsewhere go to the hook there was before. The hook
/// is this library's own: a cdylib carries its own standard library.
pub fn install_panic_capture() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if CAPTURING.with(Cell::get) {
                let place = info.location().map(|l| format!(" at {}:{}", l.file(), l.line())).unwrap_or_default();
                CAPTURED.with(|c| *c.borrow_mut() = Some(format!("{}{place}", panic_message(info.payload()))));
            } else {
                previous(info);
            }
        }));
    });
}

/// A panic caught inside an FMI call: its message and place, for the importer's log.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{message}")]
pub struct Panic {
    /// What the panic said, and where (`file:line`) when the hook saw it.
    pub message: String,
}

/// Runs `f` with this thread's panics captured; a panic comes back as the error.
pub fn capturing<R>(f: impl FnOnce() -> R) -> Result<R, Panic> {
    CAPTURING.with(|c| c.set(true));
    let result = catch_unwind(AssertUnwindSafe(f));
    CAPTURING.with(|c| c.set(false));
    result.map_err(|payload| Panic {
        message: CAPTURED.with(|c| c.borrow_mut().take()).unwrap_or_else(|| panic_message(payload.as_ref())),
    })
}

/// The text of a panic payload.
fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_panic_comes_back_as_its_message_and_place() {
        install_panic_capture();
        let caught = capturing(|| -> u32 { panic!("the spline's {} is NaN", "length") });
        let message = caught.unwrap_err().message;
        assert!(message.starts_with("the spline's length is NaN at "), "{message}");
        assert!(message.contains("capture.rs:"), "{message}");
        assert_eq!(capturing(|| 7), Ok(7));
    }
}
