//! The matrix on Dask distributed (`python -m agv_matrix`, from the agv-matrix wheel that `cargo xtask test`
//! installs into the venv), on the loopback interface, with two replicates a cell: byte-identical to `agv matrix`
//! (cells.csv too), a worker killed, the driver killed and resumed, a worker's long-lived `agv matrix run` dead
//! or dying on a chunk, a worker with another agv refused (tests/python/dask_matrix.py).

use agv_tests::{python, python_script, temp_dir};

#[test]
fn the_dask_driver_gives_the_local_matrix_files_through_failures() {
    let agv = python().parent().unwrap().join("agv");
    assert!(
        agv.exists(),
        "{} is missing: run the tests with `cargo xtask test` (it installs the agv-matrix wheel)",
        agv.display()
    );
    let work = temp_dir("dask");
    let out = python_script("dask_matrix.py", &[work.to_str().unwrap()]);
    assert_eq!(out.matches("ok:").count(), 5, "{out}");
    let _ = std::fs::remove_dir_all(&work);
}

/// `agv tune` on Dask (`python -m agv_matrix tune`, tests/python/dask_tune.py): tune.json and the tune's other
/// files byte-identical to a local tune's, with a LocalCluster, with a worker killed mid-tune, and with the
/// driver killed and restarted.
#[test]
fn the_tune_on_dask_gives_the_local_tune_s_files_through_failures() {
    let agv = python().parent().unwrap().join("agv");
    assert!(agv.exists(), "{} is missing: run the tests with `cargo xtask test`", agv.display());
    let work = temp_dir("dask-tune");
    let out = python_script("dask_tune.py", &[work.to_str().unwrap()]);
    assert_eq!(out.matches("ok:").count(), 3, "{out}");
    let _ = std::fs::remove_dir_all(&work);
}
