//! AgvController as an FMU's shared library: the Lyapunov trajectory-tracking controller. The C ABI is agv-fmu's one, compiled here for this model
//! (`fmu/abi`, the only code with `extern "C"`); `cargo xtask fmu` packages this library with the model
//! description that agv-fmu writes from the same table.

/// The model this library exports.
type Exported = agv_fmu::models::controller::ControllerModel;

#[path = "../../../abi/mod.rs"]
mod abi;
