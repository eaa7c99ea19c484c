//! The whole-process table of `cargo xtask bench`: `agv simulate` of the paper's scenario on the physics plant as
//! a user runs it, start to exit, with and without its plots: what the CSV, the JSON, the PNGs and the process
//! cost beyond the simulation that criterion times alone.

use std::process::Command;
use std::time::Instant;

/// Runs per row: the median is printed.
const RUNS: usize = 11;

/// Median wall time (ms) of `RUNS` runs of `agv simulate` with `extra` arguments.
fn median_ms(agv: &std::path::Path, out: &std::path::Path, extra: &[&str]) -> Result<f64, String> {
    let mut times = Vec::with_capacity(RUNS);
    for _ in 0..RUNS {
        let start = Instant::now();
        let status = Command::new(agv)
            .arg("simulate")
            .arg("--out")
            .arg(out)
            .args(extra)
            .stdout(std::process::Stdio::null())
            .status()
            .map_err(|e| e.to_string())?;
        if !status.success() {
            return Err(format!("agv simulate {extra:?} failed ({status})"));
        }
        times.push(start.elapsed().as_secs_f64() * 1e3);
    }
    times.sort_by(f64::total_cmp);
    Ok(times[RUNS / 2])
}

/// Builds the release `agv` and prints the table.
pub fn table(cargo: &str) -> Result<(), String> {
    let agv = crate::bench::release_agv(cargo)?;
    let out = crate::target_dir().join("process-bench");
    println!("\n| `agv simulate`, paper scenario, physics plant, whole process | median of {RUNS} |\n| --- | --- |");
    for (label, extra) in [("with plots", &[][..]), ("--no-plots", &["--no-plots"][..])] {
        println!("| {label} | {:.1} ms |", median_ms(&agv, &out, extra)?);
    }
    std::fs::remove_dir_all(&out).map_err(|e| e.to_string())
}
