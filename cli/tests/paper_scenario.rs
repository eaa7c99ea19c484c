//! The paper's scenario (section 4.2) with its ideal robot, and what `agv simulate` writes.

use agv_sim::{log, run, Scenario, Summary};

#[test]
fn robot_ends_within_2_mm_and_1_mrad_of_the_goal() {
    let run = run(&Scenario::paper()).unwrap();
    let s = Summary::of(&run);
    assert!(s.final_goal_distance < 2e-3, "final distance to B: {} m", s.final_goal_distance);
    assert!(s.final_goal_heading_error < 1e-3, "final heading error: {} rad", s.final_goal_heading_error);
    // The run lasts the trajectory plus 5 s, one row per 0.1 s.
    assert!((s.stop_time - (s.duration + 5.0)).abs() <= 0.1 + 1e-9, "{} vs {}", s.stop_time, s.duration);
    assert_eq!(run.rows.len(), (s.stop_time / 0.1).round() as usize + 1);
    // Ideal wheels: odometry only suffers quantisation and Euler's rule, below a few mm.
    assert!(s.final_position_drift < 3e-3, "drift {}", s.final_position_drift);
}

#[test]
fn csv_has_the_documented_leading_columns() {
    let run = run(&Scenario::paper()).unwrap();
    let text = log::csv(&run);
    let header = text.lines().next().unwrap();
    assert!(header.starts_with(
        "t,x_ref,y_ref,theta_ref,v_ref,w_ref,x,y,theta,x_est,y_est,theta_est,e1,e2,e3,v_cmd,w_cmd,w_right_cmd,\
         w_left_cmd,lyapunov"
    ));
    let second: Vec<f64> = text.lines().nth(2).unwrap().split(',').map(|v| v.parse().unwrap()).collect();
    assert_eq!(second[0], 0.1);
    // w_right_cmd = (v + b w) / r (eq. 4) on every written row.
    for line in text.lines().skip(1).step_by(37) {
        let v: Vec<f64> = line.split(',').map(|v| v.parse().unwrap()).collect();
        assert!((v[17] - (v[15] + 0.12 * v[16]) / 0.051).abs() < 1e-12);
        assert!((v[18] - (v[15] - 0.12 * v[16]) / 0.051).abs() < 1e-12);
    }
}

mod common;
use common::{agv, arg, temp};

#[test]
fn simulate_writes_csv_json_and_plots() {
    let dir = temp("simulate");
    let out = agv(&["simulate", "--plant", "ideal", "--out", arg(&dir)]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("final distance to goal"), "{stdout}");
    for f in [
        "trajectory.csv",
        "summary.json",
        "path.png",
        "tracking_errors.png",
        "wheel_speeds.png",
        "estimated_position.png",
        "drift.png",
    ] {
        let meta = std::fs::metadata(dir.join(f)).unwrap_or_else(|_| panic!("{f} missing"));
        assert!(meta.len() > 200, "{f} is only {} bytes", meta.len());
    }
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert!(summary["final_goal_distance"].as_f64().unwrap() < 2e-3);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_values_get_a_message_and_a_non_zero_exit() {
    let dir = temp("bad-values");
    let cases: [(&str, &str); 9] = [
        ("[controller]\nwheel_radius = -0.05\n", "wheel_radius"),
        ("[controller]\nsample_time = 0.0\n", "sample_time"),
        ("[controller]\nk1 = nan\n", "k1"),
        ("[controller]\nwheel_radios = 0.05\n", "wheel_radios"),
        // Finite extremes are refused by name too, not left to turn the run into NaN or a hang.
        ("[controller]\nsample_time = 5e-324\n", "sample_time"),
        ("[controller.start]\ncurvature = 1e308\n", "start.curvature"),
        ("[physics_plant]\nphysics_step = 5e-324\n", "physics_step"),
        ("[physics_plant.body]\nmass = 1e308\n", "body.mass"),
        ("[physics_plant.drive]\nresistance = 1e-300\n", "drive.resistance"),
    ];
    for (i, (toml, expected)) in cases.iter().enumerate() {
        let file = dir.join(format!("bad{i}.toml"));
        std::fs::write(&file, toml).unwrap();
        let out = agv(&["simulate", "--no-plots", "--out", arg(&dir), "--scenario", arg(&file)]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{toml}: {stderr}");
        assert!(stderr.contains(expected), "{toml}: {stderr}");
        assert!(!stderr.contains("panicked"), "{stderr}");
    }
    let out = agv(&["simulate", "--no-plots", "--out", arg(&dir), "--vr", "NaN"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("reference_speed"));
    let out = agv(&["simulate", "--no-plots", "--out", arg(&dir), "--initial-pose", "0,0"]);
    assert_eq!(out.status.code(), Some(2));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn scenario_file_overrides_only_what_it_names() {
    let s = Scenario::from_toml(
        "stop_time = 12.5\nplant = \"ideal\"\n[controller]\nk3 = 2.0\nodometry_method = \"exact_arc\"\n",
    )
    .unwrap();
    assert_eq!(s.controller.k3, 2.0);
    assert_eq!(s.controller.k1, 9.0);
    let run = run(&s).unwrap();
    assert!((run.rows.last().unwrap().control.time - 12.5).abs() < 1e-9);
}

#[test]
fn the_books_scenario_example_is_valid() {
    let page = concat!(env!("CARGO_MANIFEST_DIR"), "/../book/src/getting-started.md");
    let page = std::fs::read_to_string(page).unwrap();
    let start = page.find("```toml\n").expect("getting-started.md has a TOML example") + 8;
    let end = start + page[start..].find("```").unwrap();
    let scenario = Scenario::from_toml(&page[start..end]).unwrap_or_else(|e| panic!("the book's example: {e}"));
    let resolved = scenario.resolved().unwrap();
    // Markers every 0.5 m along the 2.2 m path, and one station.
    assert_eq!((resolved.controller.marker_map.len(), resolved.physics_plant.markers.len()), (4, 4));
    assert_eq!(resolved.controller.mission.stops.len(), 1);
    assert_eq!(scenario.physics_plant.zones.len(), 1);
    assert_eq!(scenario.physics_plant.body.payload_mass, 20.0);
}
