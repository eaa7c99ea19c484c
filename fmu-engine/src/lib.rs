//! The fmu engine of `agv matrix --engine fmu`, a plug-in [`agv_matrix::Engine`]: each case runs through a
//! controller FMU and the plant FMU, loaded with the `fmi` crate (FMI 2 or 3), in `agv_sim`'s closed loop, the
//! same as the native engine's. The `agv` program has it with its cargo feature `fmu-engine` (the `fmi`
//! crate's bindings need libclang to build).

pub mod engine;
pub mod error;
pub mod parameters;
pub mod slave;
mod wrappers;

pub use engine::{FmuEngine, FmuEngineOptions};
pub use error::FmuError;
