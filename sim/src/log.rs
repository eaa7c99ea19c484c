//! The trajectory log: one CSV row per controller sample (trajectory.csv of `agv simulate`, the kept
//! trajectories of a matrix), every number written so that it reads back to the same f64.

use crate::metrics::pose_nees;
use crate::run::Run;
use agv_controller::estimator::Estimator;
use agv_controller::{ekf::BIAS, ekf::RADIUS_RATIO, ekf::SCALE, ekf::THETA, ekf::X, ekf::Y};
use std::fmt::Write as _;

/// The leading columns of trajectory.csv, fixed: tools downstream read them by name and position.
pub const LEADING_COLUMNS: [&str; 20] = [
    "t",
    "x_ref",
    "y_ref",
    "theta_ref",
    "v_ref",
    "w_ref",
    "x",
    "y",
    "theta",
    "x_est",
    "y_est",
    "theta_est",
    "e1",
    "e2",
    "e3",
    "v_cmd",
    "w_cmd",
    "w_right_cmd",
    "w_left_cmd",
    "lyapunov",
];

/// Columns after the leading ones.
pub const EXTRA_COLUMNS: [&str; 4] = ["limit_active", "finished", "position_drift", "heading_drift"];

/// Ground-truth columns of the physics plant (empty for the ideal plant): slip velocity (m/s), slip ratio,
/// slip angle (rad), current (A) and voltage (V) of each wheel, castor angle (rad), lateral speed at C (m/s).
pub const PHYSICS_COLUMNS: [&str; 12] = [
    "slip_right",
    "slip_left",
    "slip_ratio_right",
    "slip_ratio_left",
    "slip_angle_right",
    "slip_angle_left",
    "current_right",
    "current_left",
    "voltage_right",
    "voltage_left",
    "castor_angle",
    "lateral_speed",
];

/// Columns of an estimator that reads the gyro (after the others; none for the encoders): the gyro bias it
/// holds (rad/s), the EKF's gyro scale error and wheel radius ratio error (fractions) and its variances of x,
/// y (m^2), theta (rad^2), the bias (rad^2/s^2), the scale error and the radius ratio, zero for gyrodometry.
pub const ESTIMATOR_COLUMNS: [&str; 9] = [
    "gyro_bias",
    "gyro_scale",
    "radius_ratio",
    "var_x",
    "var_y",
    "var_theta",
    "var_bias",
    "var_scale",
    "var_radius_ratio",
];

/// Columns of the EKF (after the others; only with `estimator = "ekf"`): its gyro innovation (rad) and the
/// variance it expects of it (rad^2, after any slip inflation), their NIS (innovation^2 / variance, 0 before the
/// path), whether the sample failed the slip gate (1) or not (0), and the pose's NEES against the ground truth
/// ([`crate::metrics::pose_nees`]; NaN where the covariance is singular).
pub const EKF_COLUMNS: [&str; 5] = ["innovation", "innovation_variance", "nis", "slip_gated", "nees"];

/// The CSV text of a run, one row per sample.
pub fn csv(run: &Run) -> String {
    let mut out = String::with_capacity(run.rows.len() * 300);
    out.push_str(&LEADING_COLUMNS.join(","));
    let physics = run.rows.first().is_some_and(|r| r.detail.is_some());
    let estimator = run.scenario.controller.estimator.uses_gyro();
    let ekf = run.scenario.controller.estimator == Estimator::Ekf;
    let extra = EXTRA_COLUMNS
        .iter()
        .chain(if physics { PHYSICS_COLUMNS.iter() } else { [].iter() })
        .chain(if estimator { ESTIMATOR_COLUMNS.iter() } else { [].iter() })
        .chain(if ekf { EKF_COLUMNS.iter() } else { [].iter() });
    for c in extra {
        out.push(',');
        out.push_str(c);
    }
    out.push('\n');
    for row in &run.rows {
        let c = &row.control;
        let values = [
            c.time,
            c.reference.pose.x,
            c.reference.pose.y,
            c.reference.pose.theta,
            c.reference.speed,
            c.reference.turn_rate,
            row.truth.x,
            row.truth.y,
            row.truth.theta,
            c.estimate.x,
            c.estimate.y,
            c.estimate.theta,
            c.error.tangential,
            c.error.lateral,
            c.error.heading,
            c.speed,
            c.turn_rate,
            c.wheel_commands.right,
            c.wheel_commands.left,
            c.lyapunov,
        ];
        for (i, v) in values.iter().enumerate() {
            if i > 0 {
                out.push(',');
            }
            // Shortest text that reads back to the same f64.
            let _ = write!(out, "{v:?}");
        }
        let drift = row.truth.distance(&c.estimate);
        let heading_drift = row.truth.theta - c.estimate.theta;
        let _ = write!(out, ",{},{},{drift:?},{heading_drift:?}", c.limits.any() as u8, c.reference.finished as u8);
        if let Some(t) = &row.detail {
            let (r, l) = (&t.wheels.right, &t.wheels.left);
            for v in [
                r.slip_velocity,
                l.slip_velocity,
                r.slip_ratio,
                l.slip_ratio,
                r.slip_angle,
                l.slip_angle,
                r.current,
                l.current,
                r.voltage,
                l.voltage,
                t.castor_angle,
                t.lateral_speed,
            ] {
                let _ = write!(out, ",{v:?}");
            }
        }
        if estimator {
            let variance = |i: usize| c.covariance[i][i];
            let variances = [X, Y, THETA, BIAS, SCALE, RADIUS_RATIO].map(variance);
            for v in [c.bias, c.scale, c.radius_ratio].into_iter().chain(variances) {
                let _ = write!(out, ",{v:?}");
            }
        }
        if ekf {
            let i = &c.innovation;
            let nis = i.nis().unwrap_or(0.0);
            let nees = pose_nees(&row.truth, &c.estimate, &c.covariance).unwrap_or(f64::NAN);
            for v in [i.value, i.variance, nis] {
                let _ = write!(out, ",{v:?}");
            }
            let _ = write!(out, ",{},{nees:?}", u8::from(i.slip_gated));
        }
        out.push('\n');
    }
    out
}

/// Writes a run's files into `dir` (made if missing): trajectory.csv ([`csv`]) and summary.json (`summary`).
pub fn write_files(dir: &std::path::Path, run: &Run, summary: &crate::summary::Summary) -> std::io::Result<()> {
    std::fs::create_dir_all(dir)?;
    std::fs::write(dir.join("trajectory.csv"), csv(run))?;
    let json = serde_json::to_string_pretty(summary).map_err(std::io::Error::other)?;
    std::fs::write(dir.join("summary.json"), json + "\n")
}
