//! `cargo xtask bench`: runs the criterion benchmarks and prints their means with real-time factors, then the
//! memory table, the whole-process table and the report page's table.

use crate::{root, run};
use std::process::Command;

/// (criterion id, label, simulated seconds per iteration)
const BENCHES: &[(&str, &str, f64)] = &[
    ("physics plant step 1 ms", "one physics step (1 ms)", 1e-3),
    ("controller sample", "one controller sample (0.1 s)", 0.1),
    ("controller sample, limited profile", "one controller sample, limited speed profile (0.1 s)", 0.1),
    ("limited profile plan, paper path", "planning the limited profile of the paper's path (44.6 s of motion)", 44.6),
    ("paper scenario 49 s/physics plant", "paper scenario, physics plant", 49.0),
    ("paper scenario 49 s/ideal plant", "paper scenario, ideal plant", 49.0),
    (
        "warehouse mission 549 s/EKF, markers and beacons",
        "warehouse-loop mission (102.9 m), EKF, markers and beacons",
        548.9,
    ),
    ("matrix/20 physics cases 2 jobs", "matrix: 20 paper-path physics cases, 2 jobs", 20.0 * 49.0),
    ("fmu engine 49 s/fmi2", "paper scenario, fmu engine (FMI 2 FMUs)", 49.0),
    ("fmu engine 49 s/fmi3", "paper scenario, fmu engine (FMI 3 FMUs)", 49.0),
    ("rapier step chassis and castor joint/forces set each step", "rapier's step alone, forces set each step", 1e-3),
    ("rapier step chassis and castor joint/untouched", "rapier's step alone, bodies untouched", 1e-3),
];

/// Mean time (s) of a benchmark from criterion's estimates.
fn mean(id: &str) -> Result<f64, String> {
    let path = crate::target_dir().join("criterion").join(id).join("new/estimates.json");
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    // "mean":{"confidence_interval":{...},"point_estimate":123.4,...} in ns.
    let at = text.find("\"mean\"").ok_or("no mean")?;
    let rest = &text[at..];
    let p = rest.find("\"point_estimate\":").ok_or("no point estimate")? + "\"point_estimate\":".len();
    let number: String =
        rest[p..].chars().take_while(|c| c.is_ascii_digit() || matches!(c, '.' | 'e' | 'E' | '-' | '+')).collect();
    number.parse::<f64>().map(|ns| ns * 1e-9).map_err(|e| e.to_string())
}

/// Builds the release `agv`, which the memory, process and page tables run, and returns its path.
pub fn release_agv(cargo: &str) -> Result<std::path::PathBuf, String> {
    run(Command::new(cargo).current_dir(root()).args(["build", "--release", "-p", "agv"]))?;
    Ok(crate::target_dir().join("release/agv"))
}

/// Runs the benchmarks (release build) and prints the table; `--table` prints it from the last run, `--memory`
/// `--process` and `--page` measure and print the memory table, the whole-process table or the report page's
/// table alone.
pub fn bench() -> Result<(), String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let only = std::env::args().nth(2);
    if only.as_deref() == Some("--memory") {
        return crate::memory::table(&cargo);
    }
    if only.as_deref() == Some("--process") {
        return crate::process::table(&cargo);
    }
    if only.as_deref() == Some("--page") {
        return crate::page::table(&cargo, &crate::venv::ensure()?);
    }
    if only.as_deref() != Some("--table") {
        // The fmu engine's rows load the FMUs that `cargo xtask fmu` builds.
        crate::system::ensure()?;
        crate::fmu::build(&crate::venv::ensure()?, crate::fmu::Shipped::Check)?;
        run(Command::new(&cargo).current_dir(root()).args(["bench", "-p", "agv-tests", "--bench", "closed_loop"]))?;
    }
    println!("\n| benchmark | mean | real-time factor (one core; the matrix row: both) |\n| --- | --- | --- |");
    for (id, label, simulated) in BENCHES {
        let t = mean(id)?;
        let shown = if t < 1e-3 { format!("{:.2} us", t * 1e6) } else { format!("{:.1} ms", t * 1e3) };
        println!("| {label} | {shown} | {:.0}x |", simulated / t);
    }
    crate::memory::table(&cargo)?;
    crate::process::table(&cargo)?;
    crate::page::table(&cargo, &crate::venv::ensure()?)
}
