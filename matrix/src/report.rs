//! The files of a finished matrix, from the plan and the ledger only: cases.csv, summary.json, report.md, the
//! heatmaps and the scenario files of failing and boundary cases. Nothing here depends on the order in which
//! cases finished, on the number of jobs or on wall time, so the files are byte-identical from run to run.

use super::boundary::{Bracket, CellBoundary};
use super::case::{Case, VERSION};
use super::heatmap::{self, Grid};
use super::keys;
use super::ledger::{Record, Status};
use super::runner::failed_criteria;
use super::spec::{Design, Spec};
use crate::error::MatrixError;
use agv_sim::Metrics;
use serde::Serialize;
use std::collections::HashMap;
use std::fmt::Write as _;
use std::path::Path;

/// Worst cases listed in the summary and the report.
const WORST: usize = 10;

/// One case with its result.
struct Outcome<'a> {
    case: &'a Case,
    record: &'a Record,
    failed: Vec<String>,
}

impl Outcome<'_> {
    fn pass(&self) -> bool {
        self.failed.is_empty()
    }
}

#[derive(Serialize)]
struct LevelRate {
    value: String,
    cases: usize,
    passed: usize,
    pass_rate: f64,
}

#[derive(Serialize)]
struct AxisRate {
    axis: String,
    levels: Vec<LevelRate>,
}

#[derive(Serialize)]
struct Worst {
    id: String,
    value: Option<f64>,
    status: &'static str,
    failed_criteria: Vec<String>,
}

#[derive(Serialize)]
struct BoundaryRow {
    cell: Vec<(String, String)>,
    bracket: Bracket,
    non_monotone: Vec<(f64, bool)>,
}

#[derive(Serialize)]
struct Summary {
    version: &'static str,
    design: String,
    cases: usize,
    boundary_cases: usize,
    ok: usize,
    refused: usize,
    diverged: usize,
    passed: usize,
    pass_rate: f64,
    criteria: Vec<(String, f64)>,
    heatmap_metric: String,
    per_axis: Vec<AxisRate>,
    worst: Vec<Worst>,
    boundary: Vec<BoundaryRow>,
}

fn outcomes<'a>(
    spec: &Spec,
    cases: &'a [Case],
    records: &'a HashMap<String, Record>,
) -> Result<Vec<Outcome<'a>>, String> {
    cases
        .iter()
        .map(|case| {
            let record =
                records.get(&case.hash).ok_or(format!("case {} ({}) is not in the ledger", case.id, case.hash))?;
            Ok(Outcome { case, record, failed: failed_criteria(spec, record) })
        })
        .collect()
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

fn write_csv(path: &Path, spec: &Spec, rows: &[Outcome]) -> Result<(), String> {
    let mut writer = csv::Writer::from_path(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let keys = columns(spec);
    let mut header: Vec<String> = vec!["id".into(), "hash".into()];
    header.extend(keys.iter().cloned());
    header.extend(Metrics::names().iter().map(|s| s.to_string()));
    header.extend(["status", "pass", "failed_criteria", "message"].map(String::from));
    writer.write_record(&header).map_err(|e| e.to_string())?;
    for row in rows {
        let mut fields = vec![row.case.id.clone(), row.case.hash.clone()];
        fields.extend(row.case.values_text(&keys));
        match &row.record.metrics {
            Some(m) => fields.extend(m.values().iter().map(|(_, v)| format!("{v:?}"))),
            None => fields.extend(Metrics::names().iter().map(|_| String::new())),
        }
        fields.extend([
            row.record.status.as_str().to_string(),
            row.pass().to_string(),
            row.failed.join(";"),
            row.record.message.clone(),
        ]);
        writer.write_record(&fields).map_err(|e| e.to_string())?;
    }
    writer.flush().map_err(|e| e.to_string())
}

/// Pass rate per level of each axis (a sampled interval in five equal bins).
fn per_axis(spec: &Spec, rows: &[Outcome]) -> Vec<AxisRate> {
    spec.axes
        .iter()
        .map(|axis| {
            let label = |case: &Case| -> String {
                let text = case.values_text(&axis.keys).join(", ");
                match (spec.design, axis.continuous) {
                    (Design::LatinHypercube | Design::Sobol, Some(c)) => {
                        let v: f64 = text.parse().unwrap_or(f64::NAN);
                        let (lo, hi) = (c.start.min(c.stop), c.start.max(c.stop));
                        let bin = (((v - lo) / (hi - lo) * 5.0) as usize).min(4);
                        let edge = |k: usize| lo + (hi - lo) * k as f64 / 5.0;
                        format!("[{:.4}, {:.4}]", edge(bin), edge(bin + 1))
                    }
                    _ => text,
                }
            };
            let mut levels: Vec<LevelRate> = Vec::new();
            for row in rows {
                let value = label(row.case);
                let slot = match levels.iter().position(|l| l.value == value) {
                    Some(i) => i,
                    None => {
                        levels.push(LevelRate { value, cases: 0, passed: 0, pass_rate: 0.0 });
                        levels.len() - 1
                    }
                };
                levels[slot].cases += 1;
                levels[slot].passed += usize::from(row.pass());
            }
            if matches!(spec.design, Design::LatinHypercube | Design::Sobol) {
                levels.sort_by(|a, b| a.value.cmp(&b.value));
            }
            for l in &mut levels {
                l.pass_rate = l.passed as f64 / l.cases as f64;
            }
            AxisRate { axis: axis.name(), levels }
        })
        .collect()
}

/// The worst cases: those that did not run to the end first, then by the heatmap metric, largest first.
fn worst(spec: &Spec, rows: &[Outcome]) -> Vec<Worst> {
    let value = |r: &Outcome| r.record.metrics.as_ref().and_then(|m| m.get(&spec.heatmap_metric));
    let mut order: Vec<&Outcome> = rows.iter().collect();
    order.sort_by(|a, b| {
        let key = |r: &Outcome| (r.record.status == Status::Ok, std::cmp::Reverse(value(r).map(f64::to_bits)));
        key(a).cmp(&key(b)).then_with(|| a.case.id.cmp(&b.case.id))
    });
    order
        .into_iter()
        .take(WORST)
        .map(|r| Worst {
            id: r.case.id.clone(),
            value: value(r),
            status: r.record.status.as_str(),
            failed_criteria: r.failed.clone(),
        })
        .collect()
}

fn boundary_rows(boundary: &[CellBoundary]) -> Vec<BoundaryRow> {
    boundary
        .iter()
        .map(|b| BoundaryRow {
            cell: b.cell.iter().map(|(k, v)| (k.clone(), keys::display(v))).collect(),
            bracket: b.bracket.clone(),
            non_monotone: b.non_monotone.clone(),
        })
        .collect()
}

fn summary(spec: &Spec, design: &[Outcome], all: &[Outcome], boundary: &[CellBoundary]) -> Summary {
    let count = |s: Status| design.iter().filter(|r| r.record.status == s).count();
    let passed = design.iter().filter(|r| r.pass()).count();
    Summary {
        version: VERSION,
        design: format!("{:?}", spec.design),
        cases: design.len(),
        boundary_cases: all.len() - design.len(),
        ok: count(Status::Ok),
        refused: count(Status::Refused),
        diverged: count(Status::Diverged),
        passed,
        pass_rate: passed as f64 / design.len().max(1) as f64,
        criteria: spec.criteria.0.clone(),
        heatmap_metric: spec.heatmap_metric.clone(),
        per_axis: per_axis(spec, design),
        worst: worst(spec, design),
        boundary: boundary_rows(boundary),
    }
}

/// Heatmap data for axes `a` and `b` of a full design.
fn grid<'a>(spec: &'a Spec, a: usize, b: usize, rows: &[Outcome], boundary: &[CellBoundary]) -> Grid<'a> {
    let (x, y) = (&spec.axes[a], &spec.axes[b]);
    let level_of = |axis: &super::spec::Axis, case: &Case| {
        let values: Vec<toml::Value> = axis
            .keys
            .iter()
            .map(|k| {
                case.assignments
                    .iter()
                    .find(|(key, _)| key == k)
                    .map(|(_, v)| v.clone())
                    .unwrap_or(toml::Value::Boolean(false))
            })
            .collect();
        axis.levels.iter().position(|l| *l == values)
    };
    let mut cells = vec![vec![heatmap::Cell::default(); y.levels.len()]; x.levels.len()];
    for row in rows {
        let (Some(ix), Some(iy)) = (level_of(x, row.case), level_of(y, row.case)) else { continue };
        let cell = &mut cells[ix][iy];
        if let Some(v) = row.record.metrics.as_ref().and_then(|m| m.get(&spec.heatmap_metric)) {
            cell.worst = Some(cell.worst.map_or(v, |w| w.max(v)));
        }
        cell.cases += 1;
        cell.passed += usize::from(row.pass());
    }
    Grid { x, y, cells, boundary: boundary_line(spec, x, y, boundary) }
}

/// The boundary in the map's level coordinates when the searched key is on one of its axes: for each level of
/// the other axis, the largest passing value over the cells of that level (the most demanding).
fn boundary_line(
    spec: &Spec,
    x: &super::spec::Axis,
    y: &super::spec::Axis,
    boundary: &[CellBoundary],
) -> Vec<(f64, f64)> {
    let Some(b) = &spec.boundary else { return Vec::new() };
    let (searched, other, swap) = if x.keys.contains(&b.axis) {
        (x, y, false)
    } else if y.keys.contains(&b.axis) {
        (y, x, true)
    } else {
        return Vec::new();
    };
    let mut points = Vec::new();
    for (i, level) in other.levels.iter().enumerate() {
        let at_level = boundary
            .iter()
            .filter(|c| other.keys.iter().zip(level).all(|(k, v)| c.cell.iter().any(|(ck, cv)| ck == k && cv == v)));
        let passing = at_level.filter_map(|c| match c.bracket {
            Bracket::Found { passing, .. } => Some(passing),
            _ => None,
        });
        if let Some(coordinate) = passing.reduce(f64::max).and_then(|v| heatmap::level_coordinate(searched, v)) {
            points.push(if swap { (i as f64, coordinate) } else { (coordinate, i as f64) });
        }
    }
    points
}

fn write_heatmaps(dir: &Path, spec: &Spec, rows: &[Outcome], boundary: &[CellBoundary]) -> Result<Vec<String>, String> {
    let mut files = Vec::new();
    if spec.design != Design::Full {
        return Ok(files);
    }
    let multi: Vec<usize> = (0..spec.axes.len()).filter(|&i| spec.axes[i].levels.len() > 1).collect();
    for (n, &a) in multi.iter().enumerate() {
        for &b in &multi[n + 1..] {
            let name = format!("heatmap_{}__{}.png", file_stem(&spec.axes[a].name()), file_stem(&spec.axes[b].name()));
            heatmap::draw(&dir.join(&name), &grid(spec, a, b, rows, boundary), &spec.heatmap_metric)?;
            files.push(name);
        }
    }
    Ok(files)
}

fn file_stem(name: &str) -> String {
    let last = name.split('+').next().unwrap_or(name);
    last.rsplit('.').next().unwrap_or(last).to_string()
}

/// The scenario file of a case, with the command that reproduces it.
fn scenario_file(dir: &Path, case: &Case) -> Result<(), String> {
    let body = toml::to_string(&case.scenario).map_err(|e| format!("case {}: {e}", case.id))?;
    let path = dir.join("cases").join(format!("{}.toml", case.id));
    let text = format!(
        "# agv matrix case {} ({})\n# reproduce, from the matrix folder: agv simulate --scenario cases/{}.toml\n{body}",
        case.id, case.hash, case.id
    );
    std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))
}

fn markdown(spec_text: &str, s: &Summary, design: &[Outcome], heatmaps: &[String]) -> String {
    let mut md = String::new();
    let _ = writeln!(md, "# Slip-robustness matrix\n\nagv {VERSION}, design `{}`: {} cases ({} ok, {} refused, {} diverged), {} pass ({:.1} %); {} boundary cases.\n", s.design, s.cases, s.ok, s.refused, s.diverged, s.passed, 100.0 * s.pass_rate, s.boundary_cases);
    let _ = writeln!(md, "## Criteria (true values, m and rad)\n\n| metric | at most |\n| --- | --- |");
    for (name, bound) in &s.criteria {
        let _ = writeln!(md, "| `{name}` | {bound} |");
    }
    let _ = writeln!(md, "\n## Pass rate per axis value\n");
    for axis in &s.per_axis {
        let _ = writeln!(md, "| `{}` | cases | pass | rate |\n| --- | --- | --- | --- |", axis.axis);
        for l in &axis.levels {
            let _ = writeln!(md, "| {} | {} | {} | {:.0} % |", l.value, l.cases, l.passed, 100.0 * l.pass_rate);
        }
        md.push('\n');
    }
    let _ = writeln!(
        md,
        "## Worst cases by `{}`\n\n| case | value | status | failed |\n| --- | --- | --- | --- |",
        s.heatmap_metric
    );
    for w in &s.worst {
        let value = w.value.map_or("-".into(), |v| format!("{v:.6}"));
        let _ = writeln!(md, "| {} | {value} | {} | {} |", w.id, w.status, w.failed_criteria.join(", "));
    }
    if !s.boundary.is_empty() {
        let _ = writeln!(
            md,
            "\n## Failure boundary\n\n| cell | passes from | fails at | note |\n| --- | --- | --- | --- |"
        );
        for b in &s.boundary {
            let cell = b.cell.iter().map(|(k, v)| format!("{k} = {v}")).collect::<Vec<_>>().join(", ");
            let (passing, failing) = match b.bracket {
                Bracket::Found { passing, failing } => (format!("{passing:.4}"), format!("{failing:.4}")),
                Bracket::AllPass => ("whole bracket".into(), "-".into()),
                Bracket::AllFail => ("-".into(), "whole bracket".into()),
            };
            let note =
                if b.non_monotone.is_empty() { String::new() } else { format!("non-monotone: {:?}", b.non_monotone) };
            let _ = writeln!(md, "| {cell} | {passing} | {failing} | {note} |");
        }
    }
    let failing: Vec<&Outcome> = design.iter().filter(|r| !r.pass()).collect();
    let _ = writeln!(
        md,
        "\n## Failing cases ({})\n\nEach reproduces, from this folder, with the command shown.\n",
        failing.len()
    );
    for r in &failing {
        let _ = writeln!(
            md,
            "- {} ({}): `agv simulate --scenario cases/{}.toml`",
            r.case.id,
            r.failed.join(", "),
            r.case.id
        );
    }
    if !heatmaps.is_empty() {
        let _ = writeln!(md, "\n## Heatmaps\n");
        for h in heatmaps {
            let _ = writeln!(md, "![{h}]({h})");
        }
    }
    let _ = writeln!(md, "\n## Spec\n\n```toml\n{}\n```", spec_text.trim_end());
    md
}

/// Writes every output file of the matrix into `dir`.
pub fn write(
    dir: &Path,
    spec: &Spec,
    spec_text: &str,
    design: &[Case],
    boundary: &[CellBoundary],
    records: &HashMap<String, Record>,
) -> Result<(), MatrixError> {
    write_files(dir, spec, spec_text, design, boundary, records).map_err(MatrixError::Run)
}

fn write_files(
    dir: &Path,
    spec: &Spec,
    spec_text: &str,
    design: &[Case],
    boundary: &[CellBoundary],
    records: &HashMap<String, Record>,
) -> Result<(), String> {
    let design_rows = outcomes(spec, design, records)?;
    let boundary_cases: Vec<Case> = boundary.iter().flat_map(|b| b.cases.iter().cloned()).collect();
    let boundary_rows = outcomes(spec, &boundary_cases, records)?;
    let all: Vec<Outcome> = design_rows
        .iter()
        .chain(&boundary_rows)
        .map(|r| Outcome { case: r.case, record: r.record, failed: r.failed.clone() })
        .collect();
    write_csv(&dir.join("cases.csv"), spec, &all)?;
    std::fs::create_dir_all(dir.join("cases")).map_err(|e| e.to_string())?;
    for row in design_rows.iter().filter(|r| !r.pass()).chain(&boundary_rows) {
        scenario_file(dir, row.case)?;
    }
    let s = summary(spec, &design_rows, &all, boundary);
    let json = serde_json::to_string_pretty(&s).map_err(|e| e.to_string())? + "\n";
    std::fs::write(dir.join("summary.json"), json).map_err(|e| e.to_string())?;
    let heatmaps = write_heatmaps(dir, spec, &design_rows, boundary)?;
    std::fs::write(dir.join("report.md"), markdown(spec_text, &s, &design_rows, &heatmaps)).map_err(|e| e.to_string())
}
