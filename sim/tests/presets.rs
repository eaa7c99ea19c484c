//! Named paths and waypoint lists in the scenario: each preset is tracked on the ideal plant, `paper` is the
//! default path to the bit, and `[[controller.waypoints]]` reads from a scenario file.

use agv_controller::presets::PathPreset;
use agv_sim::Metrics;
use agv_sim::{run, Scenario, SimError};

fn on_ideal_plant(preset: Option<PathPreset>) -> agv_sim::Run {
    let mut s = Scenario::paper();
    s.controller.path = preset;
    run(&s).unwrap()
}

#[test]
fn every_preset_is_tracked_to_its_end_on_the_ideal_plant() {
    for preset in [
        PathPreset::Paper,
        PathPreset::UmbmarkCw,
        PathPreset::UmbmarkCcw,
        PathPreset::LaneChange,
        PathPreset::FigureEight,
        PathPreset::WarehouseLoop,
    ] {
        let run = on_ideal_plant(Some(preset));
        let m = Metrics::of(&run);
        assert!(run.diverged.is_none());
        assert!(m.final_goal_distance < 5e-3, "{preset:?}: {} m from the end", m.final_goal_distance);
        assert!(m.max_lateral_error < 1e-2, "{preset:?}: {} m off the path", m.max_lateral_error);
        assert!(m.limit_active_share < 0.05, "{preset:?}: {} of samples at a limit", m.limit_active_share);
    }
    // UMBmark: 4 m sides, closed; cw is the mirror image of ccw.
    let ccw = PathPreset::UmbmarkCcw.waypoints();
    let cw = PathPreset::UmbmarkCw.waypoints();
    assert_eq!((ccw[0].x, ccw[0].y), (ccw.last().unwrap().x, ccw.last().unwrap().y));
    assert!(ccw.iter().zip(&cw).all(|(a, b)| a.x == b.x && a.y == -b.y && a.theta == -b.theta));
    let length = on_ideal_plant(Some(PathPreset::UmbmarkCcw)).path_length;
    assert!(length > 4.0 * 3.0 && length < 16.0, "square path {length} m");
    // The warehouse loop: closed, and at least the 100 m of a long mission.
    let warehouse = PathPreset::WarehouseLoop.waypoints();
    let (first, last) = (warehouse[0], warehouse[warehouse.len() - 1]);
    assert_eq!((first.x, first.y, first.theta + std::f64::consts::TAU), (last.x, last.y, last.theta));
    let length = on_ideal_plant(Some(PathPreset::WarehouseLoop)).path_length;
    assert!((100.0..105.0).contains(&length), "warehouse loop {length} m");
}

#[test]
fn the_paper_preset_is_the_default_path_and_waypoints_read_from_toml() {
    let (a, b) = (on_ideal_plant(None), on_ideal_plant(Some(PathPreset::Paper)));
    assert_eq!(a.rows, b.rows);
    let text = "plant = \"ideal\"\n[[controller.waypoints]]\nx = 0.0\n[[controller.waypoints]]\nx = 1.0\ny = \
        0.5\ntheta = 0.3\n[[controller.waypoints]]\nx = 2.0\ny = 0.5";
    let s = Scenario::from_toml(text).unwrap();
    assert_eq!(s.controller.waypoints.len(), 3);
    let run = run(&s).unwrap();
    let last = run.rows.last().unwrap();
    assert!(last.truth.distance(&agv_core::Pose::new(2.0, 0.5, 0.0)) < 5e-3);
    let mut both = s.clone();
    both.controller.path = Some(PathPreset::Paper);
    assert_eq!(
        agv_sim::run(&both).err().and_then(|e| match e {
            SimError::Param(p) => Some(p.name),
            SimError::Scenario(_) => None,
        }),
        Some("path".to_string()),
        "a path and waypoints together are refused"
    );
}
