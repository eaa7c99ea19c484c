//! Writing the report: one pass over the design's cases and then the boundary's, in id order.

use super::cells::CellTable;
use super::design_cells::{DesignCells, Outcome};
use super::explorer::Explorer;
use super::summary::{BoundaryRow, Summary};
use super::tally::Tally;
use super::{heatmaps, markdown};
use crate::boundary::{CellBoundary, Evaluate};
use crate::case::{Case, VERSION};
use crate::error::{MatrixError, SpecError};
use crate::ledger::Record;
use crate::runner::failed_criteria;
use crate::spec::Spec;
use agv_sim::Metrics;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;

/// A failure to write the report's files, as the matrix reports it.
fn failed<E: Into<Box<dyn std::error::Error + Send + Sync>>>(e: E) -> MatrixError {
    MatrixError::io("writing the report")(e)
}

/// The heatmaps' tally: a grid per pair of axes with more than one level, and the design's cells while there are
/// no more than the page's rows. The page slices a heatmap by the cells, so they are kept only when a third axis
/// has more than one level: with two, they would be the one grid again.
fn design_cells(spec: &Spec, page_rows: usize) -> DesignCells {
    let levels = |axis: usize| super::tally::level_count(spec, &spec.axes[axis]);
    let sliced = (0..spec.axes.len()).filter(|&axis| levels(axis) > 1).count() > 2;
    let limit = if sliced { page_rows } else { 0 };
    DesignCells::new(&super::tally::axis_pairs(spec), levels, Metrics::names().len(), limit)
}

/// Writes every output file of the matrix into `dir`: the design's cases as `design` yields them (in id order),
/// then the boundary's, each case's record from `lookup`; report.html holds at most `page_rows` cases
/// ([`PAGE_ROWS`](super::PAGE_ROWS) but in tests).
pub fn write(
    dir: &Path,
    spec: &Spec,
    spec_text: &str,
    design: impl Iterator<Item = Result<Case, SpecError>>,
    boundary: &[CellBoundary],
    lookup: &Evaluate,
    page_rows: usize,
) -> Result<(), MatrixError> {
    std::fs::create_dir_all(dir.join("cases")).map_err(failed)?;
    let keys = columns(spec);
    let mut table = CaseTable::create(&dir.join("cases.csv"), &keys)?;
    let failing_path = dir.join(".failing-cases.tmp");
    let mut failing = BufWriter::new(File::create(&failing_path).map_err(failed)?);
    let mut failing_count = 0;
    let mut tally = Tally::new(spec);
    let mut design_cells = design_cells(spec, page_rows);
    let mut explorer = Explorer::new(dir, spec, &keys, page_rows).map_err(failed)?;
    let mut cells = CellTable::create(dir, spec, &keys)?;
    for (index, case) in design.enumerate() {
        let case = case?;
        let record = lookup(&case)?;
        let line = Line::of(spec, &case, &record, &keys);
        table.row(&line)?;
        if let Some(cells) = &mut cells {
            cells.add(&line, index % spec.replicates.count == 0)?;
        }
        explorer.add(&line, false).map_err(failed)?;
        design_cells.add(&line.levels, Outcome::of(&line));
        if !line.failed.is_empty() {
            scenario_file(dir, &case)?;
            failing.write_all(markdown::failing_line(&case.id, &line.failed).as_bytes()).map_err(failed)?;
            failing_count += 1;
        }
        tally.add(&case, &record, &line.failed);
    }
    failing.flush().map_err(failed)?;
    drop(failing);
    let mut boundary_cases = 0;
    for case in boundary.iter().flat_map(|b| &b.cases) {
        let record = lookup(case)?;
        let line = Line::of(spec, case, &record, &keys);
        table.row(&line)?;
        explorer.add(&line, true).map_err(failed)?;
        scenario_file(dir, case)?;
        boundary_cases += 1;
    }
    table.finish()?;
    let mut summary = summary(spec, &mut tally, boundary_cases, boundary);
    summary.replicates = cells.map(CellTable::finish).transpose()?;
    let json = serde_json::to_string_pretty(&summary).map_err(failed)? + "\n";
    std::fs::write(dir.join("summary.json"), json).map_err(failed)?;
    explorer.finish(&summary, boundary, &design_cells).map_err(failed)?;
    let heatmaps = heatmaps::write(dir, spec, &design_cells, boundary)?;
    let mut report = BufWriter::new(File::create(dir.join("report.md")).map_err(failed)?);
    report.write_all(markdown::head(&summary, failing_count).as_bytes()).map_err(failed)?;
    std::io::copy(&mut File::open(&failing_path).map_err(failed)?, &mut report).map_err(failed)?;
    report.write_all(markdown::tail(spec_text, &heatmaps).as_bytes()).map_err(failed)?;
    report.flush().map_err(failed)?;
    std::fs::remove_file(&failing_path).map_err(failed)
}

fn summary(spec: &Spec, tally: &mut Tally, boundary_cases: usize, boundary: &[CellBoundary]) -> Summary {
    Summary {
        version: VERSION,
        design: format!("{:?}", spec.design),
        cases: tally.cases,
        boundary_cases,
        ok: tally.ok,
        refused: tally.refused,
        diverged: tally.diverged,
        stopped: tally.stopped,
        passed: tally.passed,
        pass_rate: tally.passed as f64 / tally.cases.max(1) as f64,
        criteria: spec.criteria.0.clone(),
        heatmap_metric: spec.heatmap_metric.clone(),
        per_axis: tally.per_axis(),
        worst: tally.worst(),
        boundary: boundary.iter().map(BoundaryRow::of).collect(),
        replicates: None,
    }
}

/// What the report writes of one case, made once for cases.csv and report.html.
pub(super) struct Line<'c> {
    pub case: &'c Case,
    pub record: &'c Record,
    /// The criteria it fails (empty: it passes).
    pub failed: Vec<String>,
    /// Its values at the report's keys, as cases.csv writes them.
    pub values: Vec<String>,
    /// Its metrics in column order, when it ran to the end.
    pub metrics: Option<Vec<f64>>,
    /// The level (or bin) of each axis it is counted under, in the spec's axis order.
    pub levels: Vec<Option<usize>>,
}

impl<'c> Line<'c> {
    fn of(spec: &Spec, case: &'c Case, record: &'c Record, keys: &[String]) -> Self {
        Line {
            case,
            record,
            failed: failed_criteria(spec, record),
            values: case.values_text(keys),
            metrics: record.metrics.as_ref().map(|m| m.values().into_iter().map(|(_, v)| v).collect()),
            levels: super::tally::case_levels(spec, case),
        }
    }
}

/// cases.csv, written a row at a time.
struct CaseTable {
    writer: csv::Writer<File>,
}

impl CaseTable {
    /// The file with its header: id, hash, every key of the axes and the boundary, the metrics, the outcome.
    fn create(path: &Path, keys: &[String]) -> Result<Self, MatrixError> {
        let mut writer = csv::Writer::from_path(path).map_err(MatrixError::io(path.display()))?;
        let mut header: Vec<String> = vec!["id".into(), "hash".into()];
        header.extend(keys.iter().cloned());
        header.extend(Metrics::names().iter().map(|s| s.to_string()));
        header.extend(["status", "pass", "failed_criteria", "message"].map(String::from));
        writer.write_record(&header).map_err(failed)?;
        Ok(CaseTable { writer })
    }

    fn row(&mut self, line: &Line) -> Result<(), MatrixError> {
        let mut fields = vec![line.case.id.clone(), line.case.hash.clone()];
        fields.extend(line.values.iter().cloned());
        match &line.metrics {
            Some(m) => fields.extend(m.iter().map(|v| format!("{v:?}"))),
            None => fields.extend(Metrics::names().iter().map(|_| String::new())),
        }
        fields.extend([
            line.record.status.as_str().to_string(),
            line.failed.is_empty().to_string(),
            line.failed.join(";"),
            line.record.message.clone(),
        ]);
        self.writer.write_record(&fields).map_err(failed)
    }

    fn finish(mut self) -> Result<(), MatrixError> {
        self.writer.flush().map_err(failed)
    }
}

/// Every key a column is written for: the axes' keys, then the boundary's.
fn columns(spec: &Spec) -> Vec<String> {
    let mut keys: Vec<String> = spec.axes.iter().flat_map(|a| a.keys.clone()).collect();
    if let Some(b) = &spec.boundary {
        for key in std::iter::once(&b.axis).chain(b.follow.iter().map(|(k, _)| k)) {
            if !keys.contains(key) {
                keys.push(key.clone());
            }
        }
    }
    keys
}

/// The scenario file of a case, with the command that reproduces it.
fn scenario_file(dir: &Path, case: &Case) -> Result<(), MatrixError> {
    let path = dir.join("cases").join(format!("{}.toml", case.id));
    std::fs::write(&path, scenario_text(case)?).map_err(MatrixError::io(path.display()))
}

/// The text of a case's scenario file: the command that runs it, then the scenario.
pub fn scenario_text(case: &Case) -> Result<String, MatrixError> {
    let body = toml::to_string(&case.scenario).map_err(MatrixError::io(format!("case {}", case.id)))?;
    Ok(format!(
        "# agv matrix case {} ({})\n# reproduce, from the matrix folder: agv simulate --scenario cases/{}.toml\n{body}",
        case.id, case.hash, case.id
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ledger::Status;

    /// The data of the page of `dir`'s report.html.
    fn page_data(dir: &Path) -> serde_json::Value {
        let page = std::fs::read_to_string(dir.join("report.html")).unwrap();
        let marker = r#"<script type="application/json" id="agv-data">"#;
        let start = page.find(marker).unwrap() + marker.len();
        let end = start + page[start..].find("</script>").unwrap();
        serde_json::from_str(&page[start..end]).unwrap()
    }

    /// Writes the report of `text`'s design, every case refused, into `dir` with a page of `page_rows`; the
    /// page's data.
    fn refused_report(dir: &Path, text: &str, page_rows: usize) -> serde_json::Value {
        let spec = Spec::from_toml(text).unwrap();
        let cases = crate::plan(&spec).unwrap();
        let refused = |case: &Case| {
            Ok(Record::new(case.hash.clone(), case.id.clone(), Status::Refused, "test".into(), None, 0.0))
        };
        let _ = std::fs::remove_dir_all(dir);
        std::fs::create_dir_all(dir).unwrap();
        write(dir, &spec, text, cases.into_iter().map(Ok), &[], &refused, page_rows).unwrap();
        page_data(dir)
    }

    #[test]
    fn a_matrix_larger_than_a_page_gets_a_page_of_its_summary_and_heatmaps_only() {
        let text = "[axes]\n\"controller.k1\" = { values = [1.0, 2.0, 3.0, 4.0, 5.0] }\n\
                    \"controller.k3\" = { values = [1.0, 2.0] }\n\"controller.k2\" = { values = [1.0, 2.0] }";
        let dir = std::env::temp_dir().join(format!("agv-report-limit-{}", std::process::id()));
        for (limit, rows, left_out, cells) in [(20, 20, 0, Some(20)), (3, 0, 20, None)] {
            let data = refused_report(&dir, text, limit);
            let counted = (data["rows"].as_array().unwrap().len(), data["rows_left_out"].as_u64().unwrap());
            assert_eq!(counted, (rows, left_out), "a page of at most {limit} rows");
            assert_eq!(data["cells"].as_array().map(Vec::len), cells, "design cells within {limit}");
            // The heatmap's grid is kept whatever the size: every case in it, none finished.
            let grid = data["heatmaps"][0]["cells"].as_array().unwrap();
            let sum = |field: &str| -> u64 {
                grid.iter().flat_map(|column| column.as_array().unwrap()).map(|c| c[field].as_u64().unwrap()).sum()
            };
            assert_eq!((grid.len(), sum("cases"), sum("unfinished")), (5, 20, 20));
            assert_eq!(std::fs::read_to_string(dir.join("cases.csv")).unwrap().lines().count(), 21);
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_design_of_two_axes_keeps_no_design_cells_the_grid_would_repeat() {
        let text = "[axes]\n\"controller.k1\" = { values = [1.0, 2.0] }\n\"controller.k3\" = { values = [1.0, 2.0] }";
        let dir = std::env::temp_dir().join(format!("agv-report-two-axes-{}", std::process::id()));
        let data = refused_report(&dir, text, 100);
        assert_eq!((data["rows"].as_array().unwrap().len(), data["cells"].is_null()), (4, true));
        assert_eq!(data["heatmaps"][0]["cells"][1][1]["cases"], 1);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
