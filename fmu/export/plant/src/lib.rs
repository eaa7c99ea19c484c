//! AgvPlant as an FMU's shared library: the rapier2d physics AGV. The C ABI is agv-fmu's one, compiled here for this model
//! (`fmu/abi`, the only code with `extern "C"`); `cargo xtask fmu` packages this library with the model
//! description that agv-fmu writes from the same table.

/// The model this library exports.
type Exported = agv_fmu::models::plant::PlantModel;

#[path = "../../../abi/mod.rs"]
mod abi;
