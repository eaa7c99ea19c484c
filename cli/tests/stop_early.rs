//! `stop_early = true`: a case that breaks a criterion on a running maximum stops there, is recorded as
//! `stopped` and never passes; the cases that pass are those that pass without it; `plan` refuses it.

mod common;
use common::{agv, agv_ok, arg, stderr, temp};

/// Six short ideal-plant cases from 3 cm off the path; some swing wider than 3.05 cm, some do not.
const SPEC: &str = r#"
[base]
plant = "ideal"
initial_pose = { y = 0.03 }
stop_time = 20.0
[axes]
"controller.reference_speed" = { values = [0.05, 0.1, 0.2] }
"controller.k3" = { values = [0.5, 4.0] }
[criteria]
final_goal_distance = inf
final_heading_error = inf
final_position_drift = inf
max_lateral_error = 0.0305
"#;

fn outcomes(dir: &std::path::Path) -> Vec<(String, String, String)> {
    let mut reader = csv::Reader::from_path(dir.join("cases.csv")).unwrap();
    let headers = reader.headers().unwrap().clone();
    let at = |name: &str| headers.iter().position(|h| h == name).unwrap();
    let (id, status, pass) = (at("id"), at("status"), at("pass"));
    reader
        .records()
        .map(|r| r.unwrap())
        .map(|r| (r[id].to_string(), r[status].to_string(), r[pass].to_string()))
        .collect()
}

#[test]
fn stopped_cases_never_pass_and_the_passing_ones_are_unchanged() {
    let root = temp("stop-early");
    let (whole_spec, early_spec) = (root.join("whole.toml"), root.join("early.toml"));
    std::fs::write(&whole_spec, SPEC).unwrap();
    std::fs::write(&early_spec, format!("stop_early = true\n{SPEC}")).unwrap();
    for (spec, out) in [(&whole_spec, "whole"), (&early_spec, "early")] {
        agv_ok(&["matrix", arg(spec), "--out", root.join(out).to_str().unwrap()]);
    }
    let (whole, early) = (outcomes(&root.join("whole")), outcomes(&root.join("early")));
    let stopped: Vec<_> = early.iter().filter(|(_, s, _)| s == "stopped").collect();
    assert!(!stopped.is_empty() && stopped.len() < early.len(), "{early:?}");
    assert!(stopped.iter().all(|(_, _, pass)| pass == "false"));
    for ((id, status, pass), (_, _, whole_pass)) in early.iter().zip(&whole) {
        assert_eq!(pass, whole_pass, "{id}: {status}");
    }
    let report = std::fs::read_to_string(root.join("early/report.md")).unwrap();
    assert!(report.contains(&format!("{} stopped early", stopped.len())), "{report}");
    let summary: serde_json::Value =
        serde_json::from_slice(&std::fs::read(root.join("whole/summary.json")).unwrap()).unwrap();
    assert!(summary.get("stopped").is_none(), "no stopped key without the option");
    let plan = agv(&["matrix", "plan", arg(&early_spec)]);
    assert_eq!(plan.status.code(), Some(2), "{}", stderr(&plan));
    assert!(stderr(&plan).contains("stop_early"));
}
