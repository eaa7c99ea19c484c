//! The FMUs judged by fmpy: validation, simulation from the command line, the native numbers through
//! `--input-file`, FMU states, and every bad input.

use agv_sim::{run as native_run, Scenario};
use agv_tests::{controller_expected, fmpy, fmpy_simulate, fmu, python_script, temp_dir};

const MODELS: [&str; 2] = ["AgvController", "AgvPlant"];
/// Every FMU, for the checks that need no model-specific names.
const ALL_MODELS: [&str; 3] = ["AgvController", "AgvPlant", "AgvSystem"];

#[test]
fn fmpy_validate_finds_no_problem() {
    for model in ALL_MODELS {
        for version in ["2.0", "3.0"] {
            let path = fmu(version, model);
            let out = fmpy(&["validate", path.to_str().unwrap()]);
            assert!(out.status.success(), "fmpy validate failed for {model} FMI {version}");
            assert!(String::from_utf8_lossy(&out.stdout).contains("No problems found"));
        }
    }
}

/// Standalone, with constant setpoints, the plant drives a circle of radius b (wR + wL) / (wR - wL) (no slip).
#[test]
fn fmpy_simulate_drives_the_plant_in_a_circle() {
    let dir = temp_dir("fmpy-plant");
    for version in ["2.0", "3.0"] {
        let csv = dir.join(format!("plant{version}.csv"));
        let start = ["--start-values", "wheelSpeedRightCmd", "2.0", "wheelSpeedLeftCmd", "1.0", "--stop-time", "60"];
        let (header, rows) = fmpy_simulate(&fmu(version, "AgvPlant"), &start, &csv);
        let col = |n: &str| header.iter().position(|h| h == n).unwrap();
        let (x, y): (Vec<f64>, Vec<f64>) = rows.iter().skip(100).map(|r| (r[col("x")], r[col("y")])).unzip();
        // Centre and radius of the circle from the extreme points after the start-up.
        let (min_x, max_x) = x.iter().fold((f64::MAX, f64::MIN), |(a, b), &v| (a.min(v), b.max(v)));
        let (min_y, max_y) = y.iter().fold((f64::MAX, f64::MIN), |(a, b), &v| (a.min(v), b.max(v)));
        let radius = 0.25 * ((max_x - min_x) + (max_y - min_y));
        let expected = 0.12 * (2.0 + 1.0) / (2.0 - 1.0);
        assert!((radius / expected - 1.0).abs() < 0.02, "FMI {version}: circle radius {radius} vs {expected}");
        assert!(rows.last().unwrap()[col("encoderRight")] > rows.last().unwrap()[col("encoderLeft")]);
    }
}

#[test]
fn fmpy_simulate_runs_the_default_experiment() {
    let dir = temp_dir("fmpy-simulate");
    for version in ["2.0", "3.0"] {
        let path = fmu(version, "AgvController");
        let csv = dir.join(format!("out{version}.csv"));
        let (header, rows) = fmpy_simulate(&path, &[], &csv);
        let col = |n: &str| header.iter().position(|h| h == n).unwrap();
        let last = rows.last().unwrap();
        // Default experiment: the trajectory (44.04 s) plus 5 s, at Ts.
        assert!((last[0] - 49.036937).abs() < 1e-3, "stop time {}", last[0]);
        assert_eq!(last[col("finished")], 1.0);
        assert!((last[col("refX")] - 1.4).abs() < 1e-12 && (last[col("refY")] - 1.4).abs() < 1e-12);
        assert!((rows[1][0] - 0.1).abs() < 1e-12, "step size {}", rows[1][0]);
    }
}

/// The native closed loop's encoder counts fed to the FMU by fmpy give the native commands, to the bit.
#[test]
fn input_file_reproduces_the_native_commands_bit_for_bit() {
    let native = native_run(&Scenario::paper()).unwrap();
    let dir = temp_dir("fmpy-input");
    let input = dir.join("counts.csv");
    let mut text = String::from("\"time\",\"encoderLeft\",\"encoderRight\"\n");
    let ts = 0.1;
    let mut left = 0;
    let mut right = 0;
    // Rebuild the counts the native controller saw: the plant's counts at each sample, from its increments.
    let per_count = std::f64::consts::TAU / 3200.0;
    for (k, row) in native.rows.iter().enumerate() {
        left += (row.control.wheel_increments.left / per_count).round() as i32;
        right += (row.control.wheel_increments.right / per_count).round() as i32;
        text.push_str(&format!("{:?},{left},{right}\n", k as f64 * ts));
    }
    std::fs::write(&input, text).unwrap();
    let stop = format!("{:?}", native.rows.last().unwrap().control.time + ts / 2.0);
    for version in ["2.0", "3.0"] {
        let output = dir.join(format!("out{version}.csv"));
        // fmpy sets inputs before each doStep and records after it: with steps of Ts/2 the rows at k Ts + Ts/2
        // hold the outputs of sample k, computed from the counts set at k Ts.
        let options = ["--input-file", input.to_str().unwrap(), "--output-interval", "0.05", "--stop-time", &stop];
        let (header, rows) = fmpy_simulate(&fmu(version, "AgvController"), &options, &output);
        let col = |n: &str| header.iter().position(|h| h == n).unwrap();
        let mut compared = 0;
        for (k, row) in native.rows.iter().enumerate() {
            let Some(fmu_row) = rows.get(2 * k + 1) else { break };
            assert!((fmu_row[0] - (k as f64 + 0.5) * ts).abs() < 1e-9, "row time {}", fmu_row[0]);
            let c = &row.control;
            let names =
                ["wheelSpeedRightCmd", "wheelSpeedLeftCmd", "vCmd", "wCmd", "xEst", "thetaEst", "e2", "lyapunov"];
            for (name, value) in controller_expected(c).into_iter().filter(|(name, _)| names.contains(name)) {
                assert_eq!(
                    fmu_row[col(name)].to_bits(),
                    value.to_bits(),
                    "FMI {version}, sample {k}, {name}: {} vs native {value}",
                    fmu_row[col(name)]
                );
            }
            compared += 1;
        }
        assert_eq!(compared, native.rows.len(), "FMI {version}: only {compared} samples compared");
    }
}

#[test]
fn fmu_state_round_trips_through_fmpy() {
    for model in MODELS {
        for (version, code) in [("2.0", "2"), ("3.0", "3")] {
            let out = python_script("state_roundtrip.py", &[fmu(version, model).to_str().unwrap(), code]);
            assert_eq!(out.matches("ok:").count(), 5, "{model}: {out}");
        }
    }
}

#[test]
fn bad_inputs_get_an_error_status_and_a_message() {
    for model in MODELS {
        for (version, code) in [("2.0", "2"), ("3.0", "3")] {
            let out = python_script("bad_inputs.py", &[fmu(version, model).to_str().unwrap(), code]);
            let announced: usize = out
                .lines()
                .find_map(|l| l.strip_prefix("checks: "))
                .and_then(|n| n.parse().ok())
                .unwrap_or_else(|| panic!("{model}: no check count: {out}"));
            assert!(announced > 20, "{model}: only {announced} checks announced");
            assert_eq!(out.matches("ok:").count(), announced, "{model}: {out}");
        }
    }
}

/// The one-command closed loop: `fmpy simulate AgvSystem.fmu` on a wet floor gives the native loop's rows to the bit
/// and shows the odometry drift, with no code.
#[test]
fn fmpy_simulate_of_the_system_fmu_is_the_native_closed_loop() {
    let dir = temp_dir("fmpy-system");
    let mut scenario = agv_sim::Scenario::default();
    scenario.physics_plant.tire.mu_adhesion = 0.3;
    scenario.physics_plant.tire.mu_slide = 0.22;
    let native = agv_sim::run(&scenario).unwrap();
    let stop = native.rows.last().unwrap().control.time;
    for version in ["2.0", "3.0"] {
        let csv = dir.join(format!("system-{version}.csv"));
        let wet = ["--start-values", "plant.frictionCoefficient", "0.3", "plant.slidingFrictionCoefficient", "0.22"];
        let stop = format!("{stop}");
        let timing = ["--stop-time", &stop, "--output-interval", "0.1"];
        let outputs = ["--output-variables", "plant.x", "plant.y", "controller.xEst", "drift"];
        let (header, rows) = fmpy_simulate(&fmu(version, "AgvSystem"), &[&wet[..], &timing, &outputs].concat(), &csv);
        let column = |name: &str| {
            header.iter().position(|h| h == name).unwrap_or_else(|| panic!("no column {name} in {header:?}"))
        };
        let drift = column("drift");
        assert_native_rows(&header, &rows, &native, version);
        for (k, (row, n)) in rows.iter().zip(&native.rows).enumerate() {
            assert_eq!(
                row[drift].to_bits(),
                n.truth.distance(&n.control.estimate).to_bits(),
                "FMI {version}, row {k}: drift"
            );
        }
        let last = rows.last().unwrap()[drift];
        assert!(last > 1e-3, "FMI {version}: a wet floor should show drift, got {last} m");
        println!("FMI {version}: final odometry drift on mu = 0.3: {:.1} mm", last * 1e3);
    }
}

/// The absolute fixes through the FMUs: `fmpy simulate AgvSystem.fmu` with the EKF and a floor of markers 0.1 m
/// apart (a grid on both parts, a reader on the plant) is the native loop over the same markers to the bit, and
/// the fixes hold its drift under the encoders' alone.
#[test]
fn fmpy_simulate_of_the_system_fmu_with_floor_markers_is_the_native_loop() {
    let dir = temp_dir("fmpy-markers");
    let grid = agv_fmu_floor::FloorGrid { spacing: 0.1, columns: 16, rows: 16, x: 0.0, y: 0.0 };
    let mut scenario = agv_sim::Scenario::default();
    scenario.physics_plant.tire.mu_adhesion = 0.3;
    scenario.physics_plant.tire.mu_slide = 0.22;
    scenario.controller.estimator = agv_controller::estimator::Estimator::Ekf;
    let without = agv_sim::run(&scenario).unwrap();
    scenario.physics_plant.marker_reader.enabled = true;
    scenario.markers = grid.markers();
    let native = agv_sim::run(&scenario).unwrap();
    let fused = native.rows.iter().filter(|r| r.control.fix.fused).count();
    assert!(fused > 10, "the native run fused {fused} fixes");
    let stop = native.rows.last().unwrap().control.time;
    let mut start_values: Vec<(String, &str)> = [
        ("controller.estimator", "2"),
        ("plant.markerReaderEnabled", "true"),
        ("plant.frictionCoefficient", "0.3"),
        ("plant.slidingFrictionCoefficient", "0.22"),
    ]
    .map(|(name, value)| (name.to_string(), value))
    .into();
    for part in ["controller", "plant"] {
        for (name, value) in [("markerGridSpacing", "0.1"), ("markerGridColumns", "16"), ("markerGridRows", "16")] {
            start_values.push((format!("{part}.{name}"), value));
        }
    }
    for version in ["2.0", "3.0"] {
        let csv = dir.join(format!("system-{version}.csv"));
        let path = fmu(version, "AgvSystem");
        let stop = format!("{stop}");
        let mut options = vec!["--start-values"];
        for (name, value) in &start_values {
            options.extend([name.as_str(), value]);
        }
        options.extend(["--stop-time", &stop, "--output-interval", "0.1", "--output-variables"]);
        options.extend(["plant.x", "plant.y", "plant.markerCount", "plant.markerId", "plant.markerValid"]);
        options.extend(["controller.xEst", "drift"]);
        let (header, rows) = fmpy_simulate(&path, &options, &csv);
        let column = |name: &str| header.iter().position(|h| h == name).unwrap();
        let drift = column("drift");
        assert_native_rows(&header, &rows, &native, version);
        let readings = rows.last().unwrap()[column("plant.markerCount")];
        assert!(readings > fused as f64 * 0.9, "FMI {version}: {readings} readings, {fused} fixes natively");
        assert_valid_in_view(&header, &rows, &grid, version);
        let (with_fixes, alone) = (rows.last().unwrap()[drift], agv_sim::Metrics::of(&without).final_position_drift);
        assert!(with_fixes < alone, "FMI {version}: drift {with_fixes} m with markers, {alone} m without");
        println!("FMI {version}: final drift {:.2} mm with markers, {:.2} mm without", with_fixes * 1e3, alone * 1e3);
    }
}

/// Where `markerValid` is set, the marker of the latest reading (`markerId` on `grid`) lies in the reader's
/// 0.1 m window about the robot's true position; and it is set on most rows of a floor of markers 0.1 m apart.
fn assert_valid_in_view(header: &[String], rows: &[Vec<f64>], grid: &agv_fmu_floor::FloorGrid, version: &str) {
    let column = |name: &str| header.iter().position(|h| h == name).unwrap();
    let (x, y, id, valid) =
        (column("plant.x"), column("plant.y"), column("plant.markerId"), column("plant.markerValid"));
    let markers = grid.markers();
    let mut set = 0;
    for row in rows.iter().filter(|row| row[valid] == 1.0) {
        set += 1;
        let marker = markers.iter().find(|m| f64::from(m.id) == row[id]).expect("a marker of the grid");
        // Half the window's diagonal, and 2 mm more: the flag falls at the first frame (30 a second) without the
        // marker, up to 1.7 mm further at 0.05 m/s.
        let off = (marker.x - row[x]).hypot(marker.y - row[y]);
        assert!(off <= 0.05 * 2f64.sqrt() + 2e-3, "FMI {version}: valid {off} m from marker {}", row[id]);
    }
    assert!(set * 2 > rows.len(), "FMI {version}: markerValid on {set} of {} rows", rows.len());
}

/// AgvSystem's rows through fmpy (`plant.x`, `plant.y`, `controller.xEst`) are the native run's, to the bit.
fn assert_native_rows(header: &[String], rows: &[Vec<f64>], native: &agv_sim::Run, version: &str) {
    let column = |name: &str| header.iter().position(|h| h == name).unwrap();
    let (x, y, x_est) = (column("plant.x"), column("plant.y"), column("controller.xEst"));
    assert_eq!(rows.len(), native.rows.len(), "FMI {version}: rows");
    for (k, (row, n)) in rows.iter().zip(&native.rows).enumerate() {
        assert_eq!(
            [row[x], row[y], row[x_est]].map(f64::to_bits),
            [n.truth.x, n.truth.y, n.control.estimate.x].map(f64::to_bits),
            "FMI {version}, row {k}"
        );
    }
}
