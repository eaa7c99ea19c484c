//! `agv tune` and `agv calibrate` from the command line: a seeded tune repeats to the byte, a killed (shorter)
//! tune resumes from its ledger to the same result without running its cases again, the tuned gains do at least
//! as well as the given ones, the held-out matrix is reported, and bad bounds are refused with exit code 2.

mod common;
use common::{agv, agv_ok, arg, stderr, temp, with_spec};

/// Six short ideal-plant cases from 2 cm off the path, with a held-out matrix at other speeds.
const SPEC: &str = r#"
[base]
plant = "ideal"
initial_pose = { y = 0.02 }
[axes]
"controller.reference_speed" = { values = [0.05, 0.1, 0.2] }
"controller.k1" = { values = [3.0, 9.0] }
[criteria]
final_goal_distance = 0.02
max_lateral_error = 0.021
final_heading_error = 0.05
final_position_drift = 0.05
[tune]
bounds = { "controller.k2" = [100.0, 10000.0], "controller.k3" = [0.5, 10.0] }
seed = 3
budget = 12
[holdout]
axes = { "controller.reference_speed" = { values = [0.075, 0.15] }, "controller.k1" = { values = [5.0] } }
"#;

fn lines(path: &std::path::Path) -> usize {
    std::fs::read_to_string(path).unwrap().lines().count()
}

#[test]
fn a_seeded_tune_repeats_and_a_killed_one_resumes_to_the_same_result() {
    let (root, spec) = with_spec("tune", SPEC);
    let (whole, short) = (root.join("whole"), root.join("short"));
    let run = |out: &std::path::Path, extra: &[&str]| {
        let mut args = vec!["tune", arg(&spec), "--out", arg(out), "--jobs", "2"];
        args.extend_from_slice(extra);
        agv_ok(&args);
    };
    run(&whole, &[]);
    let report: serde_json::Value = serde_json::from_slice(&std::fs::read(whole.join("tune.json")).unwrap()).unwrap();
    assert_eq!(report["history"].as_array().unwrap().len(), 12);
    let (paper, tuned) = (report["paper_pass_rate"].as_f64().unwrap(), report["tuned_pass_rate"].as_f64().unwrap());
    assert!(tuned >= paper && tuned > 0.0, "paper {paper}, tuned {tuned}");
    // The best point and every evaluation's point are objects by scenario key, in the bounds' order.
    let best = report["best"].as_object().unwrap();
    assert_eq!(best.keys().collect::<Vec<_>>(), ["controller.k2", "controller.k3"]);
    assert!(report["history"].as_array().unwrap().iter().all(|e| e["point"].as_object().is_some_and(|p| p.len() == 2)));
    assert!(report["holdout"].as_array().is_some_and(|h| h.len() == 2), "{}", report["holdout"]);
    let tuned_toml = std::fs::read_to_string(whole.join("tuned.toml")).unwrap();
    assert!(tuned_toml.contains(&format!("k2 = {}", best["controller.k2"])), "{tuned_toml}");
    assert!(whole.join("convergence.png").exists());
    // Again in the same folder: nothing new runs, the same bytes.
    let cases = lines(&whole.join("results.jsonl"));
    run(&whole, &[]);
    assert_eq!(lines(&whole.join("results.jsonl")), cases);
    // A tune stopped after 5 evaluations and resumed with the full budget: the same result.
    run(&short, &["--budget", "5"]);
    assert!(lines(&short.join("results.jsonl")) < cases);
    run(&short, &[]);
    assert_eq!(std::fs::read(short.join("tune.json")).unwrap(), std::fs::read(whole.join("tune.json")).unwrap());
}

#[test]
fn bounds_that_break_the_lyapunov_conditions_or_name_no_field_are_refused() {
    let root = temp("tune-refused");
    for (bounds, says) in [
        (r#"{ "controller.k2" = [0.0, 100.0] }"#, "must stay above 0"),
        (r#"{ "controller.k3" = [2.0, 1.0] }"#, "must be below hi"),
        (r#"{ "controller.k9" = [1.0, 2.0] }"#, "controller.k9"),
        (r#"{ "controller.k3" = [1.0, nan] }"#, "finite"),
    ] {
        let text = SPEC.replace(r#"{ "controller.k2" = [100.0, 10000.0], "controller.k3" = [0.5, 10.0] }"#, bounds);
        let spec = root.join("bad.toml");
        std::fs::write(&spec, text).unwrap();
        let out = agv(&["tune", arg(&spec), "--out", root.join("out").to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(2), "{bounds}: {}", stderr(&out));
        assert!(stderr(&out).contains(says), "{bounds}: {}", stderr(&out));
    }
}

#[test]
fn calibrate_writes_its_files_and_refuses_a_bad_scenario() {
    let root = temp("calibrate");
    let scenario = root.join("s.toml");
    std::fs::write(&scenario, "plant = \"ideal\"\n[controller]\nhalf_track = 0.118\n").unwrap();
    let out_dir = root.join("out");
    agv_ok(&["calibrate", "--scenario", arg(&scenario), "--out", arg(&out_dir), "--runs", "1"]);
    let report: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out_dir.join("calibration.json")).unwrap()).unwrap();
    // The ideal plant's half track is 0.12 m: the controller's 0.118 is corrected towards it.
    let half_track = report["half_track"].as_f64().unwrap();
    assert!((half_track - 0.12).abs() < (0.118f64 - 0.12).abs() / 4.0, "{half_track}");
    assert!(report["e_max_syst_after"].as_f64().unwrap() < report["e_max_syst_before"].as_f64().unwrap());
    for file in ["calibrated.toml", "umbmark.png"] {
        assert!(out_dir.join(file).exists(), "{file}");
    }
    std::fs::write(&scenario, "[controller]\nwheel_radius = -1.0\n").unwrap();
    let out = agv(&["calibrate", "--scenario", arg(&scenario), "--out", arg(&out_dir)]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("wheel_radius"), "{}", stderr(&out));
}

/// The limited profile and the damping schedule on the ideal plant, tuned for the shortest mission over its cruise
/// speed and acceleration.
const DURATION_SPEC: &str = r#"
[base]
plant = "ideal"
controller.speed_profile = "limited"
controller.gain_schedule = "damping"
[axes]
"controller.k1" = { values = [3.0, 9.0] }
[criteria]
final_goal_distance = 0.02
max_lateral_error = 0.02
[tune]
objective = "duration"
bounds = { "controller.reference_speed" = [0.03, 0.2], "controller.max_acceleration" = [0.02, 0.5] }
seed = 1
budget = 10
"#;

#[test]
fn the_duration_objective_finds_a_quicker_mission_that_still_passes() {
    let (root, spec) = with_spec("tune-duration", DURATION_SPEC);
    let out = root.join("out");
    agv_ok(&["tune", arg(&spec), "--out", arg(&out), "--jobs", "2"]);
    let report: serde_json::Value = serde_json::from_slice(&std::fs::read(out.join("tune.json")).unwrap()).unwrap();
    assert_eq!(report["objective"], "duration");
    let mission = |e: &serde_json::Value| e["worst_mission_time"].as_f64().unwrap();
    let (given, tuned) = (&report["paper"], &report["tuned"]);
    assert_eq!(given["pass_rate"], 1.0, "{given}");
    assert_eq!(tuned["pass_rate"], 1.0, "{tuned}");
    // The paper's 0.05 m/s takes about 44 s on the path; the tuner goes faster.
    assert!(mission(tuned) < 0.8 * mission(given), "given {} s, tuned {} s", mission(given), mission(tuned));
    // Every passing point scores below every failing one, and by its mission time.
    for e in report["history"].as_array().unwrap() {
        let objective = e["objective"].as_f64().unwrap();
        if e["pass_rate"] == 1.0 {
            assert!((objective - mission(e) / 1e4).abs() < 1e-12, "{e}");
        } else {
            assert!(objective > 1.0, "{e}");
        }
    }
}

/// A raced tune (`[tune] race = true`) of 12 ideal-plant cases: the same bytes with 1 and 2 jobs and after a
/// resume, fewer cases run than unraced, dropped points marked `raced` with fewer cases, and the best has run
/// every case.
#[test]
fn a_raced_tune_runs_fewer_cases_and_repeats_to_the_byte() {
    let root = temp("tune-race");
    let spec_text = SPEC
        .replace(
            "\"controller.k1\" = { values = [3.0, 9.0] }",
            "\"controller.k1\" = { values = [3.0, 6.0, 9.0, 12.0] }",
        )
        .replace("budget = 12", "budget = 12\nrace = true");
    let (raced_spec, plain_spec) = (root.join("raced.toml"), root.join("plain.toml"));
    std::fs::write(&raced_spec, &spec_text).unwrap();
    std::fs::write(&plain_spec, spec_text.replace("race = true", "")).unwrap();
    let run = |spec: &std::path::Path, out: &str, jobs: &str| {
        let out = root.join(out);
        agv_ok(&["tune", arg(spec), "--out", arg(&out), "--jobs", jobs]);
        out
    };
    let (one, two, plain) =
        (run(&raced_spec, "one", "1"), run(&raced_spec, "two", "2"), run(&plain_spec, "plain", "2"));
    let bytes = |dir: &std::path::Path| std::fs::read(dir.join("tune.json")).unwrap();
    assert!(bytes(&one) == bytes(&two), "a raced tune differs between 1 and 2 jobs");
    let report: serde_json::Value = serde_json::from_slice(&bytes(&one)).unwrap();
    let history = report["history"].as_array().unwrap();
    let dropped: Vec<_> = history.iter().filter(|e| e["raced"] == true).collect();
    assert!(!dropped.is_empty(), "no point was dropped");
    assert!(dropped.iter().all(|e| e["cases"].as_u64().unwrap() < 12), "a dropped point ran every case");
    assert_eq!(report["tuned"]["cases"], 12, "the best ran every case");
    assert!(report["tuned"].get("raced").is_none());
    assert!(lines(&one.join("results.jsonl")) < lines(&plain.join("results.jsonl")), "racing ran as many cases");
    // At a confidence below 1 it may drop more, never fewer; the same bytes with 1 and 2 jobs again.
    let confident_spec = root.join("confident.toml");
    std::fs::write(&confident_spec, spec_text.replace("race = true", "race = true\nrace_confidence = 0.9")).unwrap();
    let (c1, c2) = (run(&confident_spec, "c1", "1"), run(&confident_spec, "c2", "2"));
    assert!(bytes(&c1) == bytes(&c2), "a tune raced at 0.9 differs between 1 and 2 jobs");
    assert!(lines(&c1.join("results.jsonl")) <= lines(&one.join("results.jsonl")));
    // Resumed in the same folder: nothing new runs, the same bytes.
    let before = lines(&one.join("results.jsonl"));
    run(&raced_spec, "one", "2");
    assert_eq!(lines(&one.join("results.jsonl")), before);
    assert!(bytes(&one) == bytes(&two));
}
