//! Tracking errors in the robot frame (eq. 6), their dynamics (eq. 7) and the Lyapunov function (eq. 8).

use agv_core::angle::wrap_angle;
use agv_core::pose::Pose;

/// The tracking error of the robot C with respect to the reference R, in the robot frame (eq. 6).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TrackingError {
    /// e1: tangential (along-track) error (m), positive when R is ahead.
    pub tangential: f64,
    /// e2: lateral error (m), positive when R is to the robot's left.
    pub lateral: f64,
    /// e3: heading error theta_r - theta_c (rad), wrapped to (-pi, pi].
    pub heading: f64,
}

impl TrackingError {
    /// Eq. 6: the reference's offset rotated into the robot frame.
    pub fn between(robot: &Pose, reference: &Pose) -> Self {
        let (s, c) = robot.theta.sin_cos();
        let dx = reference.x - robot.x;
        let dy = reference.y - robot.y;
        TrackingError {
            tangential: c * dx + s * dy,
            lateral: -s * dx + c * dy,
            heading: wrap_angle(reference.theta - robot.theta),
        }
    }

    /// Eq. 7: time derivative of (e1, e2, e3) for robot inputs (v, w) and reference (v_r, w_r).
    pub fn rate(&self, v: f64, w: f64, v_ref: f64, w_ref: f64) -> (f64, f64, f64) {
        (
            w * self.lateral - v + v_ref * self.heading.cos(),
            -w * self.tangential + v_ref * self.heading.sin(),
            w_ref - w,
        )
    }

    /// Eq. 8: V = (e1^2 + e2^2) / 2 + (2 / k2) sin^2(e3 / 2), in m^2.
    pub fn lyapunov(&self, k2: f64) -> f64 {
        let half = (0.5 * self.heading).sin();
        0.5 * (self.tangential * self.tangential + self.lateral * self.lateral) + 2.0 / k2 * half * half
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_are_in_the_robot_frame() {
        // Robot facing +y; reference 1 m ahead and 0.5 m to its left (towards -x).
        let robot = Pose::new(0.0, 0.0, std::f64::consts::FRAC_PI_2);
        let reference = Pose::new(-0.5, 1.0, std::f64::consts::FRAC_PI_2 + 0.1);
        let e = TrackingError::between(&robot, &reference);
        assert!((e.tangential - 1.0).abs() < 1e-15);
        assert!((e.lateral - 0.5).abs() < 1e-15);
        assert!((e.heading - 0.1).abs() < 1e-15);
    }
}
