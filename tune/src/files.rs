//! The files of a finished tune: tune.json, tuned.toml (the matrix's base scenario with the best point),
//! report.html and convergence.png.

use crate::error::TuneError;
use crate::search::TuneReport;
use crate::spec::TuneSpec;
use agv_matrix::MatrixError;
use agv_report::convergence::convergence;
use agv_report::page::{self, Kind};
use std::path::Path;

/// Writes the files of `report`, a tune of `spec`, into `out`.
pub fn write(out: &Path, spec: &TuneSpec, report: &TuneReport) -> Result<(), TuneError> {
    let file = |name: &str| out.join(name);
    let json = serde_json::to_string_pretty(report).map_err(MatrixError::io("tune.json"))? + "\n";
    std::fs::write(file("tune.json"), json).map_err(MatrixError::io(file("tune.json").display()))?;
    let tuned = spec.tuned_scenario(&report.best)?;
    let body = toml::to_string(&tuned).map_err(MatrixError::io("tuned.toml"))?;
    let head = "# The matrix's base scenario with the gains agv tune found.\n";
    std::fs::write(file("tuned.toml"), format!("{head}{body}"))
        .map_err(MatrixError::io(file("tuned.toml").display()))?;
    let title =
        format!("agv tune: {:.1} % to {:.1} % pass", 100.0 * report.paper_pass_rate, 100.0 * report.tuned_pass_rate);
    page::write(&file("report.html"), Kind::Tune, &title, |w| Ok(serde_json::to_writer(w, report)?))
        .map_err(MatrixError::io(file("report.html").display()))?;
    let pass_rates: Vec<f64> = report.history.iter().map(|e| e.pass_rate).collect();
    convergence(&file("convergence.png"), &pass_rates, report.paper_pass_rate)
        .map_err(MatrixError::io(file("convergence.png").display()))?;
    Ok(())
}
