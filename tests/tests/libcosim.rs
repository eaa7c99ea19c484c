//! libcosim (the Open Simulation Platform's engine, through libcosimpy) runs the FMI 2 FMUs.

use agv_tests::{fmu, python_script};

#[test]
fn libcosim_runs_the_default_experiment_with_independent_instances() {
    let out = python_script("libcosim_run.py", &[fmu("2.0", "AgvController").to_str().unwrap()]);
    assert!(out.contains("ok: default experiment"), "{out}");
    assert_eq!(out.matches("independent").count(), 3, "{out}");
}
