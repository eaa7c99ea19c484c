//! The simulation core: the scenario, the one closed loop and what a run yields. Everything that runs the
//! controller against a plant (`agv simulate`, the matrix's engines, the AgvSystem FMU) runs it through here.
//!
//! - [`scenario`]: the scenario schema (TOML, every field optional) and its validation.
//! - [`closed_loop`]: the steppable loop over [`LoopController`] and [`LoopPlant`] (Gauss-Seidel, Jacobi).
//! - [`markers`]: the floor markers' map and survey.
//! - [`run`]: a run from t = 0 to the stop time, its rows, the divergence checks.
//! - [`metrics`]: the figures of merit of a run, from the ground truth and from the controller's view.
//! - [`summary`]: `agv simulate`'s summary; [`log`]: the trajectory CSV.
//! - [`ensemble`]: the EKF's Monte Carlo consistency over N runs (mean NEES and NIS against their bands).
//! - [`error`]: why a scenario cannot run.
//!
//! Units are SI: m, s, rad, A, V.

pub mod closed_loop;
pub mod compare;
pub mod consistency;
pub mod ensemble;
pub mod error;
pub mod foxglove;
pub mod log;
pub mod markers;
pub mod metrics;
pub mod run;
pub mod sample;
pub mod scenario;
pub mod statistics;
pub mod summary;

pub use closed_loop::{ClosedLoop, LoopController, LoopPlant, StepError};
pub use error::SimError;
pub use metrics::Metrics;
pub use run::{run, run_loop, run_loop_watched, run_watched, Run, Watch};
pub use sample::Sample;
pub use scenario::{Coupling, PlantKind, Scenario};
pub use summary::Summary;
