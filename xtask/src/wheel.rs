//! The `agv-matrix` wheel (python/): the Dask driver and the `agv` binary, built with maturin and installed
//! into the test venv, as a user's `pip install ./python` would, but with the dev profile that `cargo test`
//! builds too (optimised, with debug assertions): a release build here would compile the whole tree once
//! more with fat LTO for no test's sake, since the Dask test compares the wheel's results with the test
//! build's `agv` to the byte whatever the profile.

use crate::{root, run};
use std::path::Path;
use std::process::Command;

/// Builds the wheel into target/wheels and installs it into the venv of `python`.
pub fn build_and_install(python: &Path) -> Result<(), String> {
    let bin = python.parent().ok_or("the venv's python has no folder")?;
    let wheels = crate::target_dir().join("wheels");
    let _ = std::fs::remove_dir_all(&wheels);
    run(Command::new(bin.join("maturin"))
        .current_dir(root().join("python"))
        .args(["build", "--profile", "dev", "--quiet", "--out"])
        .arg(&wheels))?;
    let wheel = std::fs::read_dir(&wheels)
        .map_err(|e| format!("{}: {e}", wheels.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .find(|p| p.extension().is_some_and(|x| x == "whl"))
        .ok_or("maturin wrote no wheel")?;
    // The pinned dask and distributed come from tests/requirements.txt; the wheel brings the driver and agv.
    run(Command::new(python)
        .args(["-m", "pip", "install", "--quiet", "--disable-pip-version-check", "--no-deps", "--force-reinstall"])
        .arg(&wheel))
}
