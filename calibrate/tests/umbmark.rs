//! UMBmark on the physics plant: a 0.5 % right-wheel radius error and a 2 % half-track error on the plant are
//! found as Borenstein and Feng's E_d and E_b, and the corrected geometry cuts E_max,syst about tenfold.

use agv_calibrate::umbmark;
use agv_controller::estimator::Estimator;
use agv_sim::{PlantKind, Scenario};

fn with_errors() -> Scenario {
    let mut s = Scenario { plant: PlantKind::Physics, ..Default::default() };
    s.physics_plant.wheel_radius_right = 0.051 * 1.005;
    s.physics_plant.half_track = 0.12 * 1.02;
    s
}

#[test]
fn each_error_alone_is_found_as_its_factor() {
    // The plant turns short on its own: in each corner's curve the castor's pin friction and the tires' slip
    // take some of the turn, which UMBmark reads as a track error (E_b 1.0046 with no geometric error on agv
    // 0.2.0's plant, 1.0028 with a frictionless pin). Each error is found as its factor over that.
    let mut exact = with_errors();
    exact.physics_plant.half_track = 0.12;
    exact.physics_plant.wheel_radius_right = 0.051;
    let own = umbmark::correction(&exact, &umbmark::benchmark(&exact, 1).unwrap());
    assert!((own.e_b - 1.0).abs() < 0.01 && (own.e_d - 1.0).abs() < 5e-4, "{own:?}");
    let mut radius = with_errors();
    radius.physics_plant.half_track = 0.12;
    let c = umbmark::correction(&radius, &umbmark::benchmark(&radius, 1).unwrap());
    assert!((c.e_d / own.e_d - 1.005).abs() < 5e-4 && (c.e_b / own.e_b - 1.0).abs() < 0.01, "{c:?} over {own:?}");
    // One run each way is one draw: the track's factor over the plant's own came out 1.0166 to 1.0260 at physics
    // steps of 1 ms down to 1/16 ms, with and without the sub-steps near the tyre law's peak (agv 0.6.0,
    // 2026-12-25), so it is held to 1.02 +- 0.007, which no track error (1.00) or half of it (1.01) would meet.
    let mut track = with_errors();
    track.physics_plant.wheel_radius_right = 0.051;
    let c = umbmark::correction(&track, &umbmark::benchmark(&track, 1).unwrap());
    assert!((c.e_b / own.e_b - 1.02).abs() < 7e-3 && (c.e_d / own.e_d - 1.0).abs() < 5e-4, "{c:?} over {own:?}");
}

#[test]
fn the_correction_cuts_the_systematic_error_about_tenfold() {
    // One pass leaves the plant's own turn shortfall, which the geometry does not model: 11.5x on agv 0.5.0's
    // plant, 9.4x on 0.6.0's at 1 ms and 9.9x at 0.25 ms, 10.7x on 0.7.0's, 11.2x on 0.8.0's (2026-12-25); a
    // correction that missed either error would leave well under 5x.
    let (one, _) = umbmark::calibrate(&with_errors(), 1, 1).unwrap();
    assert!(one.reduction >= 8.0, "{} -> {} m", one.e_max_syst_before, one.e_max_syst_after);
    assert!(one.wheel_radius_right > one.wheel_radius_left && one.half_track > 0.12);
    let (two, calibrated) = umbmark::calibrate(&with_errors(), 1, 2).unwrap();
    // A second pass measures what one run each way leaves (1.295 m -> 48 mm, then 53 mm on agv 0.2.0's plant):
    // it corrects the corrected geometry without running away from it.
    println!(
        "E_max,syst: {} -> {} (one pass), {} (two)",
        one.e_max_syst_before, one.e_max_syst_after, two.e_max_syst_after
    );
    assert!(two.e_max_syst_after < 1.5 * one.e_max_syst_after && two.passes.len() == 2);
    assert_eq!(calibrated.controller.half_track, two.half_track);
}

#[test]
fn umbmark_measures_the_encoders_whatever_the_scenario_estimates_with() {
    // alpha and beta are the encoder odometry's: with the EKF or gyrodometry named in the scenario the benchmark
    // is the encoders' all the same (on the ideal plant, with a 2 % track error its encoders do not know of and
    // its gyro sees).
    let mut encoders = Scenario { plant: PlantKind::Ideal, ..Default::default() };
    encoders.ideal_plant.half_track = 0.12 * 1.02;
    let reference = umbmark::benchmark(&encoders, 1).unwrap();
    assert!(reference.e_max_syst > 0.1, "{reference:?}");
    for estimator in [Estimator::Gyrodometry, Estimator::Ekf] {
        let mut fused = encoders.clone();
        fused.controller.estimator = estimator;
        assert_eq!(umbmark::benchmark(&fused, 1).unwrap(), reference, "{estimator:?}");
    }
}

#[test]
fn the_squares_measure_the_gyro_s_scale_error() {
    // Each square turns the robot once, each way: the gyro's summed angles give its scale error apart from its
    // bias. An MPU-6050-class part reads 1 % high with a 1 deg/s bias; a part 3 % low with none is told apart
    // from it. The calibrated scenario reads the part at its true scale, and the EKF's prior is the fit's.
    for (grade_error, bias) in [(None, 1.0), (Some(-0.03), 0.0)] {
        let mut s = Scenario { plant: PlantKind::Ideal, ..Default::default() };
        s.ideal_plant.gyro.grade = agv_plant::gyro::GyroGrade::Mpu6050;
        s.ideal_plant.gyro.scale_error = grade_error;
        s.ideal_plant.gyro.turn_on_bias = Some(bias);
        let truth = grade_error.unwrap_or(0.01);
        let benchmark = umbmark::benchmark(&s, 1).unwrap();
        let fitted = umbmark::gyro_scale(&s, &benchmark).unwrap();
        assert!((fitted.scale_error - truth).abs() < 2e-4, "{fitted:?} against {truth}");
        assert!((fitted.bias - f64::to_radians(bias)).abs() < 2e-4, "{fitted:?} against {bias} deg/s");
        assert!(fitted.scale_sigma > 0.0 && fitted.scale_sigma < 0.01, "{fitted:?}");
        let (result, calibrated) = umbmark::calibrate(&s, 1, 1).unwrap();
        assert_eq!(calibrated.controller.gyro_lsb_per_dps, Some(131.0 * (1.0 + result.gyro_scale.scale_error)));
        assert_eq!(calibrated.controller.ekf_gyro_scale_sigma, Some(result.gyro_scale.scale_sigma));
    }
}
