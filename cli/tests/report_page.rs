//! report.html in a real browser: a small matrix (with a boundary and kept trajectories), a tune and a
//! calibration are written by `agv`, then `tests/python/report_page.py` opens each page from disk in Debian's
//! headless Chromium through Playwright and works it as a reader would (hover, sort, filter, open a case).
//! Screenshots are kept in target/report-page/. Without `$AGV_PYTHON` (the venv with Playwright, as
//! `cargo xtask test` makes it) and `$AGV_CHROMIUM`, the test says it is skipped.

mod common;
use common::{agv_ok, arg, stderr, with_spec};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The matrix whose page is worked: 24 ideal-plant cells, 2 replicates each, with a boundary search (the file says
/// why each axis).
const SPEC: &str = include_str!("specs/report_page.toml");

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
    let (root, spec) = with_spec("report-page", SPEC);
    let matrix = root.join("matrix");
    agv_ok(&["matrix", arg(&spec), "--out", arg(&matrix), "--keep-trajectories", "failing"]);
    check_in_browser(&python, &chromium, &matrix.join("report.html"), "matrix");
    // The same matrix on a page of 10 cases: its summary and heatmaps only (48 cases in 24 design cells).
    agv_ok(&["matrix", "report", arg(&matrix), "--page-rows", "10"]);
    check_in_browser(&python, &chromium, &matrix.join("report.html"), "matrix-summary");

    std::fs::write(&spec, TUNE).unwrap();
    let tune = root.join("tune");
    agv_ok(&["tune", arg(&spec), "--out", arg(&tune)]);
    check_in_browser(&python, &chromium, &tune.join("report.html"), "tune");

    let scenario = root.join("scenario.toml");
    std::fs::write(&scenario, "plant = \"ideal\"\n[controller]\nhalf_track = 0.118\n").unwrap();
    let calibration = root.join("calibration");
    agv_ok(&["calibrate", "--scenario", arg(&scenario), "--out", arg(&calibration), "--runs", "2"]);
    check_in_browser(&python, &chromium, &calibration.join("report.html"), "calibration");
    std::fs::remove_dir_all(&root).unwrap();
}
