//! `agv simulate --monte-carlo N`: the EKF's consistency over N draws, written as consistency.csv/json/png; bad
//! counts and another estimator refused with exit code 2; the same draws give the same bytes.

mod common;

use common::{agv, arg, stderr, temp};

const EKF: &str = "plant = \"physics\"\nstop_time = 12.0\n[controller]\nestimator = \"ekf\"\n\
                   [physics_plant.gyro]\ngrade = \"adis16448\"\n";

fn monte_carlo(dir: &std::path::Path, scenario: &str, draws: &str) -> std::process::Output {
    let file = dir.join("scenario.toml");
    std::fs::write(&file, scenario).unwrap();
    let out = dir.join("out");
    agv(&["simulate", "--scenario", arg(&file), "--monte-carlo", draws, "--out", arg(&out)])
}

#[test]
fn the_ensemble_is_written_with_its_bands_and_repeats_to_the_byte() {
    let dir = temp("monte-carlo");
    let out = monte_carlo(&dir, EKF, "4");
    assert!(out.status.success(), "{}", stderr(&out));
    let csv = std::fs::read_to_string(dir.join("out/consistency.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("t,mean_nees,nees_lo,nees_hi,mean_nis,nis_lo,nis_hi,slip_gated_share"));
    let rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
    // 7 s on the path (12 s less the 5 s standstill), a sample every 0.1 s, the first without a NEES.
    assert!((65..=70).contains(&rows.len()), "{}", rows.len());
    // The band of the mean of 4 chi-square(3): chi-square(12) / 4, 95 % in [1.10, 5.84]; of chi-square(1):
    // chi-square(4) / 4, [0.12, 2.79] (the cube-root approximation, to 2 %).
    let close = |a: f64, b: f64| (a / b - 1.0).abs() < 0.02;
    assert!(close(rows[0][2], 1.10) && close(rows[0][3], 5.84), "{:?}", rows[0]);
    assert!(rows.iter().all(|r| r[1] > 0.0 && r[4] >= 0.0 && (0.0..=1.0).contains(&r[7])));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("out/consistency.json")).unwrap()).unwrap();
    assert_eq!(json["draws"], 4);
    assert!(json["final_position_drift"]["median"].as_f64().unwrap() > 0.0);
    assert!(dir.join("out/consistency.png").exists());
    // The draws run on all cores; their result does not depend on it.
    let again = temp("monte-carlo-again");
    assert!(monte_carlo(&again, EKF, "4").status.success());
    assert_eq!(csv, std::fs::read_to_string(again.join("out/consistency.csv")).unwrap());
}

#[test]
fn bad_counts_and_other_estimators_are_refused_with_exit_code_2() {
    let dir = temp("monte-carlo-bad");
    for (scenario, draws, expected) in [
        (EKF, "1", "--monte-carlo"),
        (EKF, "100000", "--monte-carlo"),
        ("plant = \"physics\"\n", "4", "controller.estimator"),
    ] {
        let out = monte_carlo(&dir, scenario, draws);
        assert_eq!(out.status.code(), Some(2), "{draws}: {}", stderr(&out));
        assert!(stderr(&out).contains(expected), "{}", stderr(&out));
    }
}

#[test]
fn bad_estimator_and_gyro_values_are_refused_by_name() {
    let dir = temp("ekf-bad-values");
    for (toml, expected) in [
        ("[controller]\nestimator = \"ekf\"\nekf_encoder_noise = -1.0\n", "ekf_encoder_noise"),
        ("[controller]\nestimator = \"ekf\"\nekf_gyro_noise_density = nan\n", "ekf_gyro_noise_density"),
        ("[controller]\nestimator = \"ekf\"\nekf_gyro_scale_sigma = 0.9\n", "ekf_gyro_scale_sigma"),
        ("[controller]\nestimator = \"ekf\"\nekf_radius_ratio_sigma = -0.1\n", "ekf_radius_ratio_sigma"),
        ("[controller]\nestimator = \"ekf\"\nekf_slip_gate = 0.5\n", "ekf_slip_gate"),
        ("[controller]\nestimator = \"ekf\"\nekf_along_slip_noise = -1e-6\n", "ekf_along_slip_noise"),
        ("[controller]\nestimator = \"ekf\"\nekf_lateral_slip_noise = inf\n", "ekf_lateral_slip_noise"),
        ("[controller]\nestimator = \"ekf\"\nekf_turn_scale_sigma = -0.05\n", "ekf_turn_scale_sigma"),
        ("[controller]\nestimator = \"ekf\"\nekf_turn_scale_walk = nan\n", "ekf_turn_scale_walk"),
        ("[controller]\nestimator = \"ekf\"\nekf_travel_scale_sigma = 0.9\n", "ekf_travel_scale_sigma"),
        // The plant's gyro is checked before the controller's defaults are derived from it.
        ("[physics_plant.gyro]\nbias_correlation_time = 0.0\n", "gyro.bias_correlation_time"),
        ("[physics_plant.gyro]\nnoise_density = -0.01\n", "gyro.noise_density"),
    ] {
        let file = dir.join("bad.toml");
        std::fs::write(&file, toml).unwrap();
        let out = agv(&["simulate", "--no-plots", "--out", arg(&dir), "--scenario", arg(&file)]);
        assert_eq!(out.status.code(), Some(2), "{toml}: {}", stderr(&out));
        assert!(stderr(&out).contains(expected), "{toml}: {}", stderr(&out));
    }
}

/// The 50-draw mean NEES and NIS of `scenario` (docs/consistency) with `replace`'s pairs substituted.
fn consistency(scenario: &str, replace: &[(&str, &str)]) -> (f64, f64) {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
    let mut text = std::fs::read_to_string(root.join(format!("docs/consistency/{scenario}.toml"))).unwrap();
    for (from, to) in replace {
        assert!(text.contains(from), "{scenario}: `{from}` moved");
        text = text.replace(from, to);
    }
    let dir = temp(&format!("monte-carlo-{scenario}-{}", replace.len()));
    let out = monte_carlo(&dir, &text, "50");
    assert!(out.status.success(), "{}", stderr(&out));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("out/consistency.json")).unwrap()).unwrap();
    (json["mean_nees"].as_f64().unwrap(), json["mean_nis"].as_f64().unwrap())
}

/// Set for its floor (book/src/estimators.md, "Is the EKF consistent?"), the EKF's mean NEES and NIS over 50
/// draws lie in the 95 % bands of a 50-run mean, [2.36, 3.72] and [0.65, 1.43], on the dry floor with the
/// ADIS16448 class and on the wet one with the MPU-6050 class. Without the travel's scale error, which carries
/// the wet floor's along-track slip, the NEES is far above its band.
#[test]
fn the_filter_set_for_its_floor_is_consistent_on_the_physics_plant() {
    for scenario in ["dry_adis16448", "wet_mpu6050"] {
        let (nees, nis) = consistency(scenario, &[]);
        assert!((2.36..=3.72).contains(&nees), "{scenario}: mean NEES {nees}");
        assert!((0.65..=1.43).contains(&nis), "{scenario}: mean NIS {nis}");
    }
    let (nees, _) = consistency("wet_mpu6050", &[("ekf_travel_scale_sigma = 0.02", "ekf_travel_scale_sigma = 0")]);
    assert!(nees > 10.0, "without the travel's scale error: mean NEES {nees}");
}
