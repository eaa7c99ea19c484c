//! Advancing a pose by a travelled arc: the integration rule of the odometry (eq. 13 and two refinements),
//! which the ideal plant also uses for its true pose.

use crate::angle::sinc;
use crate::pose::Pose;
use serde::{Deserialize, Serialize};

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
