//! report.html in a real browser: a small matrix (with a boundary and kept trajectories), a tune and a
//! calibration are written by `agv`, then `tests/python/report_page.py` opens each page from disk in Debian's
//! headless Chromium through Playwright and works it as a reader would (hover, sort, filter, open a case).
//! Screenshots are kept in target/report-page/. Without `$AGV_PYTHON` (the venv with Playwright, as
//! `cargo xtask test` makes it) and `$AGV_CHROMIUM`, the test says it is skipped.

mod common;
use common::{agv, stderr, temp};
use std::path::{Path, PathBuf};
use std::process::Command;

/// Twenty-four ideal-plant cells over estimator, k2, the plant's wheel radius and the floor (a linked axis with a long
/// name, which the ideal plant does not feel), with a boundary search on the radius: some fail, so trajectories are
/// kept.
const SPEC: &str = r#"
replicates = 2
[base]
plant = "ideal"
[axes]
"controller.estimator" = { values = ["encoders", "ekf"] }
"controller.k2" = { values = [500.0, 4000.0] }
"ideal_plant.wheel_radius" = { values = [0.051, 0.0512, 0.0515] }
# A linked axis's name is long: its pass-rate table must still fit its column.
[[linked]]
keys = ["physics_plant.tire.mu_adhesion", "physics_plant.tire.mu_slide"]
values = [[0.8, 0.6], [0.3, 0.22]]
[criteria]
final_goal_distance = 0.01
final_position_drift = 0.01
[boundary]
axis = "ideal_plant.wheel_radius"
lo = 0.051
hi = 0.053
tolerance = 0.0002
"#;

const TUNE: &str = r#"
[base]
plant = "ideal"
initial_pose = { y = 0.02 }
[axes]
"controller.reference_speed" = { values = [0.05, 0.1] }
[tune]
bounds = { "controller.k2" = [100.0, 10000.0], "controller.k3" = [0.5, 10.0] }
seed = 1
budget = 4
"#;

fn browser() -> Option<(PathBuf, PathBuf)> {
    let python = std::env::var_os("AGV_PYTHON").map(PathBuf::from);
    let chromium = std::env::var_os("AGV_CHROMIUM").map(PathBuf::from);
    match (python, chromium) {
        (Some(p), Some(c)) if p.exists() && c.exists() => Some((p, c)),
        _ => {
            common::required::missing(
                "$AGV_PYTHON and $AGV_CHROMIUM name no Playwright venv and Chromium (`cargo xtask test` sets them)",
            );
            None
        }
    }
}

fn check_in_browser(python: &Path, chromium: &Path, page: &Path, name: &str) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
    let shots = root.join("target").join("report-page").join(name);
    let out = Command::new(python)
        .arg(root.join("tests/python/report_page.py"))
        .args([page, &shots, chromium])
        .output()
        .unwrap();
    let log = format!("{}{}", String::from_utf8_lossy(&out.stdout), stderr(&out));
    assert!(out.status.success(), "{name}: {log}");
    assert!(log.contains("report page ok"), "{name}: {log}");
}

#[test]
fn the_reports_work_in_headless_chromium() {
    let Some((python, chromium)) = browser() else { return };
    let root = temp("report-page");
    let spec = root.join("spec.toml");
    std::fs::write(&spec, SPEC).unwrap();
    let matrix = root.join("matrix");
    let out =
        agv(&["matrix", spec.to_str().unwrap(), "--out", matrix.to_str().unwrap(), "--keep-trajectories", "failing"]);
    assert!(out.status.success(), "{}", stderr(&out));
    check_in_browser(&python, &chromium, &matrix.join("report.html"), "matrix");

    std::fs::write(&spec, TUNE).unwrap();
    let tune = root.join("tune");
    let out = agv(&["tune", spec.to_str().unwrap(), "--out", tune.to_str().unwrap()]);
    assert!(out.status.success(), "{}", stderr(&out));
    check_in_browser(&python, &chromium, &tune.join("report.html"), "tune");

    let scenario = root.join("scenario.toml");
    std::fs::write(&scenario, "plant = \"ideal\"\n[controller]\nhalf_track = 0.118\n").unwrap();
    let calibration = root.join("calibration");
    let out = agv(&[
        "calibrate",
        "--scenario",
        scenario.to_str().unwrap(),
        "--out",
        calibration.to_str().unwrap(),
        "--runs",
        "2",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    check_in_browser(&python, &chromium, &calibration.join("report.html"), "calibration");
    std::fs::remove_dir_all(&root).unwrap();
}
