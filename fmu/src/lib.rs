//! The AGV's FMUs as a whole: the list of exported models, the closed loop's SSP package and the program that
//! writes their model descriptions, documentation and variable tables (`agv-fmu-files`).
//!
//! The layers: agv-fmi is the generic FMI export layer and knows no model; each model's table and FMI model is
//! a crate of its own (`fmu/models/controller`, `plant`, `system`), so that the plant's library carries no
//! controller code; each model's shared library is a one-line crate (`fmu/export/*`, `agv_fmi::export_fmu!`).

pub mod models;
pub mod osp;
pub mod ssp;
