//! What goes wrong in a matrix, by kind: the caller tells a refused spec or input (the user's to fix: the CLI
//! answers exit code 2) from a ledger that cannot be read or written and a run that fails (exit code 1).

use std::path::PathBuf;

/// A spec, or a case made from it, that is refused: an unknown key, a wrong type, a NaN, a design too large.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SpecError {
    /// Not TOML, or not of the spec's shape: a syntax error, an unknown key, a wrong type.
    #[error("{0}")]
    Toml(#[from] toml::de::Error),
    /// A part of the spec that could not be written back as TOML, to be read as a spec of its own.
    #[error("{0}")]
    TomlWrite(#[from] toml::ser::Error),
    /// A field of the spec refused: `field` names it as the spec does (``axis `controller.k1` ``, `replicates`,
    /// `[tune] budget`), `reason` says what is wrong with it.
    #[error("{field}: {reason}")]
    Field {
        /// The field, as the spec names it.
        field: String,
        /// What is wrong with it.
        reason: String,
    },
    /// A scenario key of the spec (on an axis, in `[base]`, of the boundary) that is not a scenario's.
    #[error("{field}: {source}")]
    Key {
        /// Where the key is, as the spec names it.
        field: String,
        /// What is wrong with the key or the scenario it makes.
        source: KeyError,
    },
    /// A part of a larger spec refused (`[holdout]`, `case c3`), and why.
    #[error("{part}: {source}")]
    Part {
        /// The part, as the spec names it.
        part: String,
        /// Why it is refused.
        source: Box<SpecError>,
    },
}

impl SpecError {
    /// The refusal of `field` for `reason`.
    pub fn field(field: impl Into<String>, reason: impl Into<String>) -> Self {
        SpecError::Field { field: field.into(), reason: reason.into() }
    }

    /// This refusal as one of the part `part` of a larger spec.
    pub fn in_part(self, part: impl Into<String>) -> Self {
        SpecError::Part { part: part.into(), source: Box::new(self) }
    }
}

/// A dotted scenario key (`physics_plant.tire.mu_adhesion`) that cannot be set, or a table that is not a
/// scenario.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum KeyError {
    /// An empty part: `a..b`, `.a`.
    #[error("`{0}` is not a dotted key")]
    NotDotted(String),
    /// A part of the key's path is a value, not a table.
    #[error("`{0}` is a value, not a table")]
    ValueNotTable(String),
    /// The table is not a scenario (an unknown key, a wrong type), as the scenario's schema says.
    #[error("{}", .0.message())]
    Scenario(toml::de::Error),
}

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
    /// Other input was refused: `subject` names it (a case line, a result line, a folder of another spec, an
    /// option), `reason` says why.
    #[error("{subject}: {reason}")]
    Input {
        /// What was refused.
        subject: String,
        /// Why.
        reason: String,
    },
    /// A scenario key that the tuner or a plan line could not set.
    #[error(transparent)]
    Key(#[from] KeyError),
    /// The ledger could not be read or written.
    #[error(transparent)]
    Ledger(#[from] LedgerError),
    /// A file, folder or stream that could not be read or written, or a report file that could not be made:
    /// `what` names it.
    #[error("{what}: {source}")]
    Io {
        /// The file, folder or stream.
        what: String,
        /// What failed: the file system, the CSV or JSON writer, the plot.
        source: Box<dyn std::error::Error + Send + Sync>,
    },
    /// The worker threads could not be started.
    #[error("cannot start the worker threads: {0}")]
    Threads(#[from] rayon::ThreadPoolBuildError),
    /// A finished matrix's ledger lacks a case it must hold.
    #[error("case {0} is not in the ledger")]
    MissingCase(String),
    /// A report lacks a column that `agv matrix verify` compares.
    #[error("the report has no column {0}")]
    MissingColumn(String),
    /// The boundary search needs a case that has not run: the search asks for it and resumes (never shown).
    #[error("the boundary search waits for a case")]
    Waiting,
}

impl MatrixError {
    /// True when the user's input was refused (spec, case or result lines, options), as against a failure.
    pub fn is_input(&self) -> bool {
        matches!(self, MatrixError::Spec(_) | MatrixError::Key(_) | MatrixError::Input { .. })
    }

    /// The refusal of `subject` for `reason`.
    pub fn input(subject: impl std::fmt::Display, reason: impl Into<String>) -> Self {
        MatrixError::Input { subject: subject.to_string(), reason: reason.into() }
    }

    /// Turns an error of reading or writing `what` (a path, a stream) into a matrix error.
    pub fn io<E: Into<Box<dyn std::error::Error + Send + Sync>>>(
        what: impl std::fmt::Display,
    ) -> impl FnOnce(E) -> Self {
        move |source| MatrixError::Io { what: what.to_string(), source: source.into() }
    }
}
