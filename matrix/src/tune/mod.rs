//! `agv tune`: the controller's gains searched over a matrix with CMA-ES (Hansen's covariance matrix adaptation,
//! the `cmaes` crate), seeded, each evaluation a run of the matrix's cases through the ledger.

pub mod search;
pub mod spec;

pub use search::{tune, Evaluation, TuneReport};
pub use spec::{Bound, Objective, TuneSpec};
