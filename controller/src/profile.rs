//! Speed profiles along the path: the paper's step in speed, or a profile limited in acceleration, jerk,
//! lateral acceleration and friction.
//!
//! The limited profile is planned once, before the run, in three stages:
//!
//! 1. **Speed limit curve.** On a grid of arc length s, V(s) = min(v_c, sqrt(a_lat / |kappa(s)|),
//!    sqrt(f mu g / |kappa(s)|)): the cruise speed, the lateral acceleration v^2 |kappa| <= a_lat and, with a
//!    design friction mu and margin f, the friction circle's lateral part.
//! 2. **Forward-backward pass** (the reachability idea of TOPP-RA, Pham and Pham, IEEE T-RO 34(3) 2018, for one
//!    path coordinate): forward v_{i+1}^2 <= v_i^2 + 2 a_t ds from v(0) = 0, backward
//!    v_i^2 <= v_{i+1}^2 + 2 d_t ds from v(L) = 0, with a_t = min(a_max, sqrt((f mu g)^2 - (v^2 kappa)^2)) (the
//!    friction circle's tangential share) and d_t alike with d_max. The result is the time-optimal
//!    acceleration-limited profile: v^2 is piecewise linear in s, so each cell has a constant acceleration.
//! 3. **Jerk.** The profile is sampled in time and its speed averaged over a moving window of T seconds (a FIR
//!    filter; Biagiotti and Melchiorri, Control Eng. Practice 20(12) 2012): the acceleration becomes the window's
//!    mean of the old one, so it changes by at most (a_max + d_max) / T per second. T = max(a_max, d_max) / j
//!    when that holds the jerk bound j (a trapezoid with a cruise phase), else (a_max + d_max) / j. The window
//!    keeps the distance and adds T to the duration. Where averaging lifts the speed above V(s) (around a
//!    curvature peak), V is lowered there and the plan repeated.
//!
//! The plan is a table of (s, v) every `step` seconds; [`SpeedPlan::at`] interpolates it without allocating.
//! Why not a crate: `rsruckig` plans state-to-state jerk-limited motion of free axes, not a speed bound that
//! varies along a path; `copp` (0.2) does path-constrained third order through convex solvers, heavy for one
//! coordinate with closed-form passes.

use crate::path::Path;
use serde::{Deserialize, Serialize};

/// Standard gravity (m/s^2).
pub const GRAVITY: f64 = 9.806_65;

/// Grid cells of arc length at most this long (m) in the forward-backward pass.
const MAX_CELL: f64 = 1e-3;

/// Most grid cells of a plan; a longer path takes longer cells.
const MAX_CELLS: usize = 400_000;

/// Most time samples of a plan.
const MAX_SAMPLES: usize = 4_000_000;

/// Passes that lower V(s) where the jerk filter lifted the speed above it.
const LATERAL_PASSES: usize = 12;

/// How the reference point moves along the path.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SpeedProfile {
    /// The paper's: v_r steps from 0 to the cruise speed at the start and back to 0 at the goal.
    #[default]
    Step,
    /// Limited in acceleration, deceleration, jerk, lateral acceleration and, optionally, friction.
    Limited,
}

impl SpeedProfile {
    /// Integer code of the FMU parameter `speedProfile`: 0 step, 1 limited.
    pub fn code(self) -> i32 {
        match self {
            SpeedProfile::Step => 0,
            SpeedProfile::Limited => 1,
        }
    }

    /// The profile of an integer code, if it is one.
    pub fn from_code(code: i32) -> Option<Self> {
        [SpeedProfile::Step, SpeedProfile::Limited].into_iter().find(|p| p.code() == code)
    }
}

/// The bounds of a limited profile (SI units).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProfileLimits {
    /// Cruise speed v_c (m/s).
    pub cruise_speed: f64,
    /// Largest acceleration a_max along the path (m/s^2).
    pub max_acceleration: f64,
    /// Largest deceleration d_max along the path (m/s^2, positive).
    pub max_deceleration: f64,
    /// Largest jerk j (m/s^3).
    pub max_jerk: f64,
    /// Largest lateral acceleration v^2 |kappa| (m/s^2).
    pub max_lateral_acceleration: f64,
    /// The friction circle's radius f mu g (m/s^2), if the profile is planned for a floor.
    pub friction_limit: Option<f64>,
}

/// Why a profile cannot be planned.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ProfileError {
    /// The cruise speed cannot be reached and left again within the path.
    #[error(
        "with {bound} the profile needs {needed:.4} m to reach the cruise speed {cruise} m/s and stop again, but \
        the path is {length:.4} m long"
    )]
    CruiseUnreachable {
        /// The bound that is too tight: `max_jerk` or `max_acceleration`.
        bound: &'static str,
        /// Distance needed (m).
        needed: f64,
        /// Cruise speed (m/s).
        cruise: f64,
        /// Path length (m).
        length: f64,
    },
    /// The plan would need more samples than it may hold.
    #[error("the profile would last {duration:.1} s, more than {MAX_SAMPLES} samples of {step:e} s")]
    TooLong {
        /// Duration (s).
        duration: f64,
        /// Sample step (s).
        step: f64,
    },
}

impl ProfileError {
    /// The parameter to name in a refusal.
    pub fn parameter(&self) -> &'static str {
        match self {
            ProfileError::CruiseUnreachable { bound, .. } => bound,
            ProfileError::TooLong { .. } => "max_jerk",
        }
    }
}

/// A planned profile: arc length s (m) and speed v (m/s) every `step` seconds from t = 0 to the end.
#[derive(Clone, Debug, PartialEq)]
pub struct SpeedPlan {
    step: f64,
    distance: Vec<f64>,
    speed: Vec<f64>,
    length: f64,
}

impl SpeedPlan {
    /// Plans the profile for `path` within `limits`.
    pub fn new(path: &Path, limits: &ProfileLimits) -> Result<Self, ProfileError> {
        Self::along(path, 0.0, path.length(), limits)
    }

    /// Plans the profile from rest at arc length `from` (m) of `path` to rest at `to`: a mission's leg. The plan's
    /// arc length counts from `from`.
    pub fn along(path: &Path, from: f64, to: f64, limits: &ProfileLimits) -> Result<Self, ProfileError> {
        check_reachable(to - from, limits)?;
        let grid = Grid::new(path, from, to - from, limits);
        let mut ceiling = grid.ceiling.clone();
        let (window_a, window_b) = windows(limits);
        let mut plan = grid.plan(&ceiling, window_a)?;
        if plan.max_jerk() > limits.max_jerk * (1.0 + 1e-6) {
            plan = grid.plan(&ceiling, window_b)?;
        }
        // Lower V where averaging lifted the speed above it, and plan again.
        for _ in 0..LATERAL_PASSES {
            if !grid.lower_where_exceeded(&plan, &mut ceiling, window_b) {
                break;
            }
            plan = grid.plan(&ceiling, window_b)?;
        }
        Ok(plan)
    }

    /// Time (s) from the start to the end of the path.
    pub fn duration(&self) -> f64 {
        (self.speed.len() - 1) as f64 * self.step
    }

    /// The sample step of the table (s).
    pub fn step(&self) -> f64 {
        self.step
    }

    /// Arc length (m) and speed (m/s) at time `t` (s): (0, 0) before the start, (L, 0) after the end. Between
    /// samples the speed is linear and the arc length its integral. Allocation-free.
    pub fn at(&self, t: f64) -> (f64, f64) {
        let last = self.speed.len() - 1;
        if t.is_nan() || t <= 0.0 {
            return (0.0, 0.0);
        }
        let position = t / self.step;
        if position >= last as f64 {
            return (self.length, 0.0);
        }
        let k = position as usize;
        let tau = t - k as f64 * self.step;
        let (v0, v1) = (self.speed[k], self.speed[k + 1]);
        let acceleration = (v1 - v0) / self.step;
        let s = self.distance[k] + v0 * tau + 0.5 * acceleration * tau * tau;
        (s.min(self.length), v0 + acceleration * tau)
    }

    /// The largest jerk of the table (m/s^3), from second differences of the speed.
    pub fn max_jerk(&self) -> f64 {
        self.speed.windows(3).map(|w| (w[2] - 2.0 * w[1] + w[0]).abs() / (self.step * self.step)).fold(0.0, f64::max)
    }

    /// The largest acceleration and deceleration of the table (m/s^2, both positive).
    pub fn max_acceleration(&self) -> (f64, f64) {
        self.speed.windows(2).fold((0.0, 0.0), |(a, d), w| {
            let rate = (w[1] - w[0]) / self.step;
            (f64::max(a, rate), f64::max(d, -rate))
        })
    }

    /// The samples: (t s, s m, v m/s).
    pub fn samples(&self) -> impl Iterator<Item = (f64, f64, f64)> + '_ {
        self.distance.iter().zip(&self.speed).enumerate().map(|(k, (s, v))| (k as f64 * self.step, *s, *v))
    }
}

/// Refuses bounds with which even a straight path of this length cannot reach the cruise speed and stop.
fn check_reachable(length: f64, limits: &ProfileLimits) -> Result<(), ProfileError> {
    let v = limits.cruise_speed;
    let (a, d) = (limits.max_acceleration, limits.max_deceleration);
    let trapezoid = v * v / (2.0 * a) + v * v / (2.0 * d);
    if trapezoid > length {
        return Err(ProfileError::CruiseUnreachable {
            bound: "max_acceleration",
            needed: trapezoid,
            cruise: v,
            length,
        });
    }
    // The window needs the trapezoid's cruise phase to last T to reach v_c: distance v T more.
    let needed = trapezoid + v * windows(limits).0;
    if needed > length {
        return Err(ProfileError::CruiseUnreachable { bound: "max_jerk", needed, cruise: v, length });
    }
    Ok(())
}

/// The two averaging windows (s): max(a, d) / j and (a + d) / j.
fn windows(limits: &ProfileLimits) -> (f64, f64) {
    let (a, d, j) = (limits.max_acceleration, limits.max_deceleration, limits.max_jerk);
    (a.max(d) / j, (a + d) / j)
}

/// The arc-length grid of the forward-backward pass.
struct Grid {
    cell: f64,
    curvature: Vec<f64>,
    /// V(s) at each grid point (m/s).
    ceiling: Vec<f64>,
    limits: ProfileLimits,
    length: f64,
}

impl Grid {
    /// The grid over `length` (m) of `path` from arc length `from` (m).
    fn new(path: &Path, from: f64, length: f64, limits: &ProfileLimits) -> Self {
        let cells = ((length / MAX_CELL).ceil() as usize).clamp(200, MAX_CELLS);
        let cell = length / cells as f64;
        let curvature: Vec<f64> = (0..=cells).map(|i| path.at(from + i as f64 * cell).curvature.abs()).collect();
        let ceiling = curvature
            .iter()
            .map(|&kappa| {
                let lateral = limits.max_lateral_acceleration.min(limits.friction_limit.unwrap_or(f64::INFINITY));
                limits.cruise_speed.min((lateral / kappa).sqrt())
            })
            .collect();
        Grid { cell, curvature, ceiling, limits: *limits, length }
    }

    /// The acceleration-limited profile under `ceiling`, sampled in time and averaged over `window` seconds.
    fn plan(&self, ceiling: &[f64], window: f64) -> Result<SpeedPlan, ProfileError> {
        let speeds = self.forward_backward(ceiling);
        let step = (window / 20.0).clamp(1e-4, 5e-3);
        let (_, raw) = self.sample_in_time(&speeds, step)?;
        let taps = ((window / step).round() as usize).max(1);
        Ok(average(&raw, taps, step, self.length))
    }

    /// Speeds at the grid points: the forward pass from rest, then the backward pass to rest.
    fn forward_backward(&self, ceiling: &[f64]) -> Vec<f64> {
        let n = ceiling.len();
        let mut v = ceiling.to_vec();
        v[0] = 0.0;
        v[n - 1] = 0.0;
        for i in 0..n - 1 {
            let a = self.tangential(self.limits.max_acceleration, v[i], self.curvature[i]);
            v[i + 1] = v[i + 1].min((v[i] * v[i] + 2.0 * a * self.cell).sqrt());
        }
        for i in (0..n - 1).rev() {
            let d = self.tangential(self.limits.max_deceleration, v[i + 1], self.curvature[i + 1]);
            v[i] = v[i].min((v[i + 1] * v[i + 1] + 2.0 * d * self.cell).sqrt());
        }
        v
    }

    /// The tangential acceleration left at speed `v` on curvature `kappa` (m/s^2): the bound, and the friction
    /// circle's share after the lateral acceleration.
    fn tangential(&self, bound: f64, v: f64, kappa: f64) -> f64 {
        match self.limits.friction_limit {
            None => bound,
            Some(radius) => {
                let lateral = v * v * kappa;
                bound.min((radius * radius - lateral * lateral).max(0.0).sqrt())
            }
        }
    }

    /// The grid profile (constant acceleration in each cell) sampled every `step` seconds: (s, v).
    fn sample_in_time(&self, speeds: &[f64], step: f64) -> Result<(Vec<f64>, Vec<f64>), ProfileError> {
        // Time at each grid point: a cell of constant acceleration takes 2 ds / (v_i + v_{i+1}).
        let mut times = Vec::with_capacity(speeds.len());
        let mut t = 0.0;
        times.push(t);
        for w in speeds.windows(2) {
            t += 2.0 * self.cell / (w[0] + w[1]).max(f64::MIN_POSITIVE);
            times.push(t);
        }
        let samples = (t / step).ceil() as usize + 1;
        if samples > MAX_SAMPLES {
            return Err(ProfileError::TooLong { duration: t, step });
        }
        let (mut distance, mut speed) = (Vec::with_capacity(samples), Vec::with_capacity(samples));
        let mut i = 0;
        for k in 0..samples {
            let tk = (k as f64 * step).min(t);
            while i + 2 < times.len() && times[i + 1] <= tk {
                i += 1;
            }
            let (v0, v1) = (speeds[i], speeds[i + 1]);
            let acceleration = (v1 * v1 - v0 * v0) / (2.0 * self.cell);
            let tau = (tk - times[i]).clamp(0.0, times[i + 1] - times[i]);
            distance.push(i as f64 * self.cell + v0 * tau + 0.5 * acceleration * tau * tau);
            speed.push((v0 + acceleration * tau).max(0.0));
        }
        Ok((distance, speed))
    }

    /// Lowers `ceiling` where `plan` runs faster than V allows, by the ratio of the excess, over the stretch the
    /// averaging window spans there (it mixes speeds from v T behind to v T ahead); true if it lowered any.
    fn lower_where_exceeded(&self, plan: &SpeedPlan, ceiling: &mut [f64], window: f64) -> bool {
        let last = ceiling.len() - 1;
        let mut ratios = vec![1.0_f64; ceiling.len()];
        for (_, s, v) in plan.samples() {
            let i = ((s / self.cell).round() as usize).min(last);
            if v > self.ceiling[i] * (1.0 + 1e-4) {
                let ratio = self.ceiling[i] / v;
                let span = (v * window / self.cell).ceil() as usize + 1;
                for r in &mut ratios[i.saturating_sub(span)..=(i + span).min(last)] {
                    *r = r.min(ratio);
                }
            }
        }
        for (c, r) in ceiling.iter_mut().zip(&ratios) {
            *c *= r;
        }
        ratios.iter().any(|&r| r < 1.0)
    }
}

/// The causal moving average of `speed` over `taps` samples (zero before and after), its arc length by the
/// trapezoid rule, both scaled so that the plan ends exactly at `length`.
fn average(speed: &[f64], taps: usize, step: f64, length: f64) -> SpeedPlan {
    let n = speed.len() + taps - 1;
    let mut averaged = Vec::with_capacity(n);
    let mut sum = 0.0;
    for k in 0..n {
        sum += speed.get(k).copied().unwrap_or(0.0);
        if k >= taps {
            sum -= speed[k - taps];
        }
        averaged.push((sum / taps as f64).max(0.0));
    }
    let last = averaged.len() - 1;
    averaged[0] = 0.0;
    averaged[last] = 0.0;
    let mut distance = Vec::with_capacity(n);
    let mut s = 0.0;
    distance.push(s);
    for w in averaged.windows(2) {
        s += 0.5 * step * (w[0] + w[1]);
        distance.push(s);
    }
    let scale = if s > 0.0 { length / s } else { 1.0 };
    for (d, v) in distance.iter_mut().zip(averaged.iter_mut()) {
        *d *= scale;
        *v *= scale;
    }
    SpeedPlan { step, distance, speed: averaged, length }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spline::SplineEnd;
    use agv_core::pose::Pose;

    fn straight(length: f64) -> Path {
        let ends = [SplineEnd::straight(Pose::new(0.0, 0.0, 0.0)), SplineEnd::straight(Pose::new(length, 0.0, 0.0))];
        Path::through(&ends, None).unwrap()
    }

    fn limits() -> ProfileLimits {
        ProfileLimits {
            cruise_speed: 0.2,
            max_acceleration: 0.25,
            max_deceleration: 0.25,
            max_jerk: 1.0,
            max_lateral_acceleration: 0.5,
            friction_limit: None,
        }
    }

    #[test]
    fn a_straight_profile_keeps_its_bounds_and_reaches_the_end() {
        let plan = SpeedPlan::new(&straight(2.0), &limits()).unwrap();
        let (a, d) = plan.max_acceleration();
        assert!(a <= 0.25 * (1.0 + 1e-3) && d <= 0.25 * (1.0 + 1e-3), "{a} {d}");
        assert!(plan.max_jerk() <= 1.0 * (1.0 + 1e-3), "{}", plan.max_jerk());
        let top = plan.samples().map(|(_, _, v)| v).fold(0.0, f64::max);
        assert!((top - 0.2).abs() < 1e-6, "{top}");
        let (s_end, v_end) = plan.at(plan.duration());
        assert_eq!((s_end, v_end), (straight(2.0).length(), 0.0));
        // Trapezoid 10 s + 0.8 s of ramps, plus the 0.25 s window.
        assert!((plan.duration() - (2.0 / 0.2 + 0.2 / 0.25 + 0.25)).abs() < 0.02, "{}", plan.duration());
    }

    #[test]
    fn arc_length_is_the_integral_of_the_speed() {
        let plan = SpeedPlan::new(&straight(1.0), &limits()).unwrap();
        let (mut s, dt) = (0.0, 1e-4);
        let mut t = 0.0;
        while t < plan.duration() {
            s += dt * 0.5 * (plan.at(t).1 + plan.at(t + dt).1);
            t += dt;
        }
        assert!((s - 1.0).abs() < 1e-6, "{s}");
        assert!((plan.at(3.0).0 - plan.samples().nth((3.0 / plan.step()).round() as usize).unwrap().1).abs() < 1e-9);
    }

    /// A quarter turn from (0, 0) heading east to (1, 1) heading north.
    fn quarter_turn() -> Path {
        let ends = [
            SplineEnd::straight(Pose::new(0.0, 0.0, 0.0)),
            SplineEnd::straight(Pose::new(1.0, 1.0, std::f64::consts::FRAC_PI_2)),
        ];
        Path::through(&ends, None).unwrap()
    }

    #[test]
    fn a_curve_is_taken_within_the_lateral_bound() {
        // A quarter turn of about 0.5 m radius: at 0.2 m/s the lateral acceleration would be 0.08 m/s^2.
        let path = quarter_turn();
        let bound = 0.02;
        let plan = SpeedPlan::new(&path, &ProfileLimits { max_lateral_acceleration: bound, ..limits() }).unwrap();
        let worst = plan.samples().map(|(_, s, v)| v * v * path.at(s).curvature.abs()).fold(0.0, f64::max);
        assert!(worst <= bound * 1.01, "{worst}");
        assert!(worst > bound * 0.9, "the bound should be active: {worst}");
    }

    #[test]
    fn the_friction_circle_shares_the_grip_between_turning_and_speeding_up() {
        let path = quarter_turn();
        let radius = 0.1;
        let free = ProfileLimits { cruise_speed: 0.3, max_lateral_acceleration: 10.0, max_jerk: 100.0, ..limits() };
        let plan = SpeedPlan::new(&path, &ProfileLimits { friction_limit: Some(radius), ..free }).unwrap();
        let step = plan.step();
        let samples: Vec<_> = plan.samples().collect();
        let worst = samples
            .windows(2)
            .map(|w| {
                let tangential = (w[1].2 - w[0].2) / step;
                let lateral = w[0].2 * w[0].2 * path.at(w[0].1).curvature.abs();
                tangential.hypot(lateral)
            })
            .fold(0.0, f64::max);
        assert!(worst <= radius * 1.03, "{worst}");
    }

    #[test]
    fn bounds_that_cannot_reach_the_cruise_speed_are_refused_by_name() {
        let slow = ProfileLimits { max_acceleration: 0.01, ..limits() };
        assert_eq!(SpeedPlan::new(&straight(2.0), &slow).unwrap_err().parameter(), "max_acceleration");
        let jerky = ProfileLimits { max_jerk: 0.02, ..limits() };
        assert_eq!(SpeedPlan::new(&straight(2.0), &jerky).unwrap_err().parameter(), "max_jerk");
    }
}
