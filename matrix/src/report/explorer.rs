//! report.html of a matrix: the data its page explores, gathered as the cases stream past. Each case's row is
//! written to a temporary file as it comes; what is kept in memory is the ids of the few cases whose
//! trajectories the page embeds.

use super::design_cells::DesignCells;
use super::summary::Summary;
use super::write::Line;
use crate::boundary::CellBoundary;
use crate::spec::{Design, Spec};
use agv_report::page::{self, Kind};
use agv_sim::Metrics;
use serde_json::{json, Value};
use std::fs::File;
use std::io::{BufRead, BufReader, BufWriter, Write};
use std::path::{Path, PathBuf};

/// Most cases whose kept trajectories the page embeds (the first in id order); the rest stay in
/// `trajectories/` and the page says how many it left out.
pub const MAX_TRAJECTORIES: usize = 100;

/// Most cases the page holds (about 90 MB of rows): a larger matrix's page has its summary only and says why,
/// since its heatmaps and table are drawn from the rows.
pub const PAGE_ROWS: usize = 100_000;

/// Most samples of one embedded trajectory: a longer one is thinned to every n-th sample (and the last).
pub const MAX_SAMPLES: usize = 300;

/// A case as report.html's script reads it: written as an array, to keep a page of a hundred thousand rows small,
/// in the order of [`PageRow::COLUMNS`], which the page's data carries as `row_columns`: the script and its test
/// find each field by that name, never by a position of their own.
struct PageRow<'a> {
    id: &'a str,
    hash: &'a str,
    /// A case of the boundary search rather than of the design.
    boundary: bool,
    /// The level of each axis, by index (none for a boundary case between levels).
    levels: &'a [Option<usize>],
    /// Its values at the report's keys, as cases.csv writes them.
    values: &'a [String],
    /// Its metrics in `metrics` order, when it ran to the end.
    metrics: Option<&'a [f64]>,
    status: &'a str,
    /// The criteria it fails.
    failed: &'a [String],
    message: &'a str,
}

impl PageRow<'_> {
    /// The fields' names, in the order they are written.
    const COLUMNS: [&'static str; 9] =
        ["id", "hash", "boundary", "levels", "values", "metrics", "status", "failed", "message"];
}

impl serde::Serialize for PageRow<'_> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeTuple;
        let mut row = serializer.serialize_tuple(Self::COLUMNS.len())?;
        row.serialize_element(self.id)?;
        row.serialize_element(self.hash)?;
        row.serialize_element(&self.boundary)?;
        row.serialize_element(&self.levels)?;
        row.serialize_element(self.values)?;
        row.serialize_element(&self.metrics)?;
        row.serialize_element(self.status)?;
        row.serialize_element(self.failed)?;
        row.serialize_element(self.message)?;
        row.end()
    }
}

/// The trajectory columns the case detail plots: path, tracking errors (eq. 6) and odometry drift.
const TRAJECTORY_COLUMNS: [&str; 12] =
    ["t", "x", "y", "x_ref", "y_ref", "x_est", "y_est", "e1", "e2", "e3", "position_drift", "heading_drift"];

/// The page's data, gathered case by case.
pub(super) struct Explorer<'a> {
    spec: &'a Spec,
    dir: &'a Path,
    keys: &'a [String],
    /// `trajectories/` of the matrix folder, when the run kept any.
    kept: Option<PathBuf>,
    rows_path: PathBuf,
    rows: BufWriter<File>,
    count: usize,
    max_rows: usize,
    rows_left_out: usize,
    trajectories: Vec<String>,
    trajectories_left_out: usize,
}

impl<'a> Explorer<'a> {
    /// Ready for the cases of `spec`, whose report goes to `dir`, with `keys` as its value columns and at most
    /// `max_rows` rows ([`PAGE_ROWS`] but in tests).
    pub fn new(dir: &'a Path, spec: &'a Spec, keys: &'a [String], max_rows: usize) -> std::io::Result<Self> {
        let rows_path = dir.join(".report-rows.tmp");
        let rows = BufWriter::new(File::create(&rows_path)?);
        Ok(Explorer {
            spec,
            dir,
            keys,
            kept: Some(dir.join("trajectories")).filter(|d| d.is_dir()),
            rows_path,
            rows,
            count: 0,
            max_rows,
            rows_left_out: 0,
            trajectories: Vec::new(),
            trajectories_left_out: 0,
        })
    }

    /// One case, as a [`PageRow`].
    pub fn add(&mut self, line: &Line, boundary: bool) -> std::io::Result<()> {
        let case = line.case;
        if self.count == self.max_rows {
            self.rows_left_out += 1;
            return Ok(());
        }
        let row = PageRow {
            id: &case.id,
            hash: &case.hash,
            boundary,
            levels: &line.levels,
            values: &line.values,
            metrics: line.metrics.as_deref(),
            status: line.record.status.as_str(),
            failed: &line.failed,
            message: &line.record.message,
        };
        if self.count > 0 {
            self.rows.write_all(b",\n")?;
        }
        serde_json::to_writer(&mut self.rows, &row)?;
        self.count += 1;
        if self.kept.as_ref().is_some_and(|d| d.join(format!("{}.csv", case.id)).exists()) {
            if self.trajectories.len() < MAX_TRAJECTORIES {
                self.trajectories.push(case.id.clone());
            } else {
                self.trajectories_left_out += 1;
            }
        }
        Ok(())
    }

    /// Writes `report.html` with the summary, the boundary, the design's cells and the rows written so far.
    pub fn finish(mut self, summary: &Summary, boundary: &[CellBoundary], cells: &DesignCells) -> std::io::Result<()> {
        self.rows.flush()?;
        if self.rows_left_out > 0 {
            // Only the summary: the rows written so far are dropped.
            self.rows = BufWriter::new(File::create(&self.rows_path)?);
            self.trajectories.clear();
        }
        let head = self.head(summary, boundary)?;
        let head = serde_json::to_string(&head)?;
        let rows_path = self.rows_path.clone();
        let title = format!("agv matrix report: {} cases, {:.1} % pass", summary.cases, 100.0 * summary.pass_rate);
        page::write(&self.dir.join("report.html"), Kind::Matrix, &title, |out| {
            // The head object, reopened to append the heatmaps' cells (written from where they are kept: as a
            // value tree they would take some 2 kB a cell) and the rows that streamed to the file.
            out.write_all(&head.as_bytes()[..head.len() - 1])?;
            out.write_all(b",\"cells\":")?;
            serde_json::to_writer(&mut *out, &cells.page_cells())?;
            out.write_all(b",\"heatmaps\":")?;
            serde_json::to_writer(&mut *out, cells.grids())?;
            out.write_all(b",\"rows\":[\n")?;
            std::io::copy(&mut File::open(&rows_path)?, out)?;
            out.write_all(b"]}")
        })?;
        std::fs::remove_file(&self.rows_path)
    }

    /// Everything but the heatmaps' cells and the rows.
    fn head(&self, summary: &Summary, boundary: &[CellBoundary]) -> std::io::Result<Value> {
        let spec = self.spec;
        let axes: Vec<Value> = spec
            .axes
            .iter()
            .map(|a| json!({ "name": a.name(), "keys": a.keys, "levels": super::tally::level_labels(spec, a) }))
            .collect();
        let metrics: Vec<Value> = Metrics::names()
            .into_iter()
            .map(|name| json!({ "name": name, "unit": Metrics::unit(name).unwrap_or("1") }))
            .collect();
        let mut trajectories = serde_json::Map::new();
        for id in &self.trajectories {
            trajectories.insert(id.clone(), trajectory(&self.dir.join("trajectories").join(format!("{id}.csv")))?);
        }
        Ok(json!({
            "kind": "matrix",
            "summary": summary,
            "sampled": matches!(spec.design, Design::LatinHypercube | Design::Sobol),
            "criteria": spec.criteria.0,
            "heatmap_metric": spec.heatmap_metric,
            "metrics": metrics,
            "keys": self.keys,
            "axes": axes,
            "pairs": super::tally::axis_pairs(spec),
            "cell_ids": super::design_cells::CELL_IDS,
            "boundary_axis": spec.boundary.as_ref().map(|b| b.axis.clone()),
            "boundary_lines": super::heatmaps::boundary_lines(spec, boundary),
            "base": toml::to_string(&spec.base).unwrap_or_default(),
            "trajectory_columns": TRAJECTORY_COLUMNS,
            "trajectories": trajectories,
            "trajectories_left_out": self.trajectories_left_out,
            "row_columns": PageRow::COLUMNS,
            "rows_left_out": if self.rows_left_out > 0 { self.count + self.rows_left_out } else { 0 },
            "max_rows": self.max_rows,
        }))
    }
}

/// The plotted columns of a trajectory file, thinned to at most [`MAX_SAMPLES`] samples and rounded to six
/// significant digits (a micrometre on these paths): `[[t...], [x...], ...]` in [`TRAJECTORY_COLUMNS`] order.
fn trajectory(path: &Path) -> std::io::Result<Value> {
    let mut lines = BufReader::new(File::open(path)?).lines();
    let header = lines.next().transpose()?.unwrap_or_default();
    let names: Vec<&str> = header.split(',').collect();
    let at: Vec<Option<usize>> = TRAJECTORY_COLUMNS.iter().map(|c| names.iter().position(|n| n == c)).collect();
    let rows: Vec<String> = lines.collect::<Result<_, _>>()?;
    let stride = rows.len().div_ceil(MAX_SAMPLES).max(1);
    let kept = rows.iter().enumerate().filter(|(i, _)| i % stride == 0 || *i + 1 == rows.len());
    let mut columns: Vec<Vec<Value>> = vec![Vec::new(); TRAJECTORY_COLUMNS.len()];
    for (_, row) in kept {
        let fields: Vec<&str> = row.split(',').collect();
        for (column, index) in columns.iter_mut().zip(&at) {
            let value = index.and_then(|i| fields.get(i)).and_then(|f| f.parse::<f64>().ok());
            column.push(value.map_or(Value::Null, |v| json!(six_digits(v))));
        }
    }
    Ok(json!(columns))
}

/// `v` to six significant digits.
pub(super) fn six_digits(v: f64) -> f64 {
    format!("{v:.5e}").parse().unwrap_or(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_page_row_holds_each_field_at_its_named_column() {
        let (values, metrics, failed) = (vec!["0.2".to_string()], [0.5, 1.5], vec!["max_lateral_error".to_string()]);
        let row = PageRow {
            id: "c0003",
            hash: "ab12",
            boundary: true,
            levels: &[Some(2), None],
            values: &values,
            metrics: Some(&metrics),
            status: "ok",
            failed: &failed,
            message: "why",
        };
        let written = serde_json::to_value(&row).unwrap();
        let at = |name: &str| &written[PageRow::COLUMNS.iter().position(|c| *c == name).unwrap()];
        assert_eq!(written.as_array().unwrap().len(), PageRow::COLUMNS.len());
        assert_eq!((at("id"), at("hash"), at("boundary")), (&json!("c0003"), &json!("ab12"), &json!(true)));
        assert_eq!(
            (at("levels"), at("values"), at("metrics")),
            (&json!([2, null]), &json!(["0.2"]), &json!([0.5, 1.5]))
        );
        assert_eq!(
            (at("status"), at("failed"), at("message")),
            (&json!("ok"), &json!(["max_lateral_error"]), &json!("why"))
        );
    }

    #[test]
    fn a_long_trajectory_is_thinned_and_keeps_its_last_sample() {
        let dir = std::env::temp_dir().join(format!("agv-explorer-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("c.csv");
        let mut text = String::from("t,x,e3,y\n");
        for i in 0..1001 {
            text.push_str(&format!("{},{},{},{}\n", i as f64 * 0.1, i as f64 / 3.0, -1.0, 2.0));
        }
        std::fs::write(&path, text).unwrap();
        let columns = trajectory(&path).unwrap();
        std::fs::remove_dir_all(&dir).unwrap();
        let t = columns[0].as_array().unwrap();
        assert!(t.len() <= MAX_SAMPLES + 1 && t.len() > MAX_SAMPLES / 2, "{} samples", t.len());
        assert_eq!(t.last().unwrap().as_f64().unwrap(), 100.0);
        assert_eq!(columns[1][1].as_f64().unwrap(), six_digits(4.0 / 3.0));
        assert_eq!(columns[3][0], Value::Null, "x_ref is not in the file");
        assert_eq!(columns[9][0].as_f64().unwrap(), -1.0);
    }
}
