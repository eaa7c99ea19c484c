//! The plots of `agv simulate`: the figures a reader of the paper recognises (the path, the tracking errors of
//! Fig. 7, the wheel speeds of Fig. 8, the estimated position of Fig. 9) and the drift, runs compared, and the
//! EKF's Monte Carlo consistency.

use crate::chart::{draw, Panel, PlotError, Series, ESTIMATE, FOURTH, REFERENCE, SECOND, TRUTH};
use agv_controller::tracking::TrackingError;
use agv_sim::Run;
use plotters::style::RGBColor;
use std::path::Path;

fn series(run: &Run, label: &'static str, color: RGBColor, f: impl Fn(&agv_sim::Sample) -> (f64, f64)) -> Series {
    Series { label, color, points: run.rows.iter().map(f).collect() }
}

/// Writes path.png, tracking_errors.png, wheel_speeds.png, estimated_position.png and drift.png into `dir`.
pub fn write_all(dir: &Path, run: &Run) -> Result<(), PlotError> {
    let path = Panel {
        title: "Path: reference, true, estimated",
        x_label: "x (m)",
        y_label: "y (m)",
        series: vec![
            series(run, "reference", REFERENCE, |r| (r.control.reference.pose.x, r.control.reference.pose.y)),
            series(run, "true", TRUTH, |r| (r.truth.x, r.truth.y)),
            series(run, "estimated (odometry)", ESTIMATE, |r| (r.control.estimate.x, r.control.estimate.y)),
        ],
    };
    draw(&dir.join("path.png"), (800, 800), &[path], true)?;

    let t = |r: &agv_sim::Sample| r.control.time;
    let errors = [
        ("Tangential error e1", "e1 (mm)", 1000.0, 0usize),
        ("Lateral error e2", "e2 (mm)", 1000.0, 1),
        ("Heading error e3", "e3 (mrad)", 1000.0, 2),
    ]
    .map(|(title, y_label, scale, which)| Panel {
        title,
        x_label: "t (s)",
        y_label,
        // What the controller sees (its estimate) and where the robot truly is, against the same reference.
        series: vec![
            series(run, "estimate vs reference (what the controller sees)", ESTIMATE, move |r| {
                let e = &r.control.error;
                (t(r), scale * [e.tangential, e.lateral, e.heading][which])
            }),
            series(run, "truth vs reference", TRUTH, move |r| {
                let e = TrackingError::between(&r.truth, &r.control.reference.pose);
                (t(r), scale * [e.tangential, e.lateral, e.heading][which])
            }),
        ],
    });
    draw(&dir.join("tracking_errors.png"), (900, 1000), &errors, false)?;

    let wheels = Panel {
        title: "Wheel angular velocity commands (eq. 4)",
        x_label: "t (s)",
        y_label: "rad/s",
        series: vec![
            series(run, "right wheel", TRUTH, |r| (t(r), r.control.wheel_commands.right)),
            series(run, "left wheel", ESTIMATE, |r| (t(r), r.control.wheel_commands.left)),
        ],
    };
    draw(&dir.join("wheel_speeds.png"), (900, 500), &[wheels], false)?;

    // Fig. 9: each coordinate of the reference, the estimate and the truth.
    let position = [("Estimated position x", "x (m)", 0usize), ("Estimated position y", "y (m)", 1)].map(
        |(title, y_label, coordinate)| {
            let of = move |p: &agv_core::Pose| [p.x, p.y][coordinate];
            Panel {
                title,
                x_label: "t (s)",
                y_label,
                series: vec![
                    series(run, "reference", REFERENCE, move |r| (t(r), of(&r.control.reference.pose))),
                    series(run, "estimated", ESTIMATE, move |r| (t(r), of(&r.control.estimate))),
                    series(run, "true", SECOND, move |r| (t(r), of(&r.truth))),
                ],
            }
        },
    );
    draw(&dir.join("estimated_position.png"), (900, 800), &position, false)?;

    let drift = [
        Panel {
            title: "Odometry drift: |true - estimated position|",
            x_label: "t (s)",
            y_label: "mm",
            series: vec![series(run, "position drift", ESTIMATE, |r| {
                (t(r), 1e3 * r.truth.distance(&r.control.estimate))
            })],
        },
        Panel {
            title: "Odometry drift: true - estimated heading",
            x_label: "t (s)",
            y_label: "mrad",
            series: vec![series(run, "heading drift", ESTIMATE, |r| {
                (t(r), 1e3 * (r.truth.theta - r.control.estimate.theta))
            })],
        },
    ];
    draw(&dir.join("drift.png"), (900, 700), &drift, false)
}

/// What a comparison's drift is drawn against.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Against {
    /// Time on the path (s).
    Time,
    /// Distance truly travelled (m).
    Distance,
}

/// Draws into `file` the position drift of several runs of one scenario against time on the path (each run's
/// gyro standstill taken off, so that the lines align) or against the distance travelled.
pub fn compared_drift(
    file: &Path,
    title: &'static str,
    runs: &[(&'static str, Run)],
    against: Against,
) -> Result<(), PlotError> {
    const COLORS: [RGBColor; 4] = [TRUTH, ESTIMATE, SECOND, FOURTH];
    let series = runs
        .iter()
        .zip(COLORS.iter().cycle())
        .map(|((label, run), color)| {
            let delay = run.scenario.controller.path_delay();
            let (mut travelled, mut last) = (0.0, run.rows[0].truth);
            let points = run
                .rows
                .iter()
                .filter_map(|r| {
                    travelled += last.distance(&r.truth);
                    last = r.truth;
                    let x = if against == Against::Time { r.control.time - delay } else { travelled };
                    (r.control.time >= delay).then(|| (x, 1e3 * r.truth.distance(&r.control.estimate)))
                })
                .collect();
            Series { label, color: *color, points }
        })
        .collect();
    let x_label = if against == Against::Time { "t on the path (s)" } else { "distance travelled (m)" };
    let panel = Panel { title, x_label, y_label: "mm", series };
    draw(file, (900, 500), &[panel], false)
}

/// Draws the ensemble's mean NEES and NIS against time on the path, each between the lines of its 95 % band,
/// into `file`.
pub fn consistency(file: &Path, ensemble: &agv_sim::ensemble::Ensemble) -> Result<(), PlotError> {
    let ((nees_lo, nees_hi), (nis_lo, nis_hi)) = ensemble.bands();
    let line = |f: &dyn Fn(&agv_sim::ensemble::EnsembleSample) -> f64| -> Vec<(f64, f64)> {
        ensemble.samples.iter().map(|s| (s.time, f(s))).collect()
    };
    let panel = |title, mean: Vec<(f64, f64)>, (lo, hi): (f64, f64)| Panel {
        title,
        x_label: "t on the path (s)",
        y_label: "mean over the draws",
        series: vec![
            Series { label: "mean", color: TRUTH, points: mean },
            Series { label: "95 % band", color: REFERENCE, points: line(&|_| lo) },
            Series { label: "", color: REFERENCE, points: line(&|_| hi) },
        ],
    };
    let panels = [
        panel("Pose NEES (3 dof)", line(&|s| s.mean_nees), (nees_lo, nees_hi)),
        panel("Gyro NIS (1 dof)", line(&|s| s.mean_nis), (nis_lo, nis_hi)),
    ];
    draw(file, (900, 700), &panels, false)
}
