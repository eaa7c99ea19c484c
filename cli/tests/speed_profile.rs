//! The limited speed profile through `agv simulate`: bad bounds refused by name with exit code 2, the damping
//! schedule's floor speed on a start and a stop, and the start's wheelspin on a slippery floor.

mod common;

use agv_controller::params::GainSchedule;
use agv_controller::profile::SpeedProfile;
use agv_sim::{run, Scenario};
use common::{agv, arg, stderr, temp};

#[test]
fn bad_profile_values_are_refused_by_name_with_exit_code_2() {
    let dir = temp("profile-bad-values");
    let limited = "[controller]\nspeed_profile = \"limited\"\n";
    let cases: &[(String, &str)] = &[
        (format!("{limited}max_acceleration = -0.1\n"), "max_acceleration"),
        (format!("{limited}max_deceleration = 0.0\n"), "max_deceleration"),
        (format!("{limited}max_jerk = nan\n"), "max_jerk"),
        (format!("{limited}max_lateral_acceleration = inf\n"), "max_lateral_acceleration"),
        (format!("{limited}design_friction = -0.2\n"), "design_friction"),
        (format!("{limited}friction_margin = 1.5\n"), "friction_margin"),
        (format!("{limited}schedule_floor_speed = 0.0\n"), "schedule_floor_speed"),
        // A jerk bound whose S-curve needs more than the path (150 s of ramp at 0.05 m/s, 7.5 m, against 2.2 m).
        (format!("{limited}max_jerk = 0.001\n"), "max_jerk"),
        // An acceleration bound too low to reach the cruise speed within the path.
        (format!("{limited}reference_speed = 0.2\nmax_acceleration = 0.001\n"), "max_acceleration"),
        // The limited profile takes 44.6 s on the paper's path: it cannot finish by 20 s.
        (format!("stop_time = 20.0\n{limited}"), "stop_time"),
        ("[controller]\nspeed_profile = \"trapezoid\"\n".into(), "speed_profile"),
        ("[physics_plant.drive]\nsetpoint_ramp = -5.0\n".into(), "drive.setpoint_ramp"),
        ("[physics_plant.tire]\nmodel = \"magic\"\n".into(), "model"),
    ];
    for (i, (toml, expected)) in cases.iter().enumerate() {
        let file = dir.join(format!("bad{i}.toml"));
        std::fs::write(&file, toml).unwrap();
        let out = agv(&["simulate", "--no-plots", "--out", arg(&dir), "--scenario", arg(&file)]);
        let stderr = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{toml}: {stderr}");
        assert!(stderr.contains(expected), "{toml}: {stderr}");
        assert!(!stderr.contains("panicked"), "{stderr}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The wheelspin case (docs/scenarios/start_wheelspin.toml) with the limited profile, with the damping schedule's
/// floor speed `floor` (m/s): the largest |w - w_r| (rad/s) while the reference speed is below 0.02 m/s, that is
/// on the start's and the stop's S-curves.
fn turn_rate_excess_at_low_speed(floor: f64) -> f64 {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/scenarios/start_wheelspin.toml"));
    let mut s = Scenario::from_toml(&text.unwrap()).unwrap();
    s.controller.speed_profile = SpeedProfile::Limited;
    s.controller.gain_schedule = GainSchedule::Damping;
    s.controller.schedule_floor_speed = floor;
    let run = run(&s).unwrap();
    assert!(run.diverged.is_none(), "{:?}", run.diverged);
    run.rows
        .iter()
        .filter(|r| r.control.reference.speed > 0.0 && r.control.reference.speed < 0.02)
        .map(|r| (r.control.turn_rate - r.control.reference.turn_rate).abs())
        .fold(0.0, f64::max)
}

#[test]
fn the_damping_floor_keeps_the_turn_rate_calm_on_the_start_and_the_stop() {
    // Without a floor, k2 v_r = omega_n^2 / v_r: a millimetre of lateral error near v_r = 0 asks for rad/s.
    let calm = turn_rate_excess_at_low_speed(0.02);
    let wild = turn_rate_excess_at_low_speed(1e-4);
    // Measured: 0.055 rad/s against 0.53 rad/s (wmax is 0.785).
    assert!(calm < 0.1, "with the 0.02 m/s floor, |w - w_r| reaches {calm} rad/s");
    assert!(wild > 5.0 * calm, "without a floor {wild} rad/s, with one {calm} rad/s");
}
