//! The FMI export layer: one thin, generic layer that owns the C ABI (FMI 2.0 and 3.0 Co-Simulation), the state
//! machine, logging, value-reference dispatch, FMU states and the model descriptions. Models implement
//! [`Model`] with a variable table and know nothing of FMI.
//!
//! The C ABI itself is in `fmu/abi`, compiled into one small library per model (`fmu/export/controller`,
//! `plant`, `system`: each names its model and nothing else), so that every model builds in one workspace
//! build with no feature to choose; `cargo xtask fmu` packages each. This room (agv-fmu and its model
//! libraries) is the only one with `extern "C"` and `unsafe`.

pub mod capture;
pub mod description;
pub mod instance;
pub mod model;
pub mod models;
pub mod naming;
pub mod numbering;
pub mod row;
pub mod ssp;
pub mod variable;
pub mod xml;

pub use instance::{Instance, Status};
pub use model::{Model, ModelInfo};
