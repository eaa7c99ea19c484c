//! Replicates and solution verification: `replicates = N` runs each cell N times (perturbed, deterministic,
//! resumable), cells.csv gives each cell's pass probability, the boundary search passes a value on a share of
//! its replicates, and `agv matrix verify` reruns the spec at a half and a quarter of the physics step.

use agv_matrix::{plan, Spec};
use std::path::Path;

mod common;
use common::{agv, agv_ok, arg, stderr, temp, with_spec};

/// The rows of a CSV file as maps from column name to text.
fn rows(path: &Path) -> Vec<std::collections::HashMap<String, String>> {
    let mut reader = csv::Reader::from_path(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let header: Vec<String> = reader.headers().unwrap().iter().map(String::from).collect();
    reader.records().map(|r| header.iter().cloned().zip(r.unwrap().iter().map(String::from)).collect()).collect()
}

/// Two cells of the ideal plant, short, with a criterion on the start offset's trace (max lateral error) that
/// splits the replicates of the first cell.
const SPEC: &str = r#"
replicates = 4
replicate_offset = 0.001
[base]
plant = "ideal"
stop_time = 3.0
[axes]
"controller.reference_speed" = { values = [0.05, 0.1] }
[criteria]
max_lateral_error = 0.0006
final_goal_distance = inf
final_heading_error = inf
final_position_drift = inf
"#;

#[test]
fn each_cell_runs_its_replicates_and_reports_its_pass_probability() {
    let spec = Spec::from_toml(SPEC).unwrap();
    let cases = plan(&spec).unwrap();
    let ids: Vec<&str> = cases.iter().map(|c| c.id.as_str()).collect();
    assert_eq!(ids, ["c0000", "c0000r1", "c0000r2", "c0000r3", "c0001", "c0001r1", "c0001r2", "c0001r3"]);
    // Replicate 0 is the case without replicates, to the hash; the others start elsewhere, each its own.
    let single = plan(&Spec::from_toml(&SPEC.replace("replicates = 4", "replicates = 1")).unwrap()).unwrap();
    assert_eq!(cases[0].hash, single[0].hash);
    assert_eq!(cases[4].hash, single[1].hash);
    let starts: Vec<_> = cases[..4].iter().map(|c| c.scenario.ideal_plant.initial_pose).collect();
    assert!(starts.windows(2).all(|w| w[0] != w[1]), "{starts:?}");
    assert!(starts.iter().all(|p| p.x.abs() <= 1e-3 && p.y.abs() <= 1e-3));
    // The same replicate draws alike in both cells (common random numbers).
    assert_eq!(cases[1].scenario.ideal_plant.initial_pose, cases[5].scenario.ideal_plant.initial_pose);

    let (dir, spec_file) = with_spec("replicates", SPEC);
    let out = dir.join("out");
    agv_ok(&["matrix", arg(&spec_file), "--out", arg(&out), "--jobs", "2"]);
    let case_rows = rows(&out.join("cases.csv"));
    let cell_rows = rows(&out.join("cells.csv"));
    assert_eq!((case_rows.len(), cell_rows.len()), (8, 2));
    for (cell, chunk) in cell_rows.iter().zip(case_rows.chunks(4)) {
        let passed = chunk.iter().filter(|r| r["pass"] == "true").count();
        assert_eq!(cell["replicates"], "4");
        assert_eq!(cell["passed"], passed.to_string());
        let p: f64 = cell["pass_probability"].parse().unwrap();
        assert_eq!(p, passed as f64 / 4.0);
        let (lo, hi): (f64, f64) = (cell["wilson_low"].parse().unwrap(), cell["wilson_high"].parse().unwrap());
        assert!(lo <= p && p <= hi && lo >= 0.0 && hi <= 1.0, "{cell:?}");
        // The median of the criterion's metric lies within the replicates' values.
        let values: Vec<f64> = chunk.iter().map(|r| r["max_lateral_error"].parse().unwrap()).collect();
        let median: f64 = cell["max_lateral_error_median"].parse().unwrap();
        let (min, max) = values.iter().fold((f64::INFINITY, 0.0f64), |(a, b), &v| (a.min(v), b.max(v)));
        assert!(min <= median && median <= max, "{median} outside {values:?}");
    }
    let mixed = cell_rows.iter().filter(|c| c["passed"] != "0" && c["passed"] != "4").count();
    let summary: serde_json::Value = serde_json::from_slice(&std::fs::read(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["replicates"]["cells"], 2);
    assert_eq!(summary["replicates"]["mixed_cells"], mixed);
    assert!(mixed >= 1, "the offset of up to 1 mm splits a cell's verdicts: {cell_rows:?}");
    // Run again: everything is in the ledger, and the report is the same to the byte.
    let before = std::fs::read(out.join("cells.csv")).unwrap();
    let again = agv(&["matrix", arg(&spec_file), "--out", arg(&out), "--jobs", "1"]);
    assert!(stderr(&again).contains("0 to run"), "{}", stderr(&again));
    assert_eq!(std::fs::read(out.join("cells.csv")).unwrap(), before);
}

#[test]
fn bad_replicate_settings_are_refused_by_name() {
    for (text, named) in [
        ("replicates = 0", "replicates"),
        ("replicate_offset = -1e-6", "replicate_offset"),
        ("replicate_offset = nan", "replicate_offset"),
        ("physics_step_divisor = 0", "physics_step_divisor"),
        ("[boundary]\naxis = \"controller.k2\"\nlo = 1.0\nhi = 2.0\ntolerance = 0.1\nprobability = 1.5", "probability"),
    ] {
        let message = Spec::from_toml(text).err().unwrap_or_else(|| panic!("accepted {text}")).to_string();
        assert!(message.contains(named), "{text}: {message}");
    }
}

#[test]
fn the_boundary_search_passes_a_value_on_its_share_of_replicates() {
    // The criterion splits the replicates whatever the speed: replicate 0 (no offset) passes, some others start
    // beyond the bound. At a level of 0.25 one passing replicate of four is enough, at 1.0 all must pass.
    let text = |p: f64| {
        format!(
            "{SPEC}\n[boundary]\naxis = \"controller.reference_speed\"\nlo = 0.02\nhi = 0.2\ntolerance = \
                0.01\nprobability = {p}\n"
        )
        .replace("[axes]\n\"controller.reference_speed\" = { values = [0.05, 0.1] }", "")
    };
    let dir = temp("replicates-boundary");
    let mut found = Vec::new();
    for p in [0.25, 1.0] {
        let spec_file = dir.join(format!("spec-{p}.toml"));
        std::fs::write(&spec_file, text(p)).unwrap();
        let out = dir.join(format!("out-{p}"));
        agv_ok(&["matrix", arg(&spec_file), "--out", arg(&out)]);
        let summary: serde_json::Value =
            serde_json::from_slice(&std::fs::read(out.join("summary.json")).unwrap()).unwrap();
        found.push(summary["boundary"][0]["bracket"].clone());
        // Every probe ran its four replicates.
        let boundary_rows = rows(&out.join("cases.csv")).into_iter().filter(|r| r["id"].starts_with('b')).count();
        assert_eq!(boundary_rows % 4, 0, "{boundary_rows}");
    }
    assert_ne!(found[0], found[1], "the level of probability changes the boundary: {found:?}");
}

#[test]
fn verify_reruns_the_spec_at_a_half_and_a_quarter_of_the_physics_step() {
    let text = r#"
replicates = 2
[base]
plant = "physics"
stop_time = 4.0
[axes]
"physics_plant.tire.mu_adhesion" = { values = [0.8] }
"#;
    let (dir, spec_file) = with_spec("verify", text);
    let out = dir.join("out");
    let run = agv_ok(&["matrix", "verify", arg(&spec_file), "--out", arg(&out)]);
    let printed = String::from_utf8_lossy(&run.stdout);
    assert!(printed.contains("# Solution verification") && printed.contains("verdicts unlike h/4"), "{printed}");
    assert!(printed.contains("decided verdicts unlike h/4"), "{printed}");
    for (d, step) in [(1, 1e-3), (2, 5e-4), (4, 2.5e-4)] {
        let scenario = std::fs::read_to_string(out.join(format!("step-{d}/spec.toml"))).unwrap();
        let spec = Spec::from_toml(&scenario).unwrap();
        let case = &plan(&spec).unwrap()[0];
        assert_eq!(case.scenario.physics_plant.physics_step, step, "step-{d}");
    }
    let compared = rows(&out.join("verify.csv"));
    assert_eq!(compared.len(), 2);
    for row in &compared {
        // The change is the step's value against the finest's, as the three columns give them.
        let (h, fine): (f64, f64) =
            (row["final_goal_distance_step1"].parse().unwrap(), row["final_goal_distance_step4"].parse().unwrap());
        let change: f64 = row["final_goal_distance_change"].parse().unwrap();
        assert!((change - (h - fine) / fine).abs() < 1e-12, "{row:?}");
        assert_ne!(h, fine, "a finer step is another run");
    }
    assert_eq!(rows(&out.join("verify-cells.csv")).len(), 1);
    // The cell's median change, resolved against 2 %: of the two replicates' medians (their means).
    let medians = rows(&out.join("verify-medians.csv"));
    let goal: Vec<_> = medians.iter().filter(|r| r["metric"] == "final_goal_distance").collect();
    assert_eq!(goal.len(), 2, "{medians:?}");
    let median_at = |step: &str| -> f64 {
        compared.iter().map(|r| r[&format!("final_goal_distance_{step}")].parse::<f64>().unwrap()).sum::<f64>() / 2.0
    };
    let expected = (median_at("step1") - median_at("step4")) / median_at("step4");
    let h = goal.iter().find(|r| r["step_divisor"] == "1").unwrap();
    let (change, low, high): (f64, f64, f64) =
        (h["median_change"].parse().unwrap(), h["change_low"].parse().unwrap(), h["change_high"].parse().unwrap());
    assert!((change - expected).abs() < 1e-12 && low <= high, "{h:?} against {expected}");
    assert!(["converged", "changed", "unresolved"].contains(&h["resolution"].as_str()), "{h:?}");
    assert!(printed.contains("final_goal_distance: converged / changed / unresolved"), "{printed}");
    // The distributions' Kolmogorov-Smirnov distance, and its 5 % critical value for two samples of 2.
    let (distance, critical): (f64, f64) = (h["ks_distance"].parse().unwrap(), h["ks_critical"].parse().unwrap());
    assert!([0.0, 0.5, 1.0].contains(&distance), "{h:?}");
    assert!((critical - 1.358).abs() < 1e-12, "{h:?}");
    assert!(
        printed.contains("final_goal_distance: distributions unlike the finest (KS, 5 %) | 0 of 1 | 0 of 1 |"),
        "{printed}"
    );
}
