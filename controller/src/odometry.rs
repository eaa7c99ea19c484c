//! Dead-reckoning odometry from cumulative encoder counts (eq. 11-13).

use agv_core::kinematics::DriveGeometry;
use agv_core::kinematics::WheelSpeeds;
use agv_core::pose::Pose;
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

use agv_core::counts::EncoderCounts;
use agv_core::dead_reckoning::{advance, OdometryMethod};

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
        let increments = self.increments(counts, counts_per_rev);
        // Eq. 11, 12 with the angle increments in place of speeds: v Ts = ds, w Ts = dtheta.
        let (ds, dtheta) = geometry.body_velocity(increments);
        self.pose = advance(self.pose, ds, dtheta, method);
        increments
    }

    /// Takes new cumulative counts without advancing the estimate: the wheel-angle increments (rad) since the
    /// last counts (zero on the first call), by wrapping differences.
    pub fn increments(&mut self, counts: EncoderCounts, counts_per_rev: u32) -> WheelSpeeds {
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
        increments
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_around_gives_the_true_increment() {
        let g = DriveGeometry::symmetric(0.05, 0.1);
        let mut odo = Odometry::new(Pose::default());
        odo.update(EncoderCounts { left: i32::MAX - 5, right: i32::MIN + 5 }, 1000, &g, OdometryMethod::Euler);
        let inc =
            odo.update(EncoderCounts { left: i32::MIN + 4, right: i32::MAX - 4 }, 1000, &g, OdometryMethod::Euler);
        assert!((inc.left - 10.0 * TAU / 1000.0).abs() < 1e-15);
        assert!((inc.right + 10.0 * TAU / 1000.0).abs() < 1e-15);
    }
}
