//! The fmu engine of `agv matrix --engine fmu`: each case runs through a controller FMU and the plant FMU,
//! loaded with the `fmi` crate (FMI 2 or 3), in the same closed loop as the native engine. Built only with the
//! cargo feature `fmu-engine` (the `fmi` crate's bindings need libclang to build).

pub mod engine;
pub mod parameters;
pub mod slave;
mod wrappers;

pub use engine::{FmuEngine, FmuEngineOptions};
