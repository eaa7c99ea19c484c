//! The C ABI: FMI 2.0 and FMI 3.0 Co-Simulation entry points, generic over the model, and the macro that
//! exports them for one model as a shared library's C symbols. Every entry point catches panics and checks its
//! pointers; what goes wrong is answered with a status code and a message through the importer's logger.
#![allow(unsafe_code)] // the C calls take raw pointers: this module is the crate's only unsafe code

pub mod call;
mod export;
pub mod fmi2;
pub mod fmi3;
mod handle;
mod state;

/// The FMI headers' types, for the symbols [`crate::export_fmu!`] defines.
pub use fmi_sys;
