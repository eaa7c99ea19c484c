//! Shared helpers of the end-to-end tests in `tests/tests/`: where the FMUs and the pinned Python tools are,
//! and the native closed loop they are compared with.

pub mod abi;
pub mod required;
mod scratch;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The workspace root.
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().to_path_buf()
}

/// Path of a packaged FMU, `version` "2.0" or "3.0". Fails with advice when it was not built.
pub fn fmu(version: &str, model: &str) -> PathBuf {
    let dir = std::env::var("AGV_FMU_DIR").map(PathBuf::from).unwrap_or_else(|_| root().join("target/fmu"));
    let path = dir.join(version).join(format!("{model}.fmu"));
    assert!(path.exists(), "{} is missing: run the tests with `cargo xtask test` (it builds the FMUs)", path.display());
    path
}

/// An FMI 2 co-simulation instance of `import` through the `fmi` crate, started at 0 s with its default
/// parameters and out of initialization mode.
pub fn initialized_fmi2(import: &fmi::fmi2::import::Fmi2Import, name: &str) -> fmi::fmi2::instance::InstanceCS {
    use fmi::fmi2::instance::Common as _;
    let mut instance = import.instantiate_cs(name, false, true).unwrap();
    instance.setup_experiment(None, 0.0, None).unwrap();
    instance.enter_initialization_mode().unwrap();
    instance.exit_initialization_mode().unwrap();
    instance
}

/// The venv's python with the pinned fmpy and libcosimpy.
pub fn python() -> PathBuf {
    let path = std::env::var("AGV_PYTHON").map(PathBuf::from).unwrap_or_else(|_| root().join(".venv/bin/python"));
    assert!(path.exists(), "{} is missing: run the tests with `cargo xtask test` (it makes the venv)", path.display());
    path
}

/// Runs a command and returns its output, printing it so that a failing test shows what the tool said.
pub fn run(command: &mut Command) -> Output {
    let output = command.output().unwrap_or_else(|e| panic!("cannot run {command:?}: {e}"));
    println!("$ {command:?}\n{}{}", String::from_utf8_lossy(&output.stdout), String::from_utf8_lossy(&output.stderr));
    output
}

/// The fmpy command line of the venv.
pub fn fmpy(args: &[&str]) -> Output {
    let fmpy = python().parent().unwrap().join("fmpy");
    run(Command::new(fmpy).args(args))
}

/// `fmpy simulate FMU OPTIONS --output-file CSV`, asserted to succeed; the CSV's header and rows.
pub fn fmpy_simulate(fmu: &Path, options: &[&str], csv: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let (fmu_arg, csv_arg) = (fmu.to_str().unwrap(), csv.to_str().unwrap());
    let out = fmpy(&[&["simulate", fmu_arg], options, &["--output-file", csv_arg]].concat());
    assert!(out.status.success(), "fmpy simulate {fmu_arg}: {}", String::from_utf8_lossy(&out.stderr));
    read_csv(csv)
}

/// Runs one of the scripts in tests/python with the venv's python; asserts that it succeeded.
pub fn python_script(script: &str, args: &[&str]) -> String {
    let path = root().join("tests/python").join(script);
    let output = run(Command::new(python()).arg(path).args(args));
    let stdout = String::from_utf8_lossy(&output.stdout).into_owned();
    assert!(output.status.success(), "{script} failed:\n{stdout}\n{}", String::from_utf8_lossy(&output.stderr));
    stdout
}

/// A fresh temporary folder for one test (see [`scratch`]).
pub fn temp_dir(name: &str) -> PathBuf {
    scratch::scratch_dir(name)
}

/// Reads a CSV written by fmpy: header names and rows of numbers (True/False as 1/0).
pub fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(|h| h.trim_matches('"').to_string()).collect();
    let rows = lines
        .map(|l| {
            l.split(',')
                .map(|v| match v {
                    "True" => 1.0,
                    "False" => 0.0,
                    v => v.parse().unwrap_or_else(|_| panic!("not a number: {v}")),
                })
                .collect()
        })
        .collect();
    (header, rows)
}

/// Every output of AgvController, by name, as the native run has it: written here independently of the FMU's
/// table, so that a swapped or misbound row fails.
pub fn controller_expected(c: &agv_controller::ControlOutput) -> Vec<(&'static str, f64)> {
    vec![
        ("wheelSpeedRightCmd", c.wheel_commands.right),
        ("wheelSpeedLeftCmd", c.wheel_commands.left),
        ("vCmd", c.speed),
        ("wCmd", c.turn_rate),
        ("xEst", c.estimate.x),
        ("yEst", c.estimate.y),
        ("thetaEst", c.estimate.theta),
        ("refX", c.reference.pose.x),
        ("refY", c.reference.pose.y),
        ("refTheta", c.reference.pose.theta),
        ("refV", c.reference.speed),
        ("refW", c.reference.turn_rate),
        ("e1", c.error.tangential),
        ("e2", c.error.lateral),
        ("e3", c.error.heading),
        ("lyapunov", c.lyapunov),
        ("limitActive", c.limits.any() as u8 as f64),
        ("finished", c.reference.finished as u8 as f64),
        ("gyroBias", c.filter.bias),
        ("varianceX", c.filter.covariance[0][0]),
        ("varianceY", c.filter.covariance[1][1]),
        ("varianceTheta", c.filter.covariance[2][2]),
        ("varianceBias", c.filter.covariance[3][3]),
        ("covarianceXY", c.filter.covariance[0][1]),
        ("covarianceXTheta", c.filter.covariance[0][2]),
        ("covarianceYTheta", c.filter.covariance[1][2]),
        ("gyroInnovation", c.innovation.value),
        ("gyroInnovationVariance", c.innovation.variance),
        ("gyroScaleError", c.filter.scale),
        ("varianceScale", c.filter.covariance[4][4]),
        ("radiusRatioError", c.filter.radius_ratio),
        ("varianceRadiusRatio", c.filter.covariance[5][5]),
        ("turnScaleError", c.filter.turn_scale),
        ("varianceTurnScale", c.filter.covariance[8][8]),
        ("travelScaleError", c.filter.travel_scale),
        ("varianceTravelScale", c.filter.covariance[9][9]),
        ("slipGated", c.innovation.slip_gated as u8 as f64),
    ]
}
