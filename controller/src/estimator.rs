//! Which estimator turns the sensors into the pose estimate, and the state they share.
//!
//! - `encoders`: the paper's odometry (eq. 11-13 with `odometry_method`).
//! - `gyrodometry`: Borenstein and Feng, "Gyrodometry: a new method for combining data from gyros and odometry
//!   in mobile robots", ICRA 1996: the encoders' heading increment, replaced by the gyro's over a sample in which
//!   the two differ by more than a threshold (a bump or slip that the encoders cannot see).
//! - `ekf`: an extended Kalman filter over the pose, the gyro's bias and scale error and the counts'
//!   quantisation, see [`crate::ekf`].
//!
//! The gyro's estimators start with the robot standing for `standstill_time` (s), as a real AGV does at power-up,
//! to measure the gyro's bias as the mean rate it reads while still.

use crate::ekf::fix::{FixOutcome, RangeOutcome};
use crate::{ekf::FilterState, ekf::Innovation};
use serde::{Deserialize, Serialize};

/// The estimator of the pose.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Estimator {
    /// Encoder odometry alone (eq. 11-13): the paper's. The default.
    #[default]
    Encoders,
    /// Borenstein and Feng's gyrodometry.
    Gyrodometry,
    /// The extended Kalman filter of [`crate::ekf`].
    Ekf,
}

impl Estimator {
    /// Integer code of the FMU parameter `estimator`: 0 encoders, 1 gyrodometry, 2 EKF.
    pub fn code(self) -> i32 {
        match self {
            Estimator::Encoders => 0,
            Estimator::Gyrodometry => 1,
            Estimator::Ekf => 2,
        }
    }

    /// The estimator of an integer code, if it is one.
    pub fn from_code(code: i32) -> Option<Self> {
        [Estimator::Encoders, Estimator::Gyrodometry, Estimator::Ekf].into_iter().find(|e| e.code() == code)
    }

    /// True when it reads the gyro (and so stands still first for the bias).
    pub fn uses_gyro(self) -> bool {
        self != Estimator::Encoders
    }
}

/// Which encoders the odometry reads.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OdometrySource {
    /// The drive wheels' encoders, on the motor shafts: the paper's. The default.
    #[default]
    Drive,
    /// The passive measuring wheels' encoders, which the drive wheels' slip does not reach.
    Measuring,
}

impl OdometrySource {
    /// Integer code of the FMU parameter `odometrySource`: 0 drive, 1 measuring.
    pub fn code(self) -> i32 {
        match self {
            OdometrySource::Drive => 0,
            OdometrySource::Measuring => 1,
        }
    }

    /// The source of an integer code, if it is one.
    pub fn from_code(code: i32) -> Option<Self> {
        [OdometrySource::Drive, OdometrySource::Measuring].into_iter().find(|s| s.code() == code)
    }
}

/// What the gyro estimators keep between samples.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct GyroTrack {
    /// The gyro's running sum at the last sample (LSB); none before the first.
    pub last: Option<i32>,
    /// The gyro's running sum when the standstill began (LSB).
    pub standstill_start: Option<i32>,
    /// The gyro's bias (rad/s) both estimators hold, and the EKF's scale error, quantisation and covariance
    /// (zero for gyrodometry).
    pub filter: FilterState,
    /// The EKF's last gyro innovation; zero for the other estimators and before the path.
    #[serde(default)]
    pub innovation: Innovation,
    /// The marker reader's count at the last reading taken (fused or rejected): a new count is a new reading.
    #[serde(default)]
    pub marker_count: u32,
    /// What became of this sample's marker fix (the EKF's).
    #[serde(default)]
    pub fix: FixOutcome,
    /// Marker fixes rejected in a row since the last one fused.
    #[serde(default)]
    pub rejected_in_a_row: u32,
    /// The beacon receiver's count at the last epoch taken.
    #[serde(default)]
    pub beacon_count: u32,
    /// What became of this sample's beacon ranges (the EKF's).
    #[serde(default)]
    pub ranges: RangeOutcome,
}

impl GyroTrack {
    /// The angle (rad) the gyro reports since the last sample for the running sum `sum`, at `lsb_per_dps`
    /// (LSB per deg/s) and `output_rate` (Hz): zero at the first sample. Wrapping differences, as for the
    /// encoders.
    pub fn turned(&mut self, sum: i32, lsb_per_dps: f64, output_rate: f64) -> f64 {
        let turned = self.last.map_or(0.0, |last| f64::from(sum.wrapping_sub(last)) / (lsb_per_dps * output_rate));
        self.last = Some(sum);
        turned.to_radians()
    }
}
