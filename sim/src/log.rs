//! The trajectory log: one CSV row per controller sample (trajectory.csv of `agv simulate`, the kept
//! trajectories of a matrix), every number written so that it reads back to the same f64.

use crate::metrics::pose_nees;
use crate::run::Run;
use crate::sample::Sample;
use agv_controller::ekf::{BIAS, RADIUS_RATIO, SCALE, THETA, TRAVEL_SCALE, TURN_SCALE, X, Y};
use agv_controller::estimator::Estimator;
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
/// ([`crate::metrics::pose_nees`]; NaN where the covariance is singular), then the turn's and the travel's
/// scale errors it holds (fractions) and their variances, zero where not estimated.
pub const EKF_COLUMNS: [&str; 9] = [
    "innovation",
    "innovation_variance",
    "nis",
    "slip_gated",
    "nees",
    "turn_scale",
    "travel_scale",
    "var_turn_scale",
    "var_travel_scale",
];

/// Columns of the marker fixes (last; only with markers on the map): whether a reading reached the controller
/// at the sample (1), whether the EKF fused it (1) or rejected it (0), and its NIS (chi-square, 3 degrees of
/// freedom; NaN where none was formed, 0 without a reading). A reading with `fix_read` 1 and `fix_fused` 0 is a
/// rejection, logged.
pub const MARKER_COLUMNS: [&str; 3] = ["fix_read", "fix_fused", "fix_nis"];

/// Columns of the beacon ranges (last; only with beacons): whether an epoch reached the controller at the
/// sample (1), and how many of its ranges the EKF fused and rejected (an echo, logged).
pub const BEACON_COLUMNS: [&str; 3] = ["ranges_read", "ranges_fused", "ranges_rejected"];

/// One logged value: a number, or a flag that the CSV writes as 0 or 1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Cell {
    /// A number, in the column's SI unit.
    Real(f64),
    /// A yes or no.
    Flag(bool),
}

impl Cell {
    /// The cell as a number: a flag is 0 or 1.
    pub fn value(self) -> f64 {
        match self {
            Cell::Real(v) => v,
            Cell::Flag(b) => f64::from(u8::from(b)),
        }
    }
}

/// Which column groups a run's log has.
#[derive(Clone, Copy, Debug)]
struct Groups {
    physics: bool,
    estimator: bool,
    ekf: bool,
    markers: bool,
    beacons: bool,
}

impl Groups {
    fn of(run: &Run) -> Groups {
        Groups {
            physics: run.rows.first().is_some_and(|r| r.detail.is_some()),
            estimator: run.scenario.controller.estimator.uses_gyro(),
            ekf: run.scenario.controller.estimator == Estimator::Ekf,
            markers: !run.scenario.controller.marker_map.is_empty(),
            beacons: !run.scenario.controller.beacon_map.is_empty(),
        }
    }
}

/// The columns of `run`'s log, in order: the leading and extra ones, then those of the physics plant, the
/// estimator and the EKF where the run has them.
pub fn columns(run: &Run) -> Vec<&'static str> {
    let g = Groups::of(run);
    let groups: [(&[&'static str], bool); 7] = [
        (&LEADING_COLUMNS, true),
        (&EXTRA_COLUMNS, true),
        (&PHYSICS_COLUMNS, g.physics),
        (&ESTIMATOR_COLUMNS, g.estimator),
        (&EKF_COLUMNS, g.ekf),
        (&MARKER_COLUMNS, g.markers),
        (&BEACON_COLUMNS, g.beacons),
    ];
    groups.iter().filter(|(_, present)| *present).flat_map(|(names, _)| names.iter().copied()).collect()
}

/// The cells of every row of `run`, in the order of [`columns`].
pub fn cells(run: &Run) -> Vec<Vec<Cell>> {
    let g = Groups::of(run);
    run.rows.iter().map(|row| row_cells(g, row)).collect()
}

fn row_cells(g: Groups, row: &Sample) -> Vec<Cell> {
    let c = &row.control;
    let real = Cell::Real;
    let mut out: Vec<Cell> = [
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
    ]
    .map(real)
    .to_vec();
    let drift = row.truth.distance(&c.estimate);
    let heading_drift = row.truth.theta - c.estimate.theta;
    out.extend([Cell::Flag(c.limits.any()), Cell::Flag(c.reference.finished), real(drift), real(heading_drift)]);
    if let (true, Some(t)) = (g.physics, &row.detail) {
        let (r, l) = (&t.wheels.right, &t.wheels.left);
        let physics = [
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
        ];
        out.extend(physics.map(real));
    }
    let variance = |i: usize| c.filter.covariance[i][i];
    if g.estimator {
        let variances = [X, Y, THETA, BIAS, SCALE, RADIUS_RATIO].map(variance);
        out.extend([c.filter.bias, c.filter.scale, c.filter.radius_ratio].into_iter().chain(variances).map(real));
    }
    if g.ekf {
        let i = &c.innovation;
        let nis = i.nis().unwrap_or(0.0);
        let nees = pose_nees(&row.truth, &c.estimate, &c.filter.covariance).unwrap_or(f64::NAN);
        out.extend([real(i.value), real(i.variance), real(nis), Cell::Flag(i.slip_gated), real(nees)]);
        out.extend(
            [c.filter.turn_scale, c.filter.travel_scale, variance(TURN_SCALE), variance(TRAVEL_SCALE)].map(real),
        );
    }
    if g.markers {
        out.extend([Cell::Flag(c.fix.read), Cell::Flag(c.fix.fused), real(c.fix.nis)]);
    }
    if g.beacons {
        let r = &c.ranges;
        out.extend([Cell::Flag(r.read), real(f64::from(r.fused)), real(f64::from(r.rejected))]);
    }
    out
}

/// The CSV text of a run, one row per sample.
pub fn csv(run: &Run) -> String {
    let mut out = String::with_capacity(run.rows.len() * 300);
    out.push_str(&columns(run).join(","));
    out.push('\n');
    for row in cells(run) {
        for (i, cell) in row.iter().enumerate() {
            if i > 0 {
                out.push(',');
            }
            // Shortest text that reads back to the same f64.
            let _ = match cell {
                Cell::Real(v) => write!(out, "{v:?}"),
                Cell::Flag(b) => write!(out, "{}", u8::from(*b)),
            };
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
