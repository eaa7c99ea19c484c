//! The models exported as FMUs: a variable table and a [`crate::Model`] impl each.

pub mod controller;
pub mod plant;
pub mod system;

use crate::ModelInfo;

/// Every exported model: the package of its shared library (`fmu/export/...`), and its facts.
pub fn all() -> [(&'static str, &'static ModelInfo); 3] {
    [("agv-fmu-controller", &*controller::INFO), ("agv-fmu-plant", &*plant::INFO), ("agv-fmu-system", &*system::INFO)]
}
