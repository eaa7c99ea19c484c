//! Encoder counts, as the plant's encoders send them and the odometry reads them.

use crate::marker::{BeaconReading, MarkerReading};
use crate::wheels::Wheels;

/// Cumulative encoder counts of both wheels (counts; may wrap around i32).
pub type EncoderCounts = Wheels<i32>;

/// What the controller reads from the plant's sensors at a sample.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Measurements {
    /// Cumulative encoder counts of both wheels.
    pub encoders: EncoderCounts,
    /// The gyro's running sum of output words (LSB; may wrap around i32), as the plant's gyro sends it.
    pub gyro: i32,
    /// The floor-marker reader's latest reading (none, count 0, without a reader).
    #[serde(default)]
    pub marker: MarkerReading,
    /// The beacon receiver's latest ranges (none, count 0, without a receiver).
    #[serde(default)]
    pub beacons: BeaconReading,
    /// The passive measuring wheels' cumulative counts (zero without them).
    #[serde(default)]
    pub measuring: EncoderCounts,
}

impl From<EncoderCounts> for Measurements {
    /// The encoders' counts with a gyro that reads nothing: what a controller without a gyro sees.
    fn from(encoders: EncoderCounts) -> Self {
        Measurements { encoders, gyro: 0, ..Default::default() }
    }
}
