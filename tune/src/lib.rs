//! `agv tune`: the controller's gains (or any scenario keys) searched over a matrix with CMA-ES (Hansen's
//! covariance matrix adaptation, the `cmaes` crate), seeded, each evaluation a run of the matrix's cases through
//! its ledger; and the files a tune writes.

pub mod error;
pub mod files;
pub mod race;
pub mod search;
pub mod spec;
pub mod summary;

pub use error::TuneError;
pub use search::{tune, Evaluation, TuneReport};
pub use spec::{Bound, Objective, TuneSpec};
