//! The slip-robustness matrix: spec and design -> cases -> runner (rayon; native or FMU engine) -> ledger (append-only JSON
//! lines) -> report (CSV, JSON, Markdown, heatmaps), with a boundary search between runner and report.

pub mod boundary;
pub mod case;
pub mod criteria;
pub mod design;
pub mod driver;
pub mod engine;
pub mod heatmap;
pub mod keys;
pub mod ledger;
pub mod metrics;
pub mod progress;
pub mod report;
pub mod runner;
pub mod spec;
pub mod steps;

pub use driver::{plan, run_matrix, MatrixError, Options};
pub use spec::Spec;
