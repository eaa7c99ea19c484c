//! cells.csv, for a spec with replicates: one row per cell of the design (its replicates run one after the
//! other), with its pass probability and the Wilson 95 % interval, and each criterion's metric as a median and a
//! 5-95 % band over the replicates that ran to the end. The cells stream past: one cell is held at a time.

use super::write::Line;
use crate::error::MatrixError;
use crate::replicate::wilson;
use crate::spec::Spec;
use agv_sim::statistics::quantile;
use serde::Serialize;
use std::fs::File;
use std::path::Path;

/// The normal quantile of a two-sided 95 % interval.
const Z95: f64 = 1.959_963_984_540_054;

/// The totals over the cells, for summary.json.
#[derive(Clone, Copy, Debug, Default, Serialize)]
pub(super) struct CellCounts {
    /// Runs per cell.
    pub replicates: usize,
    /// Cells of the design.
    pub cells: usize,
    /// Cells whose replicates do not agree: some pass, some fail.
    pub mixed_cells: usize,
}

/// The cell being gathered: its id (the first replicate's), values and the replicates' outcomes so far.
struct Open {
    id: String,
    values: Vec<String>,
    runs: usize,
    passed: usize,
    /// Per criterion, the values of its metric over the replicates that ran to the end.
    metrics: Vec<Vec<f64>>,
}

/// cells.csv, written a cell at a time.
pub(super) struct CellTable {
    writer: csv::Writer<File>,
    /// The criteria's metrics, by their column in a [`Line`]'s metrics.
    columns: Vec<usize>,
    open: Option<Open>,
    pub counts: CellCounts,
}

impl CellTable {
    /// The file with its header, when the spec has replicates; `None` without.
    pub fn create(dir: &Path, spec: &Spec, keys: &[String]) -> Result<Option<Self>, MatrixError> {
        if spec.replicates.count < 2 {
            return Ok(None);
        }
        let path = dir.join("cells.csv");
        let mut writer = csv::Writer::from_path(&path).map_err(MatrixError::io(path.display()))?;
        let names = agv_sim::Metrics::names();
        let columns: Vec<usize> =
            spec.criteria.0.iter().filter_map(|(name, _)| names.iter().position(|n| n == name)).collect();
        let mut header: Vec<String> = vec!["cell".into()];
        header.extend(keys.iter().cloned());
        header.extend(["replicates", "passed", "pass_probability", "wilson_low", "wilson_high"].map(String::from));
        for &c in &columns {
            header.extend(["median", "p05", "p95"].map(|q| format!("{}_{q}", names[c])));
        }
        writer.write_record(&header).map_err(run_error)?;
        let counts = CellCounts { replicates: spec.replicates.count, ..Default::default() };
        Ok(Some(CellTable { writer, columns, open: None, counts }))
    }

    /// Adds one case: the `r`-th replicate of its cell (`r` = 0 opens a new cell).
    pub fn add(&mut self, line: &Line, first_of_cell: bool) -> Result<(), MatrixError> {
        if first_of_cell {
            self.close()?;
            self.open = Some(Open {
                id: line.case.id.clone(),
                values: line.values.clone(),
                runs: 0,
                passed: 0,
                metrics: vec![Vec::new(); self.columns.len()],
            });
        }
        let open = self.open.as_mut().expect("a cell opens at its first replicate");
        open.runs += 1;
        open.passed += usize::from(line.failed.is_empty());
        if let Some(m) = &line.metrics {
            for (values, &c) in open.metrics.iter_mut().zip(&self.columns) {
                if m[c].is_finite() {
                    values.push(m[c]);
                }
            }
        }
        Ok(())
    }

    /// Writes the open cell's row.
    fn close(&mut self) -> Result<(), MatrixError> {
        let Some(mut cell) = self.open.take() else { return Ok(()) };
        let (lo, hi) = wilson(cell.passed, cell.runs, Z95);
        let mut fields = vec![cell.id];
        fields.append(&mut cell.values);
        fields.extend([
            cell.runs.to_string(),
            cell.passed.to_string(),
            format!("{:?}", cell.passed as f64 / cell.runs as f64),
            format!("{lo:?}"),
            format!("{hi:?}"),
        ]);
        for values in &mut cell.metrics {
            values.sort_by(f64::total_cmp);
            for q in [0.5, 0.05, 0.95] {
                fields.push(quantile(values, q).map(|v| format!("{v:?}")).unwrap_or_default());
            }
        }
        self.counts.cells += 1;
        self.counts.mixed_cells += usize::from(cell.passed > 0 && cell.passed < cell.runs);
        self.writer.write_record(&fields).map_err(run_error)
    }

    /// Writes the last cell and flushes; returns the totals.
    pub fn finish(mut self) -> Result<CellCounts, MatrixError> {
        self.close()?;
        self.writer.flush().map_err(run_error)?;
        Ok(self.counts)
    }
}

fn run_error<E: Into<Box<dyn std::error::Error + Send + Sync>>>(e: E) -> MatrixError {
    MatrixError::io("cells.csv")(e)
}
