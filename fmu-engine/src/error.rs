//! What goes wrong in the fmu engine.

/// An FMU that cannot be loaded, instantiated or called, or a `[controller_fmu]` value it cannot take, with
/// what the FMU or the `fmi` crate said.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct FmuError(pub String);

impl From<String> for FmuError {
    fn from(message: String) -> Self {
        FmuError(message)
    }
}

impl From<&str> for FmuError {
    fn from(message: &str) -> Self {
        FmuError(message.to_string())
    }
}
