//! Figures of merit of one case, from the ground truth that the simulation knows and from what the controller
//! sees. Metres, radians, seconds, amperes; shares are 0..1.

use crate::run::Run;
use crate::sample::Sample;
use agv_controller::tracking::TrackingError;
use agv_core::angle::wrap_angle;
use agv_core::Pose;
use serde::{Deserialize, Serialize};

/// Heading-error excursion (rad) that counts as a swing in [`Metrics::heading_oscillations`].
pub const OSCILLATION_THRESHOLD: f64 = 1e-3;

/// The metrics of one case. The field order is the column order of cases.csv.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Metrics {
    /// True final distance (m) from the end of the path.
    pub final_goal_distance: f64,
    /// |true final heading - the path's end heading| (rad), wrapped.
    pub final_heading_error: f64,
    /// Largest |true lateral error| (m) against the reference point (eq. 6 on the true pose).
    pub max_lateral_error: f64,
    /// RMS of the true lateral error (m) over the samples.
    pub rms_lateral_error: f64,
    /// Largest |true heading error| (rad) against the reference.
    pub max_heading_error: f64,
    /// Largest |lateral error| (m) that the controller sees (its estimate against the reference).
    pub est_max_lateral_error: f64,
    /// Largest |heading error| (rad) that the controller sees.
    pub est_max_heading_error: f64,
    /// Final distance (m) from the estimate to the end of the path: what the controller believes.
    pub est_final_goal_distance: f64,
    /// |true - estimated position| (m) at the end: the odometry drift.
    pub final_position_drift: f64,
    /// Largest position drift (m) over the run.
    pub max_position_drift: f64,
    /// Final position drift per metre the robot truly travelled (m/m).
    pub drift_per_metre: f64,
    /// |true - estimated heading| (rad) at the end.
    pub final_heading_drift: f64,
    /// Largest |longitudinal slip ratio| of the drive wheels (0 on the ideal plant).
    pub peak_slip_ratio: f64,
    /// Largest |lateral slip angle| (rad) of the drive wheels (0 on the ideal plant).
    pub peak_slip_angle: f64,
    /// Share of samples at which v_max or w_max was active.
    pub limit_active_share: f64,
    /// Share of samples at which a motor voltage was at the supply limit (physics plant).
    pub voltage_saturation_share: f64,
    /// Largest |motor current| (A) at the samples (physics plant).
    pub peak_motor_current: f64,
    /// Swings of the true heading error beyond +-1 mrad, counted at each change of side: 0 or 1 for a damped
    /// loop, many for an oscillating one.
    pub heading_oscillations: f64,
    /// Distance (m) the robot truly travelled.
    pub distance_travelled: f64,
    /// Simulated time (s): the last sample's instant.
    pub simulated_time: f64,
    /// Time to finish (s): from the start of the path (after the gyro's standstill) to the first sample from
    /// which on the reference has finished and the robot stays truly within [`ARRIVAL_DISTANCE`] of the end of
    /// the path; the run's end if it never does.
    pub mission_time: f64,
    /// The EKF's mean pose NEES on the path ([`pose_nees`]; 3 for a consistent filter), over the samples after
    /// its first gyro correction; NaN (null in the ledger, `NaN` in cases.csv) for an estimator without a
    /// covariance, which fails any criterion on it. One run's mean over its samples: its band over N runs is
    /// chi-square's with 3 N degrees of freedom only if the samples were independent, which they are not.
    #[serde(with = "undefined_as_null", default = "undefined")]
    pub mean_nees: f64,
    /// The EKF's mean gyro NIS on the path (1 for a consistent filter); NaN as `mean_nees`.
    #[serde(with = "undefined_as_null", default = "undefined")]
    pub mean_nis: f64,
    /// Marker fixes the EKF fused.
    #[serde(default)]
    pub fixes: f64,
    /// Marker readings the EKF rejected: by its gate, an id not on the map, a reading too old or not finite.
    #[serde(default)]
    pub rejected_fixes: f64,
    /// Time (s) since the last fused fix (a marker's, or a beacon range) or the path's start at the sample of
    /// `max_position_drift`: how long the estimate had run on dead reckoning when its error peaked.
    #[serde(default)]
    pub time_since_fix_at_peak: f64,
    /// Beacon ranges the EKF fused.
    #[serde(default)]
    pub range_updates: f64,
    /// Beacon ranges the EKF rejected: by its gate (an echo) or as too old.
    #[serde(default)]
    pub rejected_ranges: f64,
}

fn undefined() -> f64 {
    f64::NAN
}

/// A metric that a case may not define (NaN) is null in JSON, and null reads back as NaN.
mod undefined_as_null {
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(value: &f64, serializer: S) -> Result<S::Ok, S::Error> {
        if value.is_nan() {
            serializer.serialize_none()
        } else {
            serializer.serialize_f64(*value)
        }
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(deserializer: D) -> Result<f64, D::Error> {
        Ok(Option::<f64>::deserialize(deserializer)?.unwrap_or(f64::NAN))
    }
}

/// The EKF's mean pose NEES and mean gyro NIS over the samples of `run` on the path at which the filter has made
/// a gyro correction; `None` for the other estimators.
pub fn ekf_consistency(run: &Run) -> Option<(f64, f64)> {
    if run.scenario.controller.estimator != agv_controller::estimator::Estimator::Ekf {
        return None;
    }
    let delay = run.scenario.controller.path_delay();
    let on_path = || run.rows.iter().filter(move |r| r.control.time > delay && r.control.innovation.nis().is_some());
    let mean = |values: Vec<f64>| values.iter().sum::<f64>() / values.len().max(1) as f64;
    let nees =
        on_path().filter_map(|r| pose_nees(&r.truth, &r.control.estimate, &r.control.filter.covariance)).collect();
    let nis = on_path().filter_map(|r| r.control.innovation.nis()).collect();
    Some((mean(nees), mean(nis)))
}

/// How near (m) the end of the path the robot must stay to have arrived, for `mission_time`: the default
/// criterion's 2 cm.
pub const ARRIVAL_DISTANCE: f64 = 0.02;

/// The mission time of `rows` (see [`Metrics::mission_time`]) for a path ending at `goal` and starting at
/// `delay` (s).
fn mission_time(rows: &[Sample], goal: &Pose, delay: f64) -> f64 {
    let arrived = |r: &Sample| r.control.reference.finished && r.truth.distance(goal) <= ARRIVAL_DISTANCE;
    let first = rows.iter().rposition(|r| !arrived(r)).map_or(0, |i| i + 1);
    let last = rows.len() - 1;
    rows[first.min(last)].control.time - delay
}

/// Tracking error (eq. 6) of the true pose `truth` against the reference pose: what the controller would see
/// with a perfect estimate.
pub fn true_error(truth: &Pose, reference: &Pose) -> TrackingError {
    TrackingError::between(truth, reference)
}

/// The normalised estimation error squared of the pose (3 degrees of freedom): e^T P^-1 e with e the true minus
/// the estimated (x m, y m, theta rad, wrapped) and P the estimator's covariance of them, the first 3 x 3 of
/// `covariance`. Chi-square with 3 degrees of freedom, mean 3, when the covariance describes the error
/// (Bar-Shalom, Li and Kirubarajan, 5.4); `None` where P is not positive definite (no EKF, or before its
/// covariance has grown in all three directions).
pub fn pose_nees(truth: &Pose, estimate: &Pose, covariance: &agv_controller::ekf::Covariance) -> Option<f64> {
    let p = nalgebra::Matrix3::from_fn(|i, j| covariance[i][j]);
    let e =
        nalgebra::Vector3::new(truth.x - estimate.x, truth.y - estimate.y, wrap_angle(truth.theta - estimate.theta));
    let solved = p.cholesky()?.solve(&e);
    Some(e.dot(&solved))
}

/// Odometry drift: the distance (m) between the true and the estimated position.
pub fn position_drift(truth: &Pose, estimate: &Pose) -> f64 {
    truth.distance(estimate)
}

/// Odometry heading drift: true minus estimated heading, wrapped (rad).
pub fn heading_drift(truth: &Pose, estimate: &Pose) -> f64 {
    wrap_angle(truth.theta - estimate.theta)
}

fn row_error(row: &Sample) -> TrackingError {
    true_error(&row.truth, &row.control.reference.pose)
}

/// Number of changes of side of `values` between excursions beyond +-`threshold`.
fn swings(values: impl Iterator<Item = f64>, threshold: f64) -> usize {
    let mut side = 0i8;
    let mut count = 0;
    for v in values {
        let now = if v > threshold {
            1
        } else if v < -threshold {
            -1
        } else {
            0
        };
        if now != 0 && now != side {
            if side != 0 {
                count += 1;
            }
            side = now;
        }
    }
    count
}

/// What one row gives a metric that is the largest over the rows.
type PerRow = fn(&Sample) -> f64;

/// The running maxima among the metrics, by name, each with what one row gives it: [`Metrics::of`] takes the
/// largest over the rows, and a case whose row already exceeds a criterion on one has failed it, whatever
/// follows (`stop_early`). One table, so that the two cannot differ.
const RUNNING_MAXIMA: [(&str, PerRow); 8] = [
    ("max_lateral_error", |r| row_error(r).lateral.abs()),
    ("max_heading_error", |r| row_error(r).heading.abs()),
    ("est_max_lateral_error", |r| r.control.error.lateral.abs()),
    ("est_max_heading_error", |r| r.control.error.heading.abs()),
    ("max_position_drift", |r| position_drift(&r.truth, &r.control.estimate)),
    ("peak_slip_ratio", |r| wheel_peak(r, |w| w.slip_ratio.abs())),
    ("peak_slip_angle", |r| wheel_peak(r, |w| w.slip_angle.abs())),
    ("peak_motor_current", |r| wheel_peak(r, |w| w.current.abs())),
];

/// The larger of `f` over the two drive wheels' truth at `row` (0 on the ideal plant, which has none).
fn wheel_peak(row: &Sample, f: fn(&agv_plant::physics::WheelTruth) -> f64) -> f64 {
    row.detail.map_or(0.0, |d| f(&d.wheels.right).max(f(&d.wheels.left)))
}

/// The value that the running maximum `name` takes from one row; `None` for the metrics that are not running
/// maxima (finals, RMS, shares, counts).
pub fn running_maximum(name: &str, row: &Sample) -> Option<f64> {
    per_row(name).map(|f| f(row))
}

fn per_row(name: &str) -> Option<PerRow> {
    RUNNING_MAXIMA.iter().find(|(n, _)| *n == name).map(|(_, f)| *f)
}

impl Metrics {
    /// The metric names, in column order.
    pub fn names() -> Vec<&'static str> {
        Self::FIELDS.iter().map(|(name, _)| *name).collect()
    }

    /// The unit of the metric called `name` ("1" for a ratio, a share or a count), as its field's doc states.
    pub fn unit(name: &str) -> Option<&'static str> {
        Self::FIELDS.iter().find(|(n, _)| *n == name).map(|(_, unit)| *unit)
    }

    /// (field name as serde writes it, unit), in column order: one list, kept beside the struct.
    const FIELDS: &'static [(&'static str, &'static str)] = &[
        ("final_goal_distance", "m"),
        ("final_heading_error", "rad"),
        ("max_lateral_error", "m"),
        ("rms_lateral_error", "m"),
        ("max_heading_error", "rad"),
        ("est_max_lateral_error", "m"),
        ("est_max_heading_error", "rad"),
        ("est_final_goal_distance", "m"),
        ("final_position_drift", "m"),
        ("max_position_drift", "m"),
        ("drift_per_metre", "m/m"),
        ("final_heading_drift", "rad"),
        ("peak_slip_ratio", "1"),
        ("peak_slip_angle", "rad"),
        ("limit_active_share", "1"),
        ("voltage_saturation_share", "1"),
        ("peak_motor_current", "A"),
        ("heading_oscillations", "1"),
        ("distance_travelled", "m"),
        ("simulated_time", "s"),
        ("mission_time", "s"),
        ("mean_nees", "1"),
        ("mean_nis", "1"),
        ("fixes", "1"),
        ("rejected_fixes", "1"),
        ("time_since_fix_at_peak", "s"),
        ("range_updates", "1"),
        ("rejected_ranges", "1"),
    ];

    /// The metric called `name`.
    pub fn get(&self, name: &str) -> Option<f64> {
        self.values().into_iter().find(|(n, _)| *n == name).map(|(_, v)| v)
    }

    /// (name, value) in column order.
    pub fn values(&self) -> Vec<(&'static str, f64)> {
        let json = serde_json::to_value(self).expect("metrics serialize");
        let map = json.as_object().expect("metrics are an object");
        // null is a metric the case does not define (NaN).
        Self::names().into_iter().map(|n| (n, map[n].as_f64().unwrap_or(f64::NAN))).collect()
    }

    /// The metrics of a finished run.
    pub fn of(run: &Run) -> Metrics {
        let rows = &run.rows;
        let last = rows.last().expect("a run has at least one sample");
        let n = rows.len() as f64;
        let peak = |name: &str| {
            let f = per_row(name).expect("a running maximum");
            rows.iter().map(f).fold(0.0, f64::max)
        };
        let goal = run.scenario.controller.path_end();
        let drift = |r: &Sample| position_drift(&r.truth, &r.control.estimate);
        let distance: f64 = rows.windows(2).map(|w| w[0].truth.distance(&w[1].truth)).sum();
        let supply = run.scenario.physics_plant.speed_loop.supply_voltage;
        let consistency = ekf_consistency(run);
        let saturated = rows
            .iter()
            .filter(|r| r.detail.is_some_and(|d| d.wheels.iter().any(|w| w.voltage.abs() >= supply * (1.0 - 1e-9))))
            .count();
        Metrics {
            final_goal_distance: last.truth.distance(&goal),
            final_heading_error: wrap_angle(last.truth.theta - goal.theta).abs(),
            max_lateral_error: peak("max_lateral_error"),
            rms_lateral_error: (rows.iter().map(|r| row_error(r).lateral.powi(2)).sum::<f64>() / n).sqrt(),
            max_heading_error: peak("max_heading_error"),
            est_max_lateral_error: peak("est_max_lateral_error"),
            est_max_heading_error: peak("est_max_heading_error"),
            est_final_goal_distance: last.control.estimate.distance(&goal),
            final_position_drift: drift(last),
            max_position_drift: peak("max_position_drift"),
            drift_per_metre: if distance > 0.0 { drift(last) / distance } else { 0.0 },
            final_heading_drift: heading_drift(&last.truth, &last.control.estimate).abs(),
            peak_slip_ratio: peak("peak_slip_ratio"),
            peak_slip_angle: peak("peak_slip_angle"),
            limit_active_share: rows.iter().filter(|r| r.control.limits.any()).count() as f64 / n,
            voltage_saturation_share: saturated as f64 / n,
            peak_motor_current: peak("peak_motor_current"),
            heading_oscillations: swings(rows.iter().map(|r| row_error(r).heading), OSCILLATION_THRESHOLD) as f64,
            distance_travelled: distance,
            simulated_time: last.control.time,
            mission_time: mission_time(rows, &goal, run.scenario.controller.path_delay()),
            mean_nees: consistency.map_or(f64::NAN, |c| c.0),
            mean_nis: consistency.map_or(f64::NAN, |c| c.1),
            fixes: rows.iter().filter(|r| r.control.fix.fused).count() as f64,
            rejected_fixes: rows.iter().filter(|r| r.control.fix.is_rejected()).count() as f64,
            time_since_fix_at_peak: time_since_fix_at_peak(rows, run.scenario.controller.path_delay()),
            range_updates: rows.iter().map(|r| f64::from(r.control.ranges.fused)).sum(),
            rejected_ranges: rows.iter().map(|r| f64::from(r.control.ranges.rejected)).sum(),
        }
    }
}

/// At the sample of the largest position drift (the first, if several), the time (s) since the last fused
/// fix (a marker's or a range) before it, or since the path's start at `delay` (s).
fn time_since_fix_at_peak(rows: &[Sample], delay: f64) -> f64 {
    let drift = |r: &Sample| position_drift(&r.truth, &r.control.estimate);
    let peak = rows.iter().enumerate().fold(0, |best, (i, r)| if drift(r) > drift(&rows[best]) { i } else { best });
    let fixed = |r: &&Sample| r.control.fix.fused || r.control.ranges.fused > 0;
    let last_fix = rows[..=peak].iter().rev().find(fixed).map_or(delay, |r| r.control.time);
    (rows[peak].control.time - last_fix).max(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_the_serialized_fields_in_order() {
        let run = crate::run(&crate::Scenario { stop_time: Some(1.0), ..crate::Scenario::paper() }).unwrap();
        let m = Metrics::of(&run);
        let json = serde_json::to_value(&m).unwrap();
        let keys: Vec<&str> = json.as_object().unwrap().keys().map(String::as_str).collect();
        assert_eq!(keys, Metrics::names());
        assert_eq!(m.get("simulated_time"), Some(1.0));
    }

    #[test]
    fn swings_count_changes_of_side_beyond_the_threshold() {
        assert_eq!(swings([0.0, 2.0, 0.5, -2.0, -0.1, 3.0, 0.0].into_iter(), 1.0), 2);
        assert_eq!(swings([0.0, 0.5, -0.5, 0.9].into_iter(), 1.0), 0);
    }
}
