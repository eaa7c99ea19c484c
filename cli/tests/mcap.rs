//! `agv simulate --mcap` and `agv matrix --mcap`: the MCAP log read back by the Python `mcap` reader
//! (`tests/python/mcap_check.py`, in the venv that `cargo xtask test` makes) against trajectory.csv: the topics,
//! one message per sample, rising timestamps and every value equal. Without `$AGV_PYTHON` it says it is skipped.

mod common;
use common::{agv_ok, arg, stderr, temp};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The physics plant with the EKF on a wet patch, shortened: every topic has messages.
const SCENARIO: &str = r#"
plant = "physics"
stop_time = 12.0
[controller]
estimator = "ekf"
standstill_time = 1.0
[physics_plant.gyro]
grade = "adis16448"
[[physics_plant.zones]]
shape = { circle = { x = 0.1, y = 0.0, radius = 0.1 } }
mu_adhesion = 0.2
mu_slide = 0.15
"#;

fn python() -> Option<PathBuf> {
    match std::env::var_os("AGV_PYTHON").map(PathBuf::from) {
        Some(p) if p.exists() => Some(p),
        _ => {
            common::required::missing("$AGV_PYTHON names no venv with the mcap reader (`cargo xtask test` sets it)");
            None
        }
    }
}

/// Runs the reader on `mcap` against `csv`; `physics` and `ekf` say which topics the run must have.
fn check(python: &Path, mcap: &Path, csv: &Path, groups: &[&str]) -> String {
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/python/mcap_check.py");
    let out = Command::new(python).arg(script).args([mcap, csv]).args(groups).output().unwrap();
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(out.status.success(), "mcap_check.py failed:\n{text}\n{}", stderr(&out));
    text
}

#[test]
fn simulate_writes_an_mcap_log_equal_to_its_csv() {
    let Some(python) = python() else { return };
    let dir = temp("mcap-simulate");
    let scenario = dir.join("scenario.toml");
    std::fs::write(&scenario, SCENARIO).unwrap();
    let (out, mcap) = (dir.join("out"), dir.join("run.mcap"));
    let args = ["simulate", "--scenario", arg(&scenario), "--no-plots", "--out", arg(&out)];
    agv_ok(&[&args[..], &["--mcap", arg(&mcap)]].concat());
    let report = check(&python, &mcap, &out.join("trajectory.csv"), &["physics", "estimator", "ekf"]);
    assert!(report.contains("/ekf 121 messages"), "{report}");
    // The same run gives the same bytes.
    let again = dir.join("again.mcap");
    agv_ok(&[&args[..], &["--mcap", arg(&again)]].concat());
    assert!(std::fs::read(&mcap).unwrap() == std::fs::read(&again).unwrap(), "two runs, two MCAP files");
}

#[test]
fn a_matrix_keeps_its_trajectories_as_mcap() {
    let Some(python) = python() else { return };
    let dir = temp("mcap-matrix");
    let spec = dir.join("spec.toml");
    std::fs::write(&spec, "[base]\nplant = \"ideal\"\n[axes]\n\"controller.k2\" = { values = [1000.0, 4000.0] }\n")
        .unwrap();
    let out = dir.join("m");
    let args = ["matrix", arg(&spec), "--out", arg(&out), "--keep-trajectories", "all"];
    agv_ok(&[&args[..], &["--mcap"]].concat());
    let kept = out.join("trajectories");
    let mut checked = 0;
    for entry in std::fs::read_dir(&kept).unwrap() {
        let csv = entry.unwrap().path();
        if csv.extension().is_some_and(|e| e == "csv") {
            check(&python, &csv.with_extension("mcap"), &csv, &[]);
            checked += 1;
        }
    }
    assert_eq!(checked, 2, "one MCAP file per kept trajectory");
}
