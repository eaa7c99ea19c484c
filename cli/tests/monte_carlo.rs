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

/// The side slip that the encoders cannot see is what kept the EKF's mean NEES far out of its band on the physics
/// plant: with `ekf_lateral_slip_noise` the brush law's dry floor (ADIS16448 class, 50 draws) comes into the 95 %
/// band of a 50-run mean, [2.36, 3.72]; without it, it is ten times the band (book/src/estimators.md).
#[test]
fn the_side_slip_noise_brings_the_mean_nees_into_its_band() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
    let scenario = std::fs::read_to_string(root.join("docs/consistency/brush_dry_adis16448.toml")).unwrap();
    assert!(scenario.contains("ekf_lateral_slip_noise = 3e-6"), "the scenario's side slip moved");
    for (noise, band) in [("3e-6", 2.36..=3.72), ("0.0", 20.0..=40.0)] {
        let dir = temp(&format!("monte-carlo-side-slip-{noise}"));
        let text = scenario.replace("ekf_lateral_slip_noise = 3e-6", &format!("ekf_lateral_slip_noise = {noise}"));
        let out = monte_carlo(&dir, &text, "50");
        assert!(out.status.success(), "{}", stderr(&out));
        let json: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join("out/consistency.json")).unwrap()).unwrap();
        let nees = json["mean_nees"].as_f64().unwrap();
        assert!(band.contains(&nees), "side slip {noise}: mean NEES {nees} outside {band:?}");
    }
}
