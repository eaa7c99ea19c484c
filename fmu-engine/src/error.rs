//! What goes wrong in the fmu engine.

use std::path::PathBuf;

/// An FMU that cannot be loaded, instantiated or called, or a `[controller_fmu]` value it cannot take.
#[derive(Debug, thiserror::Error)]
pub enum FmuError {
    /// A file that cannot be read or unpacked: the FMU, its archive, its model description.
    #[error("{}: {source}", path.display())]
    File {
        /// The file.
        path: PathBuf,
        /// What failed.
        source: Box<dyn std::error::Error + Send + Sync>,
    },
    /// An FMU that is not where the engine looks.
    #[error("{} does not exist: build the FMUs with `cargo xtask fmu`, or point --fmu-dir at them", .0.display())]
    Missing(PathBuf),
    /// An FMI version that is neither 2 nor 3 (`what`: the option or field that gave it).
    #[error("{what} {version}: 2 or 3")]
    Version {
        /// Where the version came from.
        what: &'static str,
        /// The version given.
        version: u8,
    },
    /// The fmi crate could not instantiate the FMU.
    #[error("instantiating {name}: {source}")]
    Instantiate {
        /// The instance's name.
        name: String,
        /// What the fmi crate said.
        source: fmi::Error,
    },
    /// An FMI call that failed, with the status or error the fmi crate gave.
    #[error("{call} failed: {status}")]
    Call {
        /// The call, as the standard names it (with the time for a step: `doStep at t = 1.2`).
        call: String,
        /// The fmi crate's answer.
        status: String,
    },
    /// A variable the loop needs or a parameter the engine sets that the FMU lacks or types otherwise.
    #[error("{model}: {reason}")]
    Variable {
        /// The FMU (its model name or path).
        model: String,
        /// What is wrong.
        reason: String,
    },
    /// A `[controller_fmu]` value that the controller FMU cannot take, or the table used where it does not
    /// apply.
    #[error("[controller_fmu] {0}")]
    ControllerTable(String),
}
