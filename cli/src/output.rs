//! The files of `agv simulate`: trajectory.csv and summary.json.

use agv_sim::{log, Run, Summary};
use std::io;
use std::path::Path;

/// Writes trajectory.csv and summary.json into `dir` (created if missing).
pub fn write(dir: &Path, run: &Run, summary: &Summary) -> io::Result<()> {
    std::fs::create_dir_all(dir)?;
    std::fs::write(dir.join("trajectory.csv"), log::csv(run))?;
    let json = serde_json::to_string_pretty(summary).map_err(io::Error::other)?;
    std::fs::write(dir.join("summary.json"), json + "\n")
}
