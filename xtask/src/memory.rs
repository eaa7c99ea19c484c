//! The memory table of `cargo xtask bench` (Linux: it reads /proc): peak resident memory of `agv matrix` (run,
//! then report alone) on ideal-plant matrices of growing size, to show what grows with the case count and what
//! does not.

use std::path::Path;
use std::process::Command;

/// Levels per axis of the two axes measured: 2,025 and 20,164 cases, a tenfold step that shows the per-case
/// growth.
const LEVELS: [usize; 2] = [45, 142];

/// A matrix of `levels` x `levels` short ideal-plant cases that all pass (no scenario file per case to write).
fn spec(levels: usize) -> String {
    format!(
        "[base]\nstop_time = 0.3\n[axes]\n\
         \"controller.k1\" = {{ range = {{ start = 1.0, stop = 20.0, num = {levels} }} }}\n\
         \"controller.k3\" = {{ range = {{ start = 0.5, stop = 3.0, num = {levels} }} }}\n\
         [criteria]\nfinal_goal_distance = inf\nfinal_heading_error = inf\nmax_lateral_error = \
         inf\nfinal_position_drift = inf\n"
    )
}

/// The peak resident memory (kB) that the kernel has seen of process `pid` so far (`VmHWM`), if it still runs.
fn high_water_kb(pid: u32) -> Option<i64> {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// Runs `command` to the end; its peak resident memory (kB): the kernel's high-water mark, read every 5 ms while
/// it runs (the mark only rises, so only the last 5 ms can escape it).
fn peak_kb(command: &mut Command) -> Result<i64, String> {
    let mut child = command.stdout(std::process::Stdio::null()).spawn().map_err(|e| format!("{command:?}: {e}"))?;
    let mut peak = 0;
    loop {
        if let Some(kb) = high_water_kb(child.id()) {
            peak = peak.max(kb);
        }
        match child.try_wait().map_err(|e| e.to_string())? {
            Some(status) if status.success() => return Ok(peak),
            Some(status) => return Err(format!("{command:?} failed ({status})")),
            None => std::thread::sleep(std::time::Duration::from_millis(5)),
        }
    }
}

/// Builds the release `agv`, measures each size and prints the table.
pub fn table(cargo: &str) -> Result<(), String> {
    let agv = crate::bench::release_agv(cargo)?;
    let work = crate::target_dir().join("memory-bench");
    println!(
        "\n| matrix (ideal plant, two axes) | `agv matrix` peak RSS | `agv matrix report` peak RSS |\n| --- | \
        --- | --- |"
    );
    for levels in LEVELS {
        let cases = levels * levels;
        let dir = work.join(cases.to_string());
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&work).map_err(|e| e.to_string())?;
        let spec_file = work.join(format!("{cases}.toml"));
        std::fs::write(&spec_file, spec(levels)).map_err(|e| e.to_string())?;
        let run = peak_kb(Command::new(&agv).arg("matrix").arg(&spec_file).arg("--out").arg(&dir))?;
        let report = peak_kb(Command::new(&agv).args(["matrix", "report"]).arg(&dir))?;
        println!("| {cases} cases | {:.1} MB | {:.1} MB |", run as f64 / 1e3, report as f64 / 1e3);
        remove(&dir)?;
    }
    Ok(())
}

fn remove(dir: &Path) -> Result<(), String> {
    std::fs::remove_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))
}
