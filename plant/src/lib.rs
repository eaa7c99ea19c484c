//! Plants for the AGV controller. Units are SI: m, s, rad.
//!
//! - [`ideal`]: the paper's robot: wheels turn exactly as commanded, no slip, encoders quantise the true angles.
//! - [`physics`]: a rapier2d robot with tire slip, castor, motors, gearboxes, speed loops and encoders.

pub mod allan;
pub mod beacon_receiver;
pub mod encoder;
pub mod gyro;
pub mod ideal;
pub mod marker_reader;
pub mod physics;

pub use ideal::{IdealPlant, IdealPlantParams};
pub use physics::params::PhysicsParams;
pub use physics::PhysicsPlant;

use agv_core::counts::{EncoderCounts, Measurements};
use agv_core::kinematics::WheelSpeeds;
use agv_core::marker::{BeaconReading, MarkerReading};
use agv_core::Pose;

/// What the closed loop needs of a plant: drive with held wheel-speed setpoints, read the encoders and the truth.
pub trait Plant {
    /// Advances by `dt` (s) with the wheel-speed setpoints `setpoints` (rad/s) held.
    fn step(&mut self, dt: f64, setpoints: WheelSpeeds);
    /// Cumulative encoder counts, as the controller reads them.
    fn encoder_counts(&self) -> EncoderCounts;
    /// The gyro's running sum of output words (LSB), as the controller reads it (see [`gyro`]).
    fn gyro_counts(&self) -> i32;
    /// The true pose of the centre C (ground truth).
    fn pose(&self) -> Pose;
    /// The physics plant's detailed ground truth (slip, currents, castor); `None` for the ideal plant.
    fn ground_truth(&self) -> Option<physics::GroundTruth> {
        None
    }
    /// The floor-marker reader's latest reading; none (count 0) for a plant without a reader.
    fn marker_reading(&self) -> MarkerReading {
        MarkerReading::default()
    }
    /// The beacon receiver's latest ranges; none (count 0) for a plant without a receiver.
    fn beacon_reading(&self) -> BeaconReading {
        BeaconReading::default()
    }
    /// The measuring wheels' cumulative counts; zero for a plant without them.
    fn measuring_counts(&self) -> EncoderCounts {
        EncoderCounts::default()
    }
    /// Every sensor reading the controller takes, now.
    fn measurements(&self) -> Measurements {
        Measurements {
            encoders: self.encoder_counts(),
            gyro: self.gyro_counts(),
            marker: self.marker_reading(),
            beacons: self.beacon_reading(),
            measuring: self.measuring_counts(),
        }
    }
}

impl Plant for IdealPlant {
    fn step(&mut self, dt: f64, setpoints: WheelSpeeds) {
        IdealPlant::step(self, dt, setpoints)
    }
    fn encoder_counts(&self) -> EncoderCounts {
        IdealPlant::encoder_counts(self)
    }
    fn gyro_counts(&self) -> i32 {
        self.gyro().counts()
    }
    fn pose(&self) -> Pose {
        IdealPlant::pose(self)
    }
}
