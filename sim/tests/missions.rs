//! Missions and floor markers: laps and stops with dwells on either speed profile, marker fixes that bound the
//! EKF's drift, and the gate that rejects a marker laid elsewhere than the map says.

use agv_controller::mission::{Mission, Stop};
use agv_controller::SampledController;
use agv_plant::PhysicsPlant;
use agv_sim::markers::MarkerGrid;
use agv_sim::{run, run_loop, Metrics, Run, Scenario};

/// The UMBmark square (15.3 m) driven twice, stopping 6 m into each lap for 3 s.
fn square_mission(profile: &str) -> Scenario {
    let text = format!(
        "plant = \"ideal\"\n[controller]\npath = \"umbmark_ccw\"\nreference_speed = 0.2\nv_max = 0.3\n\
        gain_schedule = \"damping\"\nspeed_profile = \"{profile}\"\n[mission]\nlaps = 2\n\
        [[mission.stops]]\nat = 6.0\ndwell = 3.0\n"
    );
    Scenario::from_toml(&text).unwrap()
}

#[test]
fn a_mission_drives_its_laps_and_rests_at_each_stop_for_its_dwell() {
    for profile in ["step", "limited"] {
        let scenario = square_mission(profile);
        assert_eq!(scenario.mission, Mission { laps: 2, stops: vec![Stop { at: 6.0, dwell: 3.0 }] });
        let run = run(&scenario).unwrap();
        let lap = run.path_length / 2.0;
        assert!((14.0..16.0).contains(&lap), "{profile}: a lap of {lap} m");
        // The reference rests at each lap's stop: its speed is zero there for the dwell, and it stands 6 m on.
        let resting: Vec<_> = run
            .rows
            .iter()
            .filter(|r| !r.control.reference.finished && r.control.reference.speed == 0.0 && r.control.time > 0.0)
            .collect();
        let rest_time = resting.len() as f64 * 0.1;
        assert!((5.5..7.5).contains(&rest_time), "{profile}: rested {rest_time} s in all");
        let stop_point = run.scenario.controller.trajectory().unwrap().path().at(6.0);
        for row in &resting {
            // The second lap's stop is the first's place, up to the spline's rounding.
            let p = row.control.reference.pose;
            assert!((p.x - stop_point.x).hypot(p.y - stop_point.y) < 1e-6, "{profile}: resting at ({}, {})", p.x, p.y);
        }
        // Driven at 0.2 m/s, the step profile's route takes 2 L / v + 2 dwells.
        if profile == "step" {
            assert!((run.duration - (run.path_length / 0.2 + 6.0)).abs() < 1e-9, "{}", run.duration);
        }
        let m = Metrics::of(&run);
        assert!(m.final_goal_distance < 5e-3, "{profile}: {} m from the end", m.final_goal_distance);
        assert!(m.distance_travelled > 2.0 * lap - 0.05, "{profile}: travelled {}", m.distance_travelled);
    }
}

#[test]
fn a_lap_count_on_an_open_path_and_a_stop_off_the_lap_are_refused() {
    let open = Scenario::from_toml("[mission]\nlaps = 2\n").unwrap();
    let message = run(&open).err().map(|e| e.to_string()).unwrap_or_default();
    assert!(message.contains("mission.laps"), "{message}");
    let mut off = square_mission("step");
    off.mission.stops[0].at = 100.0;
    let message = run(&off).err().map(|e| e.to_string()).unwrap_or_default();
    assert!(message.contains("mission.stops[0].at"), "{message}");
}

/// The UMBmark square once on the physics plant with the EKF, an ADIS16448-class gyro and a marker reader, with
/// markers every `spacing` m (none: no grid).
fn square_on_markers(spacing: Option<f64>) -> Scenario {
    let text = "plant = \"physics\"\n[controller]\npath = \"umbmark_ccw\"\nreference_speed = 0.2\nv_max = 0.3\n\
        gain_schedule = \"damping\"\nestimator = \"ekf\"\nspeed_profile = \"limited\"\n\
        [physics_plant.gyro]\ngrade = \"adis16448\"\n[physics_plant.marker_reader]\nenabled = true\n\
        [marker_survey]\nposition_error = 0.0005\n";
    let mut scenario = Scenario::from_toml(text).unwrap();
    scenario.marker_grid = spacing.map(|spacing| MarkerGrid { spacing, first: None });
    scenario
}

#[test]
fn marker_fixes_bound_the_drift_that_dead_reckoning_lets_grow() {
    let (free, fixed) = (run(&square_on_markers(None)).unwrap(), run(&square_on_markers(Some(2.0))).unwrap());
    let (free_m, fixed_m) = (Metrics::of(&free), Metrics::of(&fixed));
    assert_eq!(free_m.fixes, 0.0);
    // Seven markers on the 15.3 m lap, each read once and fused.
    assert_eq!((fixed_m.fixes, fixed_m.rejected_fixes), (7.0, 0.0));
    assert!(
        fixed_m.max_position_drift < 0.5 * free_m.max_position_drift,
        "with markers {} m, without {} m",
        fixed_m.max_position_drift,
        free_m.max_position_drift
    );
    // The peak comes at most one spacing's time (10 s at 0.2 m/s) after a fix, plus the stop's slowing.
    assert!(fixed_m.time_since_fix_at_peak < 14.0, "{}", fixed_m.time_since_fix_at_peak);
    // A fix lands within about the reader's and the map's noise of the truth.
    let after_fix: Vec<f64> =
        fixed.rows.iter().filter(|r| r.control.fix.fused).map(|r| r.truth.distance(&r.control.estimate)).collect();
    assert!(after_fix.iter().all(|d| *d < 5e-3), "drift after the fixes: {after_fix:?}");
}

/// Runs the resolved `scenario` with the floor's markers changed by `lay` after the map was made.
fn with_floor(scenario: &Scenario, lay: impl Fn(&mut Vec<agv_core::marker::Marker>)) -> Run {
    let mut resolved = scenario.resolved().unwrap();
    lay(&mut resolved.physics_plant.markers);
    let controller = SampledController::new(resolved.controller.clone()).unwrap();
    let trajectory = controller.trajectory().clone();
    let plant = PhysicsPlant::new(resolved.physics_plant.clone()).unwrap();
    run_loop(resolved, &trajectory, controller, plant)
}

#[test]
fn the_gate_rejects_a_marker_laid_wrong_and_a_reading_of_an_id_not_on_the_map() {
    let scenario = square_on_markers(Some(2.0));
    // Marker 3 lies 3 cm to the side of where the map has it: read (the window is 10 cm), and rejected.
    let run = with_floor(&scenario, |floor| {
        let m = &mut floor[2];
        let (sin, cos) = m.theta.sin_cos();
        m.x -= 0.03 * sin;
        m.y += 0.03 * cos;
    });
    let m = Metrics::of(&run);
    assert_eq!((m.fixes, m.rejected_fixes), (6.0, 1.0));
    let rejected = run.rows.iter().find(|r| r.control.fix.is_rejected()).unwrap();
    assert!(rejected.control.fix.nis > 11.34, "NIS {}", rejected.control.fix.nis);
    // A marker whose code is not on the map is read and rejected too.
    let run = with_floor(&scenario, |floor| floor[4].id = 99);
    let m = Metrics::of(&run);
    assert_eq!((m.fixes, m.rejected_fixes), (6.0, 1.0));
    assert!(run.rows.iter().any(|r| r.control.fix.is_rejected() && r.control.fix.nis.is_nan()));
}

#[test]
fn a_map_of_both_kinds_or_with_an_id_twice_is_refused() {
    let mut both = square_on_markers(Some(2.0));
    both.markers = vec![agv_core::marker::Marker { id: 1, x: 1.0, ..Default::default() }];
    let message = run(&both).err().map(|e| e.to_string()).unwrap_or_default();
    assert!(message.contains("marker_grid"), "{message}");
    let mut twice = square_on_markers(None);
    twice.markers = vec![
        agv_core::marker::Marker { id: 4, x: 1.0, ..Default::default() },
        agv_core::marker::Marker { id: 4, x: 2.0, ..Default::default() },
    ];
    let message = run(&twice).err().map(|e| e.to_string()).unwrap_or_default();
    assert!(message.contains("id 4"), "{message}");
}

#[test]
fn beacon_ranges_bound_the_drift_and_the_gate_rejects_the_echoes() {
    let mut scenario = square_on_markers(None);
    scenario.beacons = [(-2.0, -2.0), (6.0, -2.0), (6.0, 6.0), (-2.0, 6.0)]
        .map(|(x, y)| agv_core::marker::Beacon { x, y, height: 2.5 })
        .to_vec();
    scenario.physics_plant.beacon_receiver.enabled = true;
    scenario.physics_plant.beacon_receiver.outlier_probability = 0.1;
    let (free, ranged) = (Metrics::of(&run(&square_on_markers(None)).unwrap()), run(&scenario).unwrap());
    let m = Metrics::of(&ranged);
    // Ten epochs a second over about 80 s on the path, four beacons each, 5 % lost: about 3,000 ranges.
    assert!(m.range_updates > 2500.0, "{} ranges fused", m.range_updates);
    // Echoes (10 %, up to 0.5 m longer) are rejected when they stand out of the 1 cm noise: most of them.
    let echoes = 0.1 * (m.range_updates + m.rejected_ranges);
    assert!(m.rejected_ranges > 0.5 * echoes && m.rejected_ranges < 1.5 * echoes, "{} rejected", m.rejected_ranges);
    assert!(
        m.max_position_drift < 0.5 * free.max_position_drift,
        "{} against {}",
        m.max_position_drift,
        free.max_position_drift
    );
    assert!(ranged.rows.iter().any(|r| r.control.ranges.rejected > 0 && r.control.ranges.read));
}

#[test]
fn measuring_wheels_do_not_see_the_drive_wheels_slip() {
    // The paper's path on the wet floor (adhesion 0.15), the encoders' odometry from either pair of wheels.
    let text = |source: &str| {
        format!(
            "plant = \"physics\"\n[controller]\nodometry_source = \"{source}\"\n[physics_plant.tire]\n\
            mu_adhesion = 0.15\nmu_slide = 0.1125\n[physics_plant.measuring_wheels]\nenabled = true\n"
        )
    };
    let drift = |source: &str| Metrics::of(&run(&Scenario::from_toml(&text(source)).unwrap()).unwrap());
    let (drive, measuring) = (drift("drive"), drift("measuring"));
    // One draw: 44.4 against 8.9 mm (agv 0.4.0). Wheels that saw the slip would drift alike.
    assert!(
        drive.final_position_drift > 4.0 * measuring.final_position_drift,
        "drive {} m, measuring {} m",
        drive.final_position_drift,
        measuring.final_position_drift
    );
    // Both steer the same robot along the same path: the measuring wheels' odometry ends nearer the goal.
    assert!(measuring.final_goal_distance < drive.final_goal_distance);
    // Without the wheels there is nothing to read: refused.
    let without = text("measuring").replace("enabled = true", "enabled = false");
    let message = run(&Scenario::from_toml(&without).unwrap()).err().map(|e| e.to_string()).unwrap_or_default();
    assert!(message.contains("controller.odometry_source"), "{message}");
}

#[test]
fn bad_sensor_and_map_values_are_refused_by_their_key() {
    let cases = [
        ("[physics_plant.marker_reader]\nwindow = -0.1\n", "physics_plant.marker_reader.window"),
        ("[physics_plant.marker_reader]\nmiss_probability = 1.5\n", "physics_plant.marker_reader.miss_probability"),
        ("[physics_plant.beacon_receiver]\nnoise = nan\n", "physics_plant.beacon_receiver.noise"),
        ("[physics_plant.measuring_wheels]\ncounts_per_rev = 0\n", "physics_plant.measuring_wheels.counts_per_rev"),
        ("[[markers]]\nid = 1\nx = nan\n", "markers[0].x"),
        ("[marker_grid]\nspacing = 0.0\n", "marker_grid.spacing"),
        ("[marker_survey]\nposition_error = -1.0\n", "marker_survey.position_error"),
        ("[[beacons]]\nx = inf\n", "beacons[0].x"),
        ("[[mission.stops]]\nat = 1.0\ndwell = nan\n", "mission.stops[0].dwell"),
        ("[controller]\nekf_marker_gate = 0.0\n", "ekf_marker_gate"),
    ];
    for (text, key) in cases {
        let scenario = Scenario::from_toml(&format!("plant = \"physics\"\n{text}")).unwrap();
        let message = run(&scenario).err().map(|e| e.to_string()).unwrap_or_default();
        assert!(message.contains(&format!("`{key}`")), "{text}: {message}");
    }
    let nine = (0..9).map(|i| format!("[[beacons]]\nx = {i}.0\n")).collect::<String>();
    let message = run(&Scenario::from_toml(&nine).unwrap()).err().map(|e| e.to_string()).unwrap_or_default();
    assert!(message.contains("at most 8 beacons"), "{message}");
}

#[test]
fn a_filter_too_sure_of_a_wrong_pose_recovers_at_the_second_rejected_fix() {
    // The estimate starts 3 cm to the side of the truth, and the filter is sure of it: the first fix fails the
    // gate, the second is fused with the pose's uncertainty inflated, and the drift falls to the fixes' noise.
    let mut scenario = square_on_markers(Some(2.0));
    scenario.controller.initial_estimate.y = 0.03;
    let run = run(&scenario).unwrap();
    let m = Metrics::of(&run);
    assert_eq!((m.fixes, m.rejected_fixes), (6.0, 1.0));
    let last = run.rows.last().unwrap();
    assert!(last.truth.distance(&last.control.estimate) < 5e-3, "final drift {}", m.final_position_drift);
    assert!(m.max_position_drift > 0.029, "it started 3 cm off: {}", m.max_position_drift);
}
