//! The reference trajectory: a point R moving along the path (eq. 5), at constant speed (the paper's step
//! profile) or on a planned [`SpeedPlan`].
//!
//! With a plan, R is at arc length s(t) with speed v_r(t) = ds/dt, and eq. 5 takes
//! x_r = x(s(t)), y_r = y(s(t)), theta_r = heading(s(t)), w_r(t) = kappa(s(t)) v_r(t).

use crate::path::Path;
use crate::profile::SpeedPlan;
use agv_core::pose::Pose;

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

/// How R moves along the path in time.
#[derive(Clone, Debug, PartialEq)]
enum Timing {
    /// Constant speed v_r (m/s) from t = 0: the paper's step in speed.
    Constant(f64),
    /// A planned profile.
    Planned(SpeedPlan),
}

/// R moves from the path's start at t = 0, then holds the goal with v_r = w_r = 0.
#[derive(Clone, Debug, PartialEq)]
pub struct Trajectory {
    path: Path,
    timing: Timing,
}

impl Trajectory {
    /// A trajectory along `path` at constant `speed` (m/s, > 0).
    pub fn new(path: Path, speed: f64) -> Self {
        Trajectory { path, timing: Timing::Constant(speed) }
    }

    /// A trajectory along `path` on the planned profile `plan`.
    pub fn planned(path: Path, plan: SpeedPlan) -> Self {
        Trajectory { path, timing: Timing::Planned(plan) }
    }

    /// The path followed.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The planned profile, if R does not move at constant speed.
    pub fn plan(&self) -> Option<&SpeedPlan> {
        match &self.timing {
            Timing::Constant(_) => None,
            Timing::Planned(plan) => Some(plan),
        }
    }

    /// Time (s) R takes to reach the goal: path length / v_r, or the plan's duration.
    pub fn duration(&self) -> f64 {
        match &self.timing {
            Timing::Constant(speed) => self.path.length() / speed,
            Timing::Planned(plan) => plan.duration(),
        }
    }

    /// The reference at time `t` (s). Allocation-free.
    pub fn at(&self, t: f64) -> Reference {
        let (s, speed, finished) = match &self.timing {
            Timing::Constant(speed) => {
                let s = speed * t.max(0.0);
                let finished = s >= self.path.length();
                (s, if finished { 0.0 } else { *speed }, finished)
            }
            Timing::Planned(plan) => {
                let (s, speed) = plan.at(t);
                (s, speed, t >= plan.duration())
            }
        };
        let point = self.path.at(s);
        Reference {
            pose: Pose::new(point.x, point.y, point.heading),
            speed,
            turn_rate: point.curvature * speed,
            finished,
        }
    }
}
