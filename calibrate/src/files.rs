//! The files of a calibration: calibration.json, calibrated.toml (the scenario with the corrected controller
//! geometry), report.html and umbmark.png.

use crate::plot::umbmark;
use crate::umbmark::Calibration;
use agv_report::page::{self, Kind};
use agv_sim::Scenario;
use std::path::{Path, PathBuf};

/// A calibration file that could not be written.
#[derive(Debug, thiserror::Error)]
#[error("{}: {source}", file.display())]
pub struct WriteError {
    /// The file.
    pub file: PathBuf,
    /// What failed: the file system, the JSON or TOML writer, the plot.
    pub source: Box<dyn std::error::Error + Send + Sync>,
}

/// Writes the files of `result` and its `calibrated` scenario into `out`.
pub fn write(out: &Path, calibrated: &Scenario, result: &Calibration) -> Result<(), WriteError> {
    let at = |name: &str| {
        let file = out.join(name);
        move |e: Box<dyn std::error::Error + Send + Sync>| WriteError { file, source: e }
    };
    std::fs::create_dir_all(out).map_err(|e| at("")(e.into()))?;
    let json = serde_json::to_string_pretty(result).map_err(|e| at("calibration.json")(e.into()))? + "\n";
    std::fs::write(out.join("calibration.json"), json).map_err(|e| at("calibration.json")(e.into()))?;
    let body = toml::to_string(calibrated).map_err(|e| at("calibrated.toml")(e.into()))?;
    let head = "# The scenario with the controller geometry that agv calibrate (UMBmark) found.\n";
    std::fs::write(out.join("calibrated.toml"), format!("{head}{body}"))
        .map_err(|e| at("calibrated.toml")(e.into()))?;
    let title = format!(
        "agv calibrate: UMBmark {:.1} mm to {:.1} mm",
        1e3 * result.e_max_syst_before,
        1e3 * result.e_max_syst_after
    );
    page::write(&out.join("report.html"), Kind::Calibration, &title, |w| Ok(serde_json::to_writer(w, result)?))
        .map_err(|e| at("report.html")(e.into()))?;
    umbmark(&out.join("umbmark.png"), &result.before, &result.after).map_err(|e| at("umbmark.png")(e.into()))
}
