//! Ground truth: what a test rig would measure, and the controller cannot.

use super::drive::DriveState;
use super::params::Drive;
use agv_core::counts::EncoderCounts;
use agv_core::wheels::Wheels;
use agv_core::Pose;
use serde::{Deserialize, Serialize};

/// One drive wheel's truth.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct WheelTruth {
    /// Wheel speed (rad/s).
    pub speed: f64,
    /// Longitudinal slip velocity v_x - r w (m/s): negative when spinning, positive when skidding.
    pub slip_velocity: f64,
    /// Longitudinal slip ratio (v_x - r w) / max(|v_x|, |r w|) (0 when both are below 1 mm/s).
    pub slip_ratio: f64,
    /// Lateral slip angle atan(v_y / |v_x|) (rad).
    pub slip_angle: f64,
    /// Longitudinal tire force on the chassis (N).
    pub force_longitudinal: f64,
    /// Lateral tire force on the chassis (N).
    pub force_lateral: f64,
    /// Armature current (A).
    pub current: f64,
    /// Armature voltage (V).
    pub voltage: f64,
    /// Motor shaft angle (rad).
    pub motor_angle: f64,
}

impl WheelTruth {
    /// The truth of a wheel from its contact velocity (vx, vy) in the body frame and its drive.
    pub fn new(vx: f64, vy: f64, radius: f64, drive: &DriveState, params: &Drive, fx: f64, fy: f64) -> Self {
        let rolling = radius * drive.wheel_speed;
        let slip = vx - rolling;
        let scale = vx.abs().max(rolling.abs());
        WheelTruth {
            speed: drive.wheel_speed,
            slip_velocity: slip,
            slip_ratio: if scale > 1e-3 { slip / scale } else { 0.0 },
            slip_angle: vy.atan2(vx.abs()),
            force_longitudinal: fx,
            force_lateral: fy,
            current: drive.current,
            voltage: drive.voltage,
            motor_angle: drive.motor_angle(params),
        }
    }
}

/// Everything measurable about the plant at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct GroundTruth {
    /// Pose of the axle centre C; heading unwrapped.
    pub pose: Pose,
    /// Velocity of the chassis origin along its heading (m/s).
    pub forward_speed: f64,
    /// Velocity of the chassis origin across its heading (m/s): the no-slip constraint of eq. 1 says 0.
    pub lateral_speed: f64,
    /// Yaw rate (rad/s).
    pub turn_rate: f64,
    /// The drive wheels.
    pub wheels: Wheels<WheelTruth>,
    /// Castor swivel angle relative to the chassis, wrapped (rad); 0 when trailing straight.
    pub castor_angle: f64,
    /// Lateral force at the castor contact (N).
    pub castor_lateral_force: f64,
    /// Cumulative encoder counts.
    pub encoders: EncoderCounts,
    /// The gyro's running sum of output words (LSB, see [`crate::gyro`]); the true yaw rate is `turn_rate`.
    pub gyro: i32,
    /// The measuring wheels' cumulative encoder counts (zero without them).
    #[serde(default)]
    pub measuring: EncoderCounts,
    /// The marker reader's "code valid" bit: its latest reading is of the marker in its window now (false
    /// without a reader; see [`crate::marker_reader::MarkerReader::valid`]).
    #[serde(default)]
    pub marker_valid: bool,
}
