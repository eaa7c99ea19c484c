//! What can go wrong before a run starts.

use agv_core::ParamError;

/// Why a scenario could not be run: its text is not a scenario, or a parameter is refused. Both are the user's
/// input (the CLI answers exit code 2); a run that starts and then diverges is not an error but a [`crate::Run`]
/// with `diverged` set.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SimError {
    /// The scenario text is not a scenario: TOML syntax, an unknown key, a wrong type.
    #[error("{0}")]
    Scenario(#[from] toml::de::Error),
    /// A parameter was refused, by its scenario key.
    #[error(transparent)]
    Param(#[from] ParamError),
}
