//! `agv matrix`: spec refusals, resume after a kill, jobs-independence, the report and the reproduce command.
//! The library's own planning and search are tested in matrix/tests.

use agv_matrix::ledger::Record;
use agv_matrix::Spec;
use std::path::Path;
use std::process::{Command, Stdio};

mod common;
use common::{agv, arg, temp, with_spec};

fn refusal(text: &str) -> String {
    Spec::from_toml(text).err().unwrap_or_else(|| panic!("accepted:\n{text}")).to_string()
}

#[test]
fn bad_specs_are_refused_naming_the_axis_and_key() {
    let cases = [
        ("[axes]\n\"physics_plant.tire.mu_adhesio\" = { values = [0.3] }", "mu_adhesio"),
        ("[axes]\n\"controller.k2\" = { values = [\"high\"] }", "controller.k2"),
        ("[axes]\n\"controller.k2\" = { range = { start = 1.0, stop = 2.0, num = 0 } }", "num = 0"),
        ("[axes]\n\"controller.k2\" = { range = { start = 1.0, stop = 1.0, num = 3 } }", "empty range"),
        ("[axes]\n\"controller.k2\" = { values = [nan] }", "NaN"),
        ("[axes]\n\"controller.k2\" = { values = [] }", "values is empty"),
        ("[axes]\n\"controller.k2\" = { log_range = { start = 0.0, stop = 2.0, num = 3 } }", "log_range"),
        ("[axes]\n\"controller.k2\" = { values = [1.0], range = { start = 1.0, stop = 2.0, num = 2 } }", "exactly one"),
        ("[axes]\n\"nothing.here\" = { values = [1.0] }", "nothing"),
        ("[axes]\n\"stop_time.x\" = { values = [1.0] }", "stop_time"),
        ("[[linked]]\nkeys = [\"controller.k1\", \"controller.k2\"]\nvalues = [[1.0]]", "linked[0]"),
        ("desing = \"full\"", "desing"),
        ("design = \"sobol\"", "samples"),
        ("[criteria]\nfinal_goal_distanse = 0.1", "final_goal_distanse"),
        ("[base]\nplant = \"wooden\"", "[base]"),
        ("[boundary]\naxis = \"controller.k9\"\nlo = 0.1\nhi = 1.0\ntolerance = 0.01", "controller.k9"),
        ("[boundary]\naxis = \"controller.k2\"\nlo = 1.0\nhi = 0.1\ntolerance = 0.01", "lo < hi"),
    ];
    for (text, named) in cases {
        let message = refusal(text);
        assert!(message.contains(named), "{text:?}: {message:?} does not name {named:?}");
    }
    // Through the program: exit code 2, nothing run.
    let dir = temp("refused");
    let spec = dir.join("bad.toml");
    std::fs::write(&spec, cases[0].0).unwrap();
    let out = agv(&["matrix", arg(&spec), "--out", dir.join("out").to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("mu_adhesio"));
    assert!(!dir.join("out/results.jsonl").exists());
}

#[test]
fn print_default_prints_the_default_spec() {
    let printed = agv(&["matrix", "--print-default"]);
    assert_eq!(String::from_utf8_lossy(&printed.stdout), agv_matrix::spec::DEFAULT_SPEC);
}

/// A matrix of 24 short physics cases with a boundary search, refused and diverged cases among them.
const RESUMABLE: &str = r#"
[base]
plant = "physics"
stop_time = 6.0
initial_pose = { y = 0.01 }
[axes]
"controller.reference_speed" = { values = [0.05, 0.1] }
[[linked]]
keys = ["physics_plant.tire.mu_adhesion", "physics_plant.tire.mu_slide"]
values = [[0.2, 0.15], [0.5, 0.375], [0.8, 0.6]]
[[linked]]
keys = ["physics_plant.body.payload_mass", "physics_plant.body.payload_x"]
values = [[0.0, 0.08], [20.0, 0.1], [30.0, 1.5]]
[criteria]
max_lateral_error = 0.011
final_goal_distance = inf
[boundary]
axis = "controller.k2"
lo = 100.0
hi = 8000.0
tolerance = 400.0
"#;

fn read(dir: &Path, file: &str) -> Vec<u8> {
    std::fs::read(dir.join(file)).unwrap_or_else(|e| panic!("{}/{file}: {e}", dir.display()))
}

fn ledger_lines(dir: &Path) -> Vec<String> {
    String::from_utf8(read(dir, "results.jsonl")).unwrap().lines().map(String::from).collect()
}

#[test]
fn a_killed_run_resumes_to_the_same_bytes_as_one_run_whatever_the_jobs() {
    let (root, spec) = with_spec("resume", RESUMABLE);
    let (whole, killed) = (root.join("whole"), root.join("killed"));
    let out = agv(&["matrix", arg(&spec), "--out", arg(&whole), "--jobs", "2", "--keep-trajectories", "failing"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));

    // One job, killed (SIGKILL) once the ledger holds a few cases.
    let mut child = Command::new(env!("CARGO_BIN_EXE_agv"))
        .args(["matrix", arg(&spec), "--out", arg(&killed), "--jobs", "1"])
        .args(["--keep-trajectories", "failing"])
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(60);
    while std::fs::read_to_string(killed.join("results.jsonl")).map_or(0, |t| t.lines().count()) < 4 {
        assert!(std::time::Instant::now() < deadline, "the matrix wrote no ledger lines");
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let before = ledger_lines(&killed).len();
    assert!(before < ledger_lines(&whole).len(), "killed after {before} cases: too late to test a resume");
    // A torn last line, as a kill mid-write leaves it, is dropped.
    let mut torn = read(&killed, "results.jsonl");
    torn.extend_from_slice(b"{\"hash\":\"0123");
    std::fs::write(killed.join("results.jsonl"), torn).unwrap();
    let keep = ["--keep-trajectories", "failing"];
    let out = agv(&[&["matrix", arg(&spec), "--out", arg(&killed), "--jobs", "1"], &keep[..]].concat());
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));

    // report.html embeds the kept trajectories, which both runs keep.
    for file in ["cases.csv", "summary.json", "report.md", "report.html"] {
        assert!(
            read(&whole, file) == read(&killed, file),
            "{file} differs between the whole run (2 jobs) and the killed and resumed one (1 job)"
        );
    }
    let mut hashes: Vec<String> =
        ledger_lines(&killed).iter().map(|l| serde_json::from_str::<Record>(l).unwrap().hash).collect();
    let total = hashes.len();
    hashes.sort();
    hashes.dedup();
    assert_eq!(hashes.len(), total, "a case ran twice");
    assert_eq!(total, ledger_lines(&whole).len());

    // A third run finds everything in the ledger and runs nothing.
    let out = agv(&["matrix", arg(&spec), "--out", arg(&killed)]);
    assert!(String::from_utf8_lossy(&out.stderr).contains("0 to run"));
    assert_eq!(ledger_lines(&killed).len(), total);
    // Another spec in the same folder is refused, unless forced.
    let other = root.join("other.toml");
    std::fs::write(&other, RESUMABLE.replace("stop_time = 6.0", "stop_time = 5.0")).unwrap();
    let out = agv(&["matrix", arg(&other), "--out", arg(&killed)]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--force"));

    check_report(&whole);
}

/// The files of the resumable matrix: statuses, report sections, heatmaps, and a failing case's scenario file
/// that `agv simulate` reproduces to the bit.
fn check_report(dir: &Path) {
    let csv = String::from_utf8(read(dir, "cases.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    for column in [
        "id",
        "hash",
        "physics_plant.tire.mu_adhesion",
        "controller.k2",
        "final_goal_distance",
        "max_lateral_error",
        "rms_lateral_error",
        "final_position_drift",
        "limit_active_share",
        "status",
        "pass",
        "failed_criteria",
    ] {
        assert!(header.contains(&column), "cases.csv lacks {column}");
    }
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let rows: Vec<Vec<&str>> = csv.lines().skip(1).map(|l| l.split(',').collect()).collect();
    // The 1.5 m payload offset tips the robot: refused with the message, and the matrix went on.
    let refused: Vec<_> = rows.iter().filter(|r| r[col("status")] == "refused" && r[0].starts_with('c')).collect();
    assert_eq!(refused.len(), 6);
    assert!(refused.iter().all(|r| r[col("pass")] == "false" && r[col("failed_criteria")] == "refused"));
    assert!(csv.contains("would tip"));
    let failing = rows
        .iter()
        .find(|r| r[col("status")] == "ok" && r[col("pass")] == "false" && r[0].starts_with('c'))
        .expect("a failing ok case");
    assert!(failing[col("failed_criteria")].contains("max_lateral_error"));

    let report = String::from_utf8(read(dir, "report.md")).unwrap();
    for section in [
        "## Criteria",
        "## Pass rate per axis value",
        "## Worst cases",
        "## Failure boundary",
        "## Failing cases",
        "## Heatmaps",
        "## Spec",
    ] {
        assert!(report.contains(section), "report.md lacks {section}");
    }
    let summary: serde_json::Value = serde_json::from_slice(&read(dir, "summary.json")).unwrap();
    assert_eq!(summary["cases"], 18);
    assert_eq!(summary["refused"], 6);
    assert_eq!(summary["boundary"].as_array().unwrap().len(), 18, "one boundary per cell of the three axes");
    let heatmaps: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .flatten()
        .filter(|e| e.file_name().to_string_lossy().starts_with("heatmap_"))
        .collect();
    assert_eq!(heatmaps.len(), 3, "one heatmap per pair of 3 axes");
    for h in &heatmaps {
        assert_eq!(&std::fs::read(h.path()).unwrap()[1..4], b"PNG");
    }
    let id = failing[0];
    assert!(dir.join(format!("trajectories/{id}.csv")).exists(), "--keep-trajectories failing kept {id}");
    // The reproduce command of the report gives the same metric to the bit.
    let sim = dir.join("repro");
    let out = Command::new(env!("CARGO_BIN_EXE_agv"))
        .current_dir(dir)
        .args(["simulate", "--scenario", &format!("cases/{id}.toml"), "--out", arg(&sim), "--no-plots"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let simulated: serde_json::Value = serde_json::from_slice(&read(&sim, "summary.json")).unwrap();
    assert_eq!(
        simulated["final_goal_distance"].as_f64().unwrap().to_string(),
        failing[col("final_goal_distance")].parse::<f64>().unwrap().to_string()
    );
    check_case_command(dir, &rows, &col);
    check_page_data(dir, rows.len(), id);
}

/// `agv matrix case DIR ID` of a case (from the spec and ledger, not from its scenario file) gives its metric to
/// the bit; an unknown id is refused with exit code 2.
fn check_case_command(dir: &Path, rows: &[Vec<&str>], col: &dyn Fn(&str) -> usize) {
    let passing = rows.iter().rev().find(|r| r[col("status")] == "ok" && r[0].starts_with('c')).expect("an ok case");
    let _ = std::fs::remove_file(dir.join(format!("cases/{}.toml", passing[0])));
    let out = agv(&["matrix", "case", arg(dir), passing[0]]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let scenario = dir.join("passing.toml");
    std::fs::write(&scenario, &out.stdout).unwrap();
    let sim = dir.join("repro-passing");
    let out = agv(&["simulate", "--scenario", arg(&scenario), "--out", arg(&sim), "--no-plots"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let simulated: serde_json::Value = serde_json::from_slice(&read(&sim, "summary.json")).unwrap();
    assert_eq!(
        simulated["final_goal_distance"].as_f64().unwrap().to_string(),
        passing[col("final_goal_distance")].parse::<f64>().unwrap().to_string()
    );
    let out = agv(&["matrix", "case", arg(dir), "c9999"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no case c9999"));
}

/// report.html holds every row of cases.csv and the kept trajectory of a failing case.
fn check_page_data(dir: &Path, rows: usize, failing: &str) {
    let page = String::from_utf8(read(dir, "report.html")).unwrap();
    let marker = r#"<script type="application/json" id="agv-data">"#;
    let start = page.find(marker).expect("the data script") + marker.len();
    let end = start + page[start..].find("</script>").unwrap();
    let data: serde_json::Value = serde_json::from_str(&page[start..end]).unwrap();
    assert_eq!(data["rows"].as_array().unwrap().len(), rows);
    assert_eq!(data["axes"].as_array().unwrap().len(), 3);
    let trajectory = data["trajectories"][failing].as_array().expect("the failing case's trajectory");
    assert_eq!(trajectory.len(), data["trajectory_columns"].as_array().unwrap().len());
    assert!(trajectory[0].as_array().unwrap().len() > 10);
}

#[test]
fn the_ekf_consistency_is_a_metric_and_undefined_for_the_other_estimators() {
    let text = r#"
[base]
plant = "physics"
stop_time = 12.0
[axes]
"controller.estimator" = { values = ["encoders", "ekf"] }
[criteria]
mean_nees = 1e9
"#;
    let (dir, spec) = with_spec("consistency_metric", text);
    let out = dir.join("out");
    let run = agv(&["matrix", arg(&spec), "--out", arg(&out)]);
    assert!(run.status.success(), "{}", common::stderr(&run));
    let mut reader = csv::Reader::from_path(out.join("cases.csv")).unwrap();
    let header = reader.headers().unwrap().clone();
    let column = |name: &str| header.iter().position(|h| h == name).unwrap();
    let (nees, nis, estimator, failed) =
        (column("mean_nees"), column("mean_nis"), column("controller.estimator"), column("failed_criteria"));
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    assert_eq!(rows.len(), 2);
    for row in &rows {
        if &row[estimator] == "ekf" {
            // Defined and positive, so the loose bound holds (the 12 s run fails only its goal distance).
            let (a, b): (f64, f64) = (row[nees].parse().unwrap(), row[nis].parse().unwrap());
            assert!(a > 0.0 && a.is_finite() && b > 0.0 && b.is_finite(), "{row:?}");
            assert!(!row[failed].contains("mean_nees"), "{row:?}");
        } else {
            // The encoders have no covariance: undefined, and a criterion on it fails.
            assert!(row[nees].parse::<f64>().unwrap().is_nan() && row[nis].parse::<f64>().unwrap().is_nan());
            assert!(row[failed].contains("mean_nees"), "{row:?}");
        }
    }
    // The ledger keeps it as null and reads it back: a resume runs nothing again and writes the same table.
    let before = std::fs::read(out.join("cases.csv")).unwrap();
    let again = agv(&["matrix", arg(&spec), "--out", arg(&out)]);
    assert!(again.status.success(), "{}", common::stderr(&again));
    assert_eq!(std::fs::read(out.join("cases.csv")).unwrap(), before);
}
