//! Dead-reckoning odometry from cumulative encoder counts (eq. 11-13).

use crate::angle::sinc;
use crate::kinematics::{DriveGeometry, WheelSpeeds};
use crate::pose::Pose;
use crate::wheels::Wheels;
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// How the pose is advanced over one sample from the travelled arc ds and turned angle dtheta.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OdometryMethod {
    /// Eq. 13: x += ds cos(theta_prev). Errs by about ds dtheta / 2 per step, sideways.
    #[default]
    Euler,
    /// x += ds cos(theta_prev + dtheta / 2). Errs by about ds dtheta^2 / 24 per step.
    Midpoint,
    /// The circular arc through both poses: exact when both wheels turn at constant speed over the step.
    ExactArc,
}

impl OdometryMethod {
    /// Integer code used by the FMU parameter `odometryMethod`: 0 Euler, 1 midpoint, 2 exact arc.
    pub fn code(self) -> i32 {
        match self {
            OdometryMethod::Euler => 0,
            OdometryMethod::Midpoint => 1,
            OdometryMethod::ExactArc => 2,
        }
    }

    /// The method of an integer code, if it is one.
    pub fn from_code(code: i32) -> Option<Self> {
        match code {
            0 => Some(OdometryMethod::Euler),
            1 => Some(OdometryMethod::Midpoint),
            2 => Some(OdometryMethod::ExactArc),
            _ => None,
        }
    }
}

/// Advances `pose` by the arc length `ds` (m) and heading change `dtheta` (rad) with `method`.
pub fn advance(pose: Pose, ds: f64, dtheta: f64, method: OdometryMethod) -> Pose {
    let (chord, direction) = match method {
        OdometryMethod::Euler => (ds, pose.theta),
        OdometryMethod::Midpoint => (ds, pose.theta + 0.5 * dtheta),
        // The chord of an arc of length ds turning by dtheta is ds sinc(dtheta / 2), at the mid heading.
        OdometryMethod::ExactArc => (ds * sinc(0.5 * dtheta), pose.theta + 0.5 * dtheta),
    };
    let (s, c) = direction.sin_cos();
    Pose::new(pose.x + chord * c, pose.y + chord * s, pose.theta + dtheta)
}

/// Cumulative encoder counts of both wheels (counts; may wrap around i32).
pub type EncoderCounts = Wheels<i32>;

/// The pose estimate and what it needs to advance: the last counts seen.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Odometry {
    /// Current pose estimate; theta is not wrapped, so it stays continuous.
    pub pose: Pose,
    last: Option<EncoderCounts>,
}

impl Odometry {
    /// Odometry starting at `initial`; the first counts seen are taken as the zero.
    pub fn new(initial: Pose) -> Self {
        Odometry { pose: initial, last: None }
    }

    /// Takes new cumulative counts and advances the estimate. Returns the wheel-angle increments (rad) since the
    /// last counts (zero on the first call). Differences use wrapping arithmetic, so a counter that wraps around
    /// i32 gives the right increment as long as fewer than 2^31 counts pass between two calls.
    pub fn update(
        &mut self,
        counts: EncoderCounts,
        counts_per_rev: u32,
        geometry: &DriveGeometry,
        method: OdometryMethod,
    ) -> WheelSpeeds {
        let increments = match self.last {
            None => WheelSpeeds::default(),
            Some(last) => {
                let per_count = TAU / counts_per_rev as f64;
                WheelSpeeds {
                    right: counts.right.wrapping_sub(last.right) as f64 * per_count,
                    left: counts.left.wrapping_sub(last.left) as f64 * per_count,
                }
            }
        };
        self.last = Some(counts);
        // Eq. 11, 12 with the angle increments in place of speeds: v Ts = ds, w Ts = dtheta.
        let (ds, dtheta) = geometry.body_velocity(increments);
        self.pose = advance(self.pose, ds, dtheta, method);
        increments
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_around_gives_the_true_increment() {
        let g = DriveGeometry { wheel_radius: 0.05, half_track: 0.1 };
        let mut odo = Odometry::new(Pose::default());
        odo.update(EncoderCounts { left: i32::MAX - 5, right: i32::MIN + 5 }, 1000, &g, OdometryMethod::Euler);
        let inc =
            odo.update(EncoderCounts { left: i32::MIN + 4, right: i32::MAX - 4 }, 1000, &g, OdometryMethod::Euler);
        assert!((inc.left - 10.0 * TAU / 1000.0).abs() < 1e-15);
        assert!((inc.right + 10.0 * TAU / 1000.0).abs() < 1e-15);
    }
}
