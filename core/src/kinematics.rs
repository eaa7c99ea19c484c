//! Differential-drive kinematics: wheel speeds from (v, w) (eq. 4) and back (eq. 11, 12).

use crate::wheels::Wheels;

/// Geometry of the drive: wheel radius r and half track b (distance of each wheel from the centre C).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DriveGeometry {
    /// Wheel radius r (m).
    pub wheel_radius: f64,
    /// Half track b (m).
    pub half_track: f64,
}

/// Wheel angular speeds omega_rw, omega_lw (rad/s), or angles and angle increments (rad) where so documented.
pub type WheelSpeeds = Wheels<f64>;

impl DriveGeometry {
    /// Eq. 4: omega_rw = (v + b w) / r, omega_lw = (v - b w) / r.
    pub fn wheel_speeds(&self, v: f64, w: f64) -> WheelSpeeds {
        WheelSpeeds {
            right: (v + self.half_track * w) / self.wheel_radius,
            left: (v - self.half_track * w) / self.wheel_radius,
        }
    }

    /// Eq. 11 and 12 (the paper's "2k" is 2b): v = r (omega_rw + omega_lw) / 2, w = r (omega_rw - omega_lw) / (2b).
    pub fn body_velocity(&self, wheels: WheelSpeeds) -> (f64, f64) {
        let r = self.wheel_radius;
        (r * (wheels.right + wheels.left) / 2.0, r * (wheels.right - wheels.left) / (2.0 * self.half_track))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eq4_and_eq11_12_are_inverse() {
        let g = DriveGeometry { wheel_radius: 0.051, half_track: 0.12 };
        let wheels = g.wheel_speeds(0.05, 0.3);
        let (v, w) = g.body_velocity(wheels);
        assert!((v - 0.05).abs() < 1e-15 && (w - 0.3).abs() < 1e-15);
        assert!((wheels.right - (0.05 + 0.036) / 0.051).abs() < 1e-12);
    }
}
