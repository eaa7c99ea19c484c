//! Why a calibration could not be made.

use agv_sim::SimError;

/// Why UMBmark or the calibration stopped: the scenario was refused, or a run of the square did not reach its
/// end (the benchmark needs every run's return position).
#[derive(Debug, thiserror::Error)]
pub enum CalibrateError {
    /// The scenario was refused.
    #[error(transparent)]
    Scenario(#[from] SimError),
    /// A UMBmark run diverged.
    #[error("the UMBmark run on {path} diverged: {why}")]
    Diverged {
        /// The square's direction (`UmbmarkCw`, `UmbmarkCcw`).
        path: String,
        /// Why the run stopped.
        why: String,
    },
    /// The gyro's scale could not be fitted.
    #[error(transparent)]
    GyroScale(#[from] crate::gyro_scale::FitError),
}
