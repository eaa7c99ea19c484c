//! Figures of merit of a run.

use crate::metrics::Metrics;
use crate::run::Run;
use crate::sample::Sample;
use agv_controller::estimator::Estimator;
use serde::Serialize;

/// What a run achieved. Distances in m, angles in rad, times in s.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summary {
    /// Path length.
    pub path_length: f64,
    /// Time the reference takes to reach the goal.
    pub duration: f64,
    /// Last sample instant.
    pub stop_time: f64,
    /// Number of controller samples.
    pub samples: usize,
    /// Largest |e1| (tangential error of the estimate).
    pub max_abs_e1: f64,
    /// Largest |e2| (lateral error of the estimate).
    pub max_abs_e2: f64,
    /// Largest |e3| (heading error of the estimate).
    pub max_abs_e3: f64,
    /// |e1| at the last sample.
    pub final_abs_e1: f64,
    /// |e2| at the last sample.
    pub final_abs_e2: f64,
    /// |e3| at the last sample.
    pub final_abs_e3: f64,
    /// Distance from the true final position to the goal B (the end of the path).
    pub final_goal_distance: f64,
    /// |true final heading - goal heading|, wrapped.
    pub final_goal_heading_error: f64,
    /// Share of samples (0..1) at which a limit was active.
    pub limit_active_share: f64,
    /// Distance between the true and the estimated position at the last sample: the odometry drift.
    pub final_position_drift: f64,
    /// |true - estimated heading| at the last sample.
    pub final_heading_drift: f64,
    /// Largest position drift over the run.
    pub max_position_drift: f64,
    /// Time to finish (s) from the start of the path: see [`Metrics::mission_time`].
    pub mission_time: f64,
    /// The EKF's consistency on the path: the mean of its pose NEES ([`pose_nees`], 3 for a consistent filter)
    /// and of its gyro NIS (1 for one) over the samples where they are defined; absent for the other
    /// estimators.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ekf_consistency: Option<Consistency>,
    /// The marker fixes and beacon ranges, for a scenario with markers or beacons; absent without.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub marker_fixes: Option<Fixes>,
}

/// What became of the marker readings and beacon ranges over one run (see [`Metrics::fixes`]).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Fixes {
    /// Marker fixes fused.
    pub fused: f64,
    /// Marker readings rejected.
    pub rejected: f64,
    /// Beacon ranges fused.
    pub ranges_fused: f64,
    /// Beacon ranges rejected.
    pub ranges_rejected: f64,
    /// Time (s) since the last fix when the position drift peaked.
    pub time_since_fix_at_peak: f64,
}

/// Means of the EKF's consistency statistics over one run (one draw: their 95 % band over N runs is
/// chi-square's over N).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Consistency {
    /// Mean pose NEES (3 degrees of freedom).
    pub mean_nees: f64,
    /// Mean gyro NIS (1 degree of freedom).
    pub mean_nis: f64,
}

impl Consistency {
    /// From the case's metrics of `run` ([`crate::metrics::ekf_consistency`]); `None` for the other estimators.
    fn of(run: &Run, metrics: &Metrics) -> Option<Consistency> {
        (run.scenario.controller.estimator == Estimator::Ekf)
            .then_some(Consistency { mean_nees: metrics.mean_nees, mean_nis: metrics.mean_nis })
    }
}

impl Summary {
    /// The summary of `run`.
    pub fn of(run: &Run) -> Summary {
        let rows = &run.rows;
        let last = rows.last().expect("a run has at least one sample");
        let max = |f: &dyn Fn(&Sample) -> f64| rows.iter().map(f).fold(0.0, f64::max);
        // The figures it shares with a matrix case are the case's metrics.
        let metrics = Metrics::of(run);
        Summary {
            path_length: run.path_length,
            duration: run.duration,
            stop_time: last.control.time,
            samples: rows.len(),
            max_abs_e1: max(&|r| r.control.error.tangential.abs()),
            max_abs_e2: max(&|r| r.control.error.lateral.abs()),
            max_abs_e3: max(&|r| r.control.error.heading.abs()),
            final_abs_e1: last.control.error.tangential.abs(),
            final_abs_e2: last.control.error.lateral.abs(),
            final_abs_e3: last.control.error.heading.abs(),
            final_goal_distance: metrics.final_goal_distance,
            final_goal_heading_error: metrics.final_heading_error,
            limit_active_share: metrics.limit_active_share,
            final_position_drift: metrics.final_position_drift,
            final_heading_drift: metrics.final_heading_drift,
            max_position_drift: metrics.max_position_drift,
            mission_time: metrics.mission_time,
            ekf_consistency: Consistency::of(run, &metrics),
            marker_fixes: has_fixes(run).then_some(Fixes {
                fused: metrics.fixes,
                rejected: metrics.rejected_fixes,
                ranges_fused: metrics.range_updates,
                ranges_rejected: metrics.rejected_ranges,
                time_since_fix_at_peak: metrics.time_since_fix_at_peak,
            }),
        }
    }

    /// A short human-readable table.
    pub fn table(&self) -> String {
        let mm = 1000.0;
        let mrad = 1000.0;
        let lines = [
            ("path length", format!("{:.4} m", self.path_length)),
            (
                "trajectory duration",
                format!("{:.2} s (run to {:.2} s, {} samples)", self.duration, self.stop_time, self.samples),
            ),
            (
                "max |e1| / |e2| / |e3|",
                format!(
                    "{:.3} mm / {:.3} mm / {:.3} mrad",
                    self.max_abs_e1 * mm,
                    self.max_abs_e2 * mm,
                    self.max_abs_e3 * mrad
                ),
            ),
            (
                "final |e1| / |e2| / |e3|",
                format!(
                    "{:.3} mm / {:.3} mm / {:.3} mrad",
                    self.final_abs_e1 * mm,
                    self.final_abs_e2 * mm,
                    self.final_abs_e3 * mrad
                ),
            ),
            (
                "final distance to goal",
                format!(
                    "{:.3} mm, heading {:.3} mrad",
                    self.final_goal_distance * mm,
                    self.final_goal_heading_error * mrad
                ),
            ),
            ("mission time", format!("{:.2} s from the start of the path", self.mission_time)),
            ("samples at a limit", format!("{:.1} %", self.limit_active_share * 100.0)),
            (
                "odometry drift (end)",
                format!(
                    "{:.3} mm, heading {:.3} mrad (max {:.3} mm)",
                    self.final_position_drift * mm,
                    self.final_heading_drift * mrad,
                    self.max_position_drift * mm
                ),
            ),
        ];
        let mut lines = lines.to_vec();
        if let Some(c) = self.ekf_consistency {
            lines.push((
                "EKF consistency",
                format!("mean NEES {:.2} (3 if consistent), mean NIS {:.2} (1)", c.mean_nees, c.mean_nis),
            ));
        }
        if let Some(f) = self.marker_fixes {
            lines.push((
                "marker fixes, ranges",
                format!(
                    "{} fused, {} rejected; {} ranges fused, {} rejected; drift peaked {:.1} s after a fix",
                    f.fused, f.rejected, f.ranges_fused, f.ranges_rejected, f.time_since_fix_at_peak
                ),
            ));
        }
        lines.iter().map(|(k, v)| format!("{k:<26} {v}\n")).collect()
    }
}

/// True when `run`'s scenario has markers on its map or beacons.
fn has_fixes(run: &Run) -> bool {
    let c = &run.scenario.controller;
    !(c.marker_map.is_empty() && c.beacon_map.is_empty())
}
