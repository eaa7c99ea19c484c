//! The models exported as FMUs, each in its own crate (`fmu/models/*`) with its library (`fmu/export/*`).

use agv_fmi::ModelInfo;

/// Every exported model: the package of its shared library (`fmu/export/...`), and its facts.
pub fn all() -> [(&'static str, &'static ModelInfo); 3] {
    [
        ("agv-fmu-controller", &*agv_fmu_controller_model::INFO),
        ("agv-fmu-plant", &*agv_fmu_plant_model::INFO),
        ("agv-fmu-system", &*agv_fmu_system_model::INFO),
    ]
}
