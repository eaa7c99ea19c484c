//! What goes wrong in a matrix, by kind: the caller tells a refused spec or input (the user's to fix: the CLI
//! answers exit code 2) from a ledger that cannot be read or written and a run that fails (exit code 1).

use std::path::PathBuf;

/// A spec, or a case made from it, that is refused: an unknown key, a wrong type, a NaN, a design too large.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct SpecError(pub String);

/// The ledger file cannot be read, cut or written.
#[derive(Debug, thiserror::Error)]
#[error("{}: {source}", path.display())]
pub struct LedgerError {
    /// The ledger file.
    pub path: PathBuf,
    /// What the file system said.
    pub source: std::io::Error,
}

impl LedgerError {
    /// The error of `source` on `path`.
    pub fn at(path: &std::path::Path) -> impl FnOnce(std::io::Error) -> LedgerError + '_ {
        move |source| LedgerError { path: path.to_path_buf(), source }
    }
}

/// Why a matrix step did not finish.
#[derive(Debug, thiserror::Error)]
pub enum MatrixError {
    /// The spec was refused.
    #[error(transparent)]
    Spec(#[from] SpecError),
    /// Other input was refused: a case line, a result line, a folder of another spec, an option.
    #[error("{0}")]
    Input(String),
    /// The ledger could not be read or written.
    #[error(transparent)]
    Ledger(#[from] LedgerError),
    /// Running or writing the report failed.
    #[error("{0}")]
    Run(String),
}

impl MatrixError {
    /// True when the user's input was refused (spec, case or result lines, options), as against a failure.
    pub fn is_input(&self) -> bool {
        matches!(self, MatrixError::Spec(_) | MatrixError::Input(_))
    }
}
