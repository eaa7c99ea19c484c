//! Plants for the AGV controller. Units are SI: m, s, rad.
//!
//! - [`ideal`]: the paper's robot: wheels turn exactly as commanded, no slip, encoders quantise the true angles.

pub mod encoder;
pub mod ideal;

pub use ideal::{IdealPlant, IdealPlantParams};

use agv_controller::kinematics::WheelSpeeds;
use agv_controller::odometry::EncoderCounts;
use agv_controller::Pose;

/// What the closed loop needs of a plant: drive with held wheel-speed setpoints, read the encoders and the truth.
pub trait Plant {
    /// Advances by `dt` (s) with the wheel-speed setpoints `setpoints` (rad/s) held.
    fn step(&mut self, dt: f64, setpoints: WheelSpeeds);
    /// Cumulative encoder counts, as the controller reads them.
    fn encoder_counts(&self) -> EncoderCounts;
    /// The true pose of the centre C (ground truth).
    fn pose(&self) -> Pose;
}

impl Plant for IdealPlant {
    fn step(&mut self, dt: f64, setpoints: WheelSpeeds) {
        IdealPlant::step(self, dt, setpoints)
    }
    fn encoder_counts(&self) -> EncoderCounts {
        IdealPlant::encoder_counts(self)
    }
    fn pose(&self) -> Pose {
        IdealPlant::pose(self)
    }
}
