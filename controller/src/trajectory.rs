//! The reference trajectory: a point R moving along the path at constant speed (eq. 5).

use crate::path::Path;
use crate::pose::Pose;

/// The reference at one instant: pose of R and its velocities.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Reference {
    /// Reference pose (x_r, y_r, theta_r): position on the path and the path heading.
    pub pose: Pose,
    /// Reference speed v_r (m/s); 0 once the goal is reached.
    pub speed: f64,
    /// Reference turn rate w_r = kappa v_r (rad/s) (eq. 5).
    pub turn_rate: f64,
    /// True once R has reached the end of the path.
    pub finished: bool,
}

/// R moves from the path's start at t = 0 with constant speed v_r, then holds the goal with v_r = w_r = 0.
#[derive(Clone, Debug, PartialEq)]
pub struct Trajectory {
    path: Path,
    speed: f64,
}

impl Trajectory {
    /// A trajectory along `path` at `speed` (m/s, > 0).
    pub fn new(path: Path, speed: f64) -> Self {
        Trajectory { path, speed }
    }

    /// The path followed.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Constant reference speed v_r (m/s).
    pub fn speed(&self) -> f64 {
        self.speed
    }

    /// Time (s) R takes to reach the goal: path length / v_r.
    pub fn duration(&self) -> f64 {
        self.path.length() / self.speed
    }

    /// The reference at time `t` (s). Allocation-free.
    pub fn at(&self, t: f64) -> Reference {
        let s = self.speed * t.max(0.0);
        let finished = s >= self.path.length();
        let point = self.path.at(s);
        let speed = if finished { 0.0 } else { self.speed };
        Reference {
            pose: Pose::new(point.x, point.y, point.heading),
            speed,
            turn_rate: point.curvature * speed,
            finished,
        }
    }
}
