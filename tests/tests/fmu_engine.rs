//! `agv matrix --engine fmu`: the cases run through the shipped FMUs (loaded with the `fmi` crate) give the
//! native metrics to the bit, FMI 2 and 3, Gauss-Seidel and Jacobi; a controller FMU given with
//! `--controller-fmu` takes its parameters from `[controller_fmu]`; what the FMUs cannot carry is refused.

use agv_fmu_engine::{FmuEngine, FmuEngineOptions};
use agv_matrix::runner::KeepTrajectories;
use agv_matrix::{run_matrix, Engine, MatrixError, NativeEngine, Options, Spec};
use agv_tests::{root, temp_dir};
use std::path::{Path, PathBuf};

fn fmu_dir() -> PathBuf {
    let dir = std::env::var("AGV_FMU_DIR").map(PathBuf::from).unwrap_or_else(|_| root().join("target/fmu"));
    assert!(
        dir.join("2.0/AgvPlant.fmu").exists(),
        "{} lacks the FMUs: run the tests with `cargo xtask test`",
        dir.display()
    );
    dir
}

/// Which engine a test matrix runs on.
enum EngineChoice {
    Native,
    /// The FMUs of this FMI version, with another controller FMU.
    Fmu(u8, Option<PathBuf>),
}

fn fmu(version: u8, controller_fmu: Option<PathBuf>) -> EngineChoice {
    EngineChoice::Fmu(version, controller_fmu)
}

/// Runs `text` on `engine` into a fresh folder; the folder, or the refusal (of the engine or of the run).
fn matrix(name: &str, text: &str, engine: EngineChoice) -> Result<PathBuf, MatrixError> {
    let out = temp_dir(name);
    let spec = Spec::from_toml(text).unwrap();
    let engine: Box<dyn Engine> = match engine {
        EngineChoice::Native => Box::new(NativeEngine),
        EngineChoice::Fmu(fmi_version, controller_fmu) => {
            let options = FmuEngineOptions {
                fmu_dir: fmu_dir(),
                fmi_version,
                controller_fmu,
                controller_parameters: spec.controller_fmu.clone(),
            };
            Box::new(FmuEngine::new(&options).map_err(|e| MatrixError::input("the fmu engine", e.to_string()))?)
        }
    };
    let options = Options { out: out.clone(), jobs: 2, force: false, keep: KeepTrajectories::All, mcap: false };
    run_matrix(&spec, text, &options, engine.as_ref()).map(|()| out)
}

/// cases.csv without its hash column (the engine is part of the hash).
fn cases_without_hashes(dir: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(dir.join("cases.csv")).unwrap();
    text.lines()
        .map(|l| {
            let mut fields: Vec<&str> = l.splitn(3, ',').collect();
            fields.remove(1);
            fields.join(",")
        })
        .collect()
}

const SPEC: &str = r#"
[base]
plant = "physics"
stop_time = 20.0
[[linked]]
keys = ["physics_plant.tire.mu_adhesion", "physics_plant.tire.mu_slide"]
values = [[0.35, 0.26], [0.8, 0.6]]
[axes]
"physics_plant.body.payload_mass" = { values = [0.0, 30.0] }
"controller.wheel_radius" = { values = [0.051, 0.0515] }
"#;

#[test]
fn the_fmu_engine_gives_the_native_metrics_to_the_bit() {
    for coupling in ["gauss_seidel", "jacobi"] {
        let text = SPEC.replace("stop_time = 20.0", &format!("stop_time = 20.0\ncoupling = \"{coupling}\""));
        let native =
            cases_without_hashes(&matrix(&format!("engine-native-{coupling}"), &text, EngineChoice::Native).unwrap());
        assert_eq!(native.len(), 9, "{native:?}");
        assert!(native.iter().skip(1).all(|l| l.contains(",ok,")), "{native:?}");
        for version in [2, 3] {
            let fmu = cases_without_hashes(
                &matrix(&format!("engine-fmu{version}-{coupling}"), &text, fmu(version, None)).unwrap(),
            );
            assert_eq!(fmu, native, "FMI {version}, {coupling}");
        }
    }
}

/// The limited speed profile, the drives' setpoint ramp and the brush tyre, each a row of the FMUs' tables.
const MOTION_SPEC: &str = r#"
[base]
plant = "physics"
stop_time = 15.0
controller.reference_speed = 0.2
controller.speed_profile = "limited"
[axes]
"physics_plant.drive.setpoint_ramp" = { values = [0.0, 20.0] }
"physics_plant.tire.model" = { values = ["regularised", "brush"] }
"#;

#[test]
fn the_fmu_engine_runs_the_speed_profile_the_ramp_and_the_brush_tyre_as_native() {
    let native = cases_without_hashes(&matrix("engine-motion-native", MOTION_SPEC, EngineChoice::Native).unwrap());
    assert_eq!(native.len(), 5, "{native:?}");
    assert!(native.iter().skip(1).all(|l| l.contains(",ok,")), "{native:?}");
    // The four cases differ from each other: each row reaches the model.
    let distinct: std::collections::BTreeSet<String> =
        native.iter().skip(1).map(|l| l.split(',').skip(3).collect::<Vec<_>>().join(",")).collect();
    assert_eq!(distinct.len(), 4, "{native:?}");
    for version in [2, 3] {
        let fmu = cases_without_hashes(
            &matrix(&format!("engine-motion-fmu{version}"), MOTION_SPEC, fmu(version, None)).unwrap(),
        );
        assert_eq!(fmu, native, "FMI {version}");
    }
}

/// The EKF on the measuring wheels with two ceiling beacons: the readings pass between the FMUs as natively.
const FIXES_SPEC: &str = r#"
[base]
plant = "physics"
stop_time = 20.0
controller.estimator = "ekf"
controller.odometry_source = "measuring"
physics_plant.measuring_wheels.enabled = true
physics_plant.beacon_receiver.enabled = true
beacons = [{ x = 0.0, y = 2.0, height = 2.5 }, { x = 2.0, y = 0.0, height = 2.5 }]
[axes]
"physics_plant.body.payload_mass" = { values = [0.0, 30.0] }
"#;

#[test]
fn the_fmu_engine_passes_the_beacons_and_the_measuring_wheels_as_native() {
    let native = cases_without_hashes(&matrix("engine-fixes-native", FIXES_SPEC, EngineChoice::Native).unwrap());
    assert_eq!(native.len(), 3, "{native:?}");
    let header: Vec<&str> = native[0].split(',').collect();
    let ranges = header.iter().position(|h| *h == "range_updates").unwrap();
    for line in &native[1..] {
        assert!(line.contains(",ok,"), "{line}");
        let fused: f64 = line.split(',').nth(ranges).unwrap().parse().unwrap();
        assert!(fused > 50.0, "{fused} range updates: {line}");
    }
    for version in [2, 3] {
        let fmu = cases_without_hashes(
            &matrix(&format!("engine-fixes-fmu{version}"), FIXES_SPEC, fmu(version, None)).unwrap(),
        );
        assert_eq!(fmu, native, "FMI {version}");
    }
}

#[test]
fn the_fmu_engine_logs_the_ekf_consistency_as_native() {
    // The EKF's innovation and its whole pose covariance are FMU outputs: the kept trajectory, with its NIS and
    // NEES columns, is the native one to the byte.
    // With a gyro that has noise, so that the bias, scale, radius and turn scale states and the slip gate all act.
    let text = "[base]\nplant = \"physics\"\nstop_time = 12.0\ncontroller.estimator = \
        \"ekf\"\nphysics_plant.gyro.grade = \"mpu6050\"\ncontroller.ekf_turn_scale_sigma = 0.05\n\
        controller.ekf_turn_scale_walk = 0.02\ncontroller.ekf_travel_scale_sigma = 0.01\n[axes]\n\
        \"physics_plant.body.payload_mass\" = { values = [0.0] }\n";
    let native = matrix("engine-ekf-native", text, EngineChoice::Native).unwrap();
    let trajectory = |dir: &Path| std::fs::read_to_string(dir.join("trajectories/c0000.csv")).unwrap();
    let expected = trajectory(&native);
    let header = expected.lines().next().unwrap();
    assert!(
        header.ends_with(",nis,slip_gated,nees,turn_scale,travel_scale,var_turn_scale,var_travel_scale"),
        "{header}"
    );
    for version in [2, 3] {
        let fmu = matrix(&format!("engine-ekf-fmu{version}"), text, fmu(version, None)).unwrap();
        assert!(trajectory(&fmu) == expected, "FMI {version}: the kept trajectory differs from the native one");
    }
}

#[test]
fn another_controller_fmu_takes_its_parameters_from_the_controller_fmu_table() {
    // Our own controller FMU, given as someone else's: the scenario's controller parameters are not set on it,
    // [controller_fmu] is; with k2 = 2000 there it runs as the native controller with k2 = 2000.
    let own = fmu_dir().join("2.0/AgvController.fmu");
    let base = "[base]\nplant = \"physics\"\nstop_time = 15.0\n[axes]\n\"physics_plant.body.payload_mass\" = { values \
        = [0.0, 30.0] }\n";
    let native = cases_without_hashes(
        &matrix("engine-foreign-native", &format!("{base}[base.controller]\nk2 = 2000.0\n"), EngineChoice::Native)
            .unwrap(),
    );
    let foreign = cases_without_hashes(
        &matrix("engine-foreign-fmu", &format!("{base}[controller_fmu]\nk2 = 2000.0\n"), fmu(2, Some(own.clone())))
            .unwrap(),
    );
    assert_eq!(foreign, native);
    // Unknown variables and values of the wrong type are refused before anything runs.
    for (table, expected) in [("bogus = 1.0", "no such variable"), ("encoderCountsPerRev = 2.5", "Integer")] {
        match matrix("engine-foreign-bad", &format!("{base}[controller_fmu]\n{table}\n"), fmu(2, Some(own.clone()))) {
            Err(MatrixError::Input { reason, .. }) => assert!(reason.contains(expected), "{reason}"),
            other => panic!("{table}: {:?}", other.map(|_| ())),
        }
    }
    // [controller_fmu] with AgvController is refused too.
    assert!(matches!(
        matrix("engine-table-own", &format!("{base}[controller_fmu]\nk2 = 2000.0\n"), fmu(2, None)),
        Err(MatrixError::Input { .. })
    ));
}

#[test]
fn what_the_fmus_cannot_carry_is_refused_by_its_key() {
    let text = "[base]\nplant = \"physics\"\nstop_time = 5.0\n[axes]\n\"physics_plant.tire.nominal_load\" = { values \
        = [66.7, 80.0] }\n\"controller.path\" = { values = [\"paper\"] }\n";
    let dir = matrix("engine-carry", text, fmu(2, None)).unwrap();
    let cases = std::fs::read_to_string(dir.join("cases.csv")).unwrap();
    assert!(
        cases.contains("controller.path") && cases.contains("cannot be set through the AgvController FMU"),
        "{cases}"
    );
    let ideal = "[base]\nplant = \"ideal\"\nstop_time = 5.0\n[axes]\n\"controller.k1\" = { values = [9.0] }\n";
    let dir = matrix("engine-ideal", ideal, fmu(3, None)).unwrap();
    assert!(std::fs::read_to_string(dir.join("cases.csv")).unwrap().contains("physics plant FMU"));
}

/// The FMUs of FMI `version` as an engine.
fn fmu_engine(version: u8) -> FmuEngine {
    let options = FmuEngineOptions {
        fmu_dir: fmu_dir(),
        fmi_version: version,
        controller_fmu: None,
        controller_parameters: Default::default(),
    };
    FmuEngine::new(&options).unwrap()
}

/// The metrics of ledger lines by case id.
fn metrics_by_id(lines: &[u8]) -> std::collections::BTreeMap<String, serde_json::Value> {
    String::from_utf8_lossy(lines)
        .lines()
        .map(|l| {
            let record: serde_json::Value = serde_json::from_str(l).unwrap();
            (record["id"].as_str().unwrap().to_string(), record["metrics"].clone())
        })
        .collect()
}

#[test]
fn plan_and_run_carry_fmu_engine_cases_hashed_with_their_engine() {
    use agv_matrix::steps::{case_lines, run_cases, write_pending};
    let spec = Spec::from_toml(SPEC).unwrap();
    let native_lines = {
        let mut plan = Vec::new();
        write_pending(&spec, None, &mut plan).unwrap();
        let mut out = Vec::new();
        run_cases(case_lines(plan.as_slice(), ""), &NativeEngine, 2, &mut out).unwrap();
        out
    };
    let engine = fmu_engine(3);
    let fmu_spec = Spec { engine_tag: engine.tag().to_string(), ..spec.clone() };
    let mut plan = Vec::new();
    assert_eq!(write_pending(&fmu_spec, None, &mut plan).unwrap(), 8);
    // The plan's hashes are the engine's: a run on another engine refuses them.
    let mut refused = Vec::new();
    assert!(matches!(
        run_cases(case_lines(plan.as_slice(), ""), &NativeEngine, 1, &mut refused),
        Err(MatrixError::Input { reason, .. }) if reason.contains("another engine")
    ));
    let mut out = Vec::new();
    assert_eq!(run_cases(case_lines(plan.as_slice(), engine.tag()), &engine, 2, &mut out).unwrap(), 8);
    assert_eq!(metrics_by_id(&out), metrics_by_id(&native_lines));
}
