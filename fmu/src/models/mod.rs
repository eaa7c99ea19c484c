//! The models exported as FMUs: a variable table and a [`crate::Model`] impl each.

pub mod controller;
pub mod plant;
pub mod system;

use crate::ModelInfo;

/// Every exported model: the Cargo feature of this crate that selects it for the C ABI, and its facts.
pub fn all() -> [(&'static str, &'static ModelInfo); 3] {
    [("controller", &*controller::INFO), ("plant", &*plant::INFO), ("system", &*system::INFO)]
}
