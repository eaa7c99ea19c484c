//! What goes wrong in a tune.

use agv_matrix::{MatrixError, SpecError};

/// Why a tune did not finish.
#[derive(Debug, thiserror::Error)]
pub enum TuneError {
    /// The tune spec, or the tuned scenario made from it, was refused.
    #[error(transparent)]
    Spec(#[from] SpecError),
    /// An evaluation's matrix failed: its ledger, a run, a file.
    #[error(transparent)]
    Matrix(#[from] MatrixError),
    /// The optimiser refused its settings (a population it cannot use).
    #[error("[tune]: {0:?}")]
    Optimiser(cmaes::options::InvalidOptionsError),
}

impl TuneError {
    /// True when the user's input was refused (the spec, its options), as against a failure to run or write.
    pub fn is_input(&self) -> bool {
        match self {
            TuneError::Spec(_) | TuneError::Optimiser(_) => true,
            TuneError::Matrix(e) => e.is_input(),
        }
    }
}
