//! The reference trajectory: a point R moving along the path (eq. 5), at constant speed (the paper's step
//! profile) or on a planned [`SpeedPlan`].
//!
//! With a plan, R is at arc length s(t) with speed v_r(t) = ds/dt, and eq. 5 takes
//! x_r = x(s(t)), y_r = y(s(t)), theta_r = heading(s(t)), w_r(t) = kappa(s(t)) v_r(t).

use crate::mission::Leg;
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

/// How R moves along one leg in time.
#[derive(Clone, Debug, PartialEq)]
enum Timing {
    /// Constant speed v_r (m/s) from the leg's start: the paper's step in speed.
    Constant(f64),
    /// A planned profile from rest to rest.
    Planned(SpeedPlan),
}

/// One leg of the route: R leaves arc length `from` at time `start` and rests at `from + length`.
#[derive(Clone, Debug, PartialEq)]
struct TimedLeg {
    /// Arc length (m) where the leg starts.
    from: f64,
    /// The leg's length (m).
    length: f64,
    /// Time (s) R leaves.
    start: f64,
    timing: Timing,
}

impl TimedLeg {
    /// Time (s) R takes over the leg.
    fn duration(&self) -> f64 {
        match &self.timing {
            Timing::Constant(speed) => self.length / speed,
            Timing::Planned(plan) => plan.duration(),
        }
    }

    /// Arc length (m) from the leg's start, speed (m/s) and whether R has reached the leg's end, at `t` (s, not
    /// negative) after the leg's start.
    fn at(&self, t: f64) -> (f64, f64, bool) {
        match &self.timing {
            Timing::Constant(speed) => {
                let s = speed * t;
                let finished = s >= self.length;
                (s.min(self.length), if finished { 0.0 } else { *speed }, finished)
            }
            Timing::Planned(plan) => {
                let (s, speed) = plan.at(t);
                (s, speed, t >= plan.duration())
            }
        }
    }
}

/// R moves from the path's start at t = 0 over each leg in turn, resting between them for the stops' dwells,
/// then holds the goal with v_r = w_r = 0.
#[derive(Clone, Debug, PartialEq)]
pub struct Trajectory {
    path: Path,
    legs: Vec<TimedLeg>,
}

impl Trajectory {
    /// A trajectory along `path` at constant `speed` (m/s, > 0).
    pub fn new(path: Path, speed: f64) -> Self {
        let length = path.length();
        Trajectory { path, legs: vec![TimedLeg { from: 0.0, length, start: 0.0, timing: Timing::Constant(speed) }] }
    }

    /// A trajectory along `path` on the planned profile `plan`.
    pub fn planned(path: Path, plan: SpeedPlan) -> Self {
        let length = path.length();
        Trajectory { path, legs: vec![TimedLeg { from: 0.0, length, start: 0.0, timing: Timing::Planned(plan) }] }
    }

    /// A mission along `path`: each leg (`from`, `to` m of arc length, and the dwell s at its end) at constant
    /// `speed` (m/s) with `plans` `None`, or on its own plan from rest to rest.
    pub fn mission(path: Path, legs: &[Leg], speed: f64, plans: Option<Vec<SpeedPlan>>) -> Self {
        let mut timed = Vec::with_capacity(legs.len());
        let mut plans = plans.map(Vec::into_iter);
        let mut start = 0.0;
        for leg in legs {
            let timing = match plans.as_mut().and_then(Iterator::next) {
                Some(plan) => Timing::Planned(plan),
                None => Timing::Constant(speed),
            };
            let leg_timed = TimedLeg { from: leg.from, length: leg.to - leg.from, start, timing };
            start += leg_timed.duration() + leg.dwell;
            timed.push(leg_timed);
        }
        Trajectory { path, legs: timed }
    }

    /// The path followed.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The planned profile of the first leg, if R does not move at constant speed.
    pub fn plan(&self) -> Option<&SpeedPlan> {
        match &self.legs[0].timing {
            Timing::Constant(_) => None,
            Timing::Planned(plan) => Some(plan),
        }
    }

    /// Time (s) R takes to reach the goal: over every leg, with the dwells between them.
    pub fn duration(&self) -> f64 {
        let last = &self.legs[self.legs.len() - 1];
        last.start + last.duration()
    }

    /// The reference at time `t` (s). Allocation-free.
    pub fn at(&self, t: f64) -> Reference {
        let t = t.max(0.0);
        let index = self.legs.partition_point(|leg| leg.start <= t).saturating_sub(1);
        let leg = &self.legs[index];
        let (s, speed, leg_done) = leg.at(t - leg.start);
        let finished = leg_done && index + 1 == self.legs.len();
        let point = self.path.at(leg.from + s);
        Reference {
            pose: Pose::new(point.x, point.y, point.heading),
            speed,
            turn_rate: point.curvature * speed,
            finished,
        }
    }
}
