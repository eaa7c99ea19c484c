//! The slip-robustness matrix as a library: spec and design -> cases -> runner (rayon, over an [`Engine`]:
//! native here, the FMUs through `agv-fmu-engine`) -> ledger (append-only JSON lines) -> report (CSV, JSON,
//! Markdown, heatmaps), with a boundary search between runner and report. [`steps`] cuts it into plan, run and
//! report for any scheduler to drive.

pub mod boundary;
pub mod case;
pub mod criteria;
pub mod design;
pub mod distribution_change;
pub mod driver;
pub mod engine;
pub mod error;
pub mod keys;
pub mod ledger;
pub mod median_change;
pub mod planning;
pub mod progress;
pub mod remote;
pub mod replicate;
pub mod report;
pub mod runner;
pub mod spec;
pub mod steps;
pub mod verify;

pub use driver::{run_matrix, Options};
pub use engine::{Engine, NativeEngine};
pub use error::MatrixError;
pub use error::{KeyError, LedgerError, SpecError};
pub use planning::plan;
pub use spec::Spec;
