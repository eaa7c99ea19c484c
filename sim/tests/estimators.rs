//! The estimators on the physics plant with an ADIS16448-class gyro, on the book's two cases (book/src/estimators.md)
//! (`docs/scenarios`): the EKF cuts the 0.5 % radius case's final drift at least 5x, and the wet floor's heading
//! and position drift; gyrodometry leaves the radius case as the encoders have it; the same seed gives the same run.

use agv_controller::estimator::Estimator;
use agv_sim::{run, Metrics, Scenario};

fn scenario(file: &str, estimator: Estimator) -> Scenario {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/scenarios").join(file);
    let mut s = Scenario::from_toml(&std::fs::read_to_string(path).unwrap()).unwrap();
    s.controller.estimator = estimator;
    s
}

fn metrics(file: &str, estimator: Estimator) -> Metrics {
    let run = run(&scenario(file, estimator)).unwrap();
    assert!(run.diverged.is_none());
    Metrics::of(&run)
}

#[test]
fn the_ekf_sees_a_radius_error_that_the_encoders_and_gyrodometry_do_not() {
    let encoders = metrics("radius_error.toml", Estimator::Encoders);
    let gyrodometry = metrics("radius_error.toml", Estimator::Gyrodometry);
    let ekf = metrics("radius_error.toml", Estimator::Ekf);
    let cut = encoders.final_position_drift / ekf.final_position_drift;
    assert!(cut >= 5.0, "drift {} m -> {} m: {cut:.1}x", encoders.final_position_drift, ekf.final_position_drift);
    // Gyrodometry swaps in the gyro only on samples past its threshold, which the radius error's 1 mrad/s never
    // is: the drift stays the encoders' to within the few samples that the gyro's noise trips (1.1 % measured).
    assert!((gyrodometry.final_position_drift / encoders.final_position_drift - 1.0).abs() < 0.03);
}

#[test]
fn on_a_wet_floor_the_ekf_keeps_the_heading() {
    let encoders = metrics("wet_floor.toml", Estimator::Encoders);
    let ekf = metrics("wet_floor.toml", Estimator::Ekf);
    // One draw (seed 0) of a floor whose slip the filter does not model: the EKF ends with 12.2 mrad of heading
    // drift against the encoders' 20.4, and 32 mm of peak position drift against 58.
    assert!(ekf.final_heading_drift.abs() < encoders.final_heading_drift.abs());
    assert!(ekf.max_position_drift < encoders.max_position_drift);
}

#[test]
fn a_seeded_gyro_gives_the_same_run_and_another_seed_another() {
    let once = run(&scenario("wet_floor.toml", Estimator::Ekf)).unwrap();
    let again = run(&scenario("wet_floor.toml", Estimator::Ekf)).unwrap();
    assert_eq!(agv_sim::log::csv(&once), agv_sim::log::csv(&again));
    let mut other = scenario("wet_floor.toml", Estimator::Ekf);
    other.physics_plant.gyro.seed = 1;
    assert_ne!(agv_sim::log::csv(&run(&other).unwrap()), agv_sim::log::csv(&once));
}
