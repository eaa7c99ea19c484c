//! AgvSystem as an FMU's shared library: the closed loop of controller and physics plant.
//! The C symbols are agv-fmi's, exported for this model by its macro; `cargo xtask fmu` packages this library
//! with the model description that agv-fmu writes from the same table.

agv_fmi::export_fmu!(agv_fmu_system_model::SystemModel);
