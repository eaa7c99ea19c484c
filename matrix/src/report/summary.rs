//! summary.json: what the report says of the whole matrix.

use crate::boundary::{Bracket, CellBoundary};
use crate::keys;
use serde::Serialize;

/// Pass rate of one value (or one bin) of an axis.
#[derive(Serialize)]
pub(super) struct LevelRate {
    pub value: String,
    pub cases: usize,
    pub passed: usize,
    pub pass_rate: f64,
}

/// Pass rates per value of one axis.
#[derive(Serialize)]
pub(super) struct AxisRate {
    pub axis: String,
    pub levels: Vec<LevelRate>,
}

/// One of the worst cases.
#[derive(Clone, Serialize)]
pub(super) struct Worst {
    pub id: String,
    pub value: Option<f64>,
    pub status: &'static str,
    pub failed_criteria: Vec<String>,
}

/// The boundary of one cell, with its values as text.
#[derive(Serialize)]
pub(super) struct BoundaryRow {
    pub cell: Vec<(String, String)>,
    pub bracket: Bracket,
    pub non_monotone: Vec<(f64, bool)>,
}

impl BoundaryRow {
    pub fn of(boundary: &CellBoundary) -> Self {
        BoundaryRow {
            cell: boundary.cell.iter().map(|(k, v)| (k.clone(), keys::display(v))).collect(),
            bracket: boundary.bracket.clone(),
            non_monotone: boundary.non_monotone.clone(),
        }
    }
}

/// summary.json.
#[derive(Serialize)]
pub(super) struct Summary {
    pub version: &'static str,
    pub design: String,
    pub cases: usize,
    pub boundary_cases: usize,
    pub ok: usize,
    pub refused: usize,
    pub diverged: usize,
    /// Cases stopped early (`stop_early`); left out of the file when none, as before the option.
    #[serde(skip_serializing_if = "is_zero")]
    pub stopped: usize,
    pub passed: usize,
    pub pass_rate: f64,
    pub criteria: Vec<(String, f64)>,
    pub heatmap_metric: String,
    pub per_axis: Vec<AxisRate>,
    pub worst: Vec<Worst>,
    pub boundary: Vec<BoundaryRow>,
    /// With replicates: runs per cell, cells, and cells of mixed verdicts (cells.csv has each cell's pass
    /// probability); left out of the file without, as before the option.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub replicates: Option<super::cells::CellCounts>,
}

fn is_zero(n: &usize) -> bool {
    *n == 0
}
