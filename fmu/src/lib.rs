//! The FMI export layer: one thin, generic layer that owns the C ABI (FMI 2.0 and 3.0 Co-Simulation), the state
//! machine, logging, value-reference dispatch, FMU states and the model descriptions. Models implement
//! [`Model`] with a variable table and know nothing of FMI.
//!
//! One build of this library exports one model: `--features controller` (AgvController) or `--features plant`
//! (AgvPlant); `cargo xtask fmu` builds each and packages it. This crate is the only one with `extern "C"` and
//! `unsafe`.

pub mod capture;
pub mod description;
pub mod instance;
pub mod model;
pub mod models;
pub mod naming;
pub mod row;
pub mod ssp;
pub mod variable;
pub mod xml;

#[cfg(any(feature = "controller", feature = "plant", feature = "system"))]
mod ffi;

pub use instance::{Instance, Status};
pub use model::{Model, ModelInfo};

#[cfg(any(
    all(feature = "controller", feature = "plant"),
    all(feature = "controller", feature = "system"),
    all(feature = "plant", feature = "system")
))]
compile_error!("build one FMU at a time: enable one of `controller`, `plant`, `system`");

/// The model this build exports.
#[cfg(feature = "controller")]
pub type Exported = models::controller::ControllerModel;

/// The model this build exports.
#[cfg(feature = "plant")]
pub type Exported = models::plant::PlantModel;

/// The model this build exports.
#[cfg(feature = "system")]
pub type Exported = models::system::SystemModel;
