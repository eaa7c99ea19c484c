//! Solution verification (`agv matrix verify`): the spec run as written and again with every case's physics
//! step halved and quartered, each into its own folder (`step-1`, `step-2`, `step-4`, each a whole, resumable
//! matrix), then compared. Per case: each criterion's metric at the three steps, its change against the finest,
//! and whether the verdict holds; per cell, with replicates: the pass probability and each metric's median at
//! the three steps. The finest step stands for the converged solution: a 4x finer step (the step at which the
//! physics plant's paper-case ensemble stops moving, `plant/examples/step_study.rs` and
//! book/src/physics/verification.md). The spec's boundary search is left out of the three runs: it would
//! bisect along other paths at each step.

use crate::distribution_change::{distribution_change, DistributionChange};
use crate::driver::{run_matrix, Options};
use crate::engine::Engine;
use crate::error::{MatrixError, SpecError};
use crate::median_change::{median_change, MedianChange, Resolution};
use crate::replicate::cell_of;
use crate::spec::Spec;
use agv_sim::statistics::quantile;
use std::collections::HashMap;
use std::fmt::Write as _;
use std::path::Path;

/// The physics-step divisors run, the last the reference.
pub const DIVISORS: [u32; 3] = [1, 2, 4];

/// The tolerance (fraction) against which each cell's median change is resolved: the 2 % to which a default-step
/// ensemble median is to match the converged one.
pub const MEDIAN_TOLERANCE: f64 = 0.02;

/// The spec's text with `physics_step_divisor` set to `divisor` (comments are not kept).
fn with_divisor(text: &str, divisor: u32) -> Result<String, SpecError> {
    let mut table: toml::Table = toml::from_str(text)?;
    let base = table.get("physics_step_divisor").and_then(toml::Value::as_integer).unwrap_or(1);
    // The comparison is of the design's cases: a boundary search would bisect along other paths at each step.
    table.remove("boundary");
    table.insert("physics_step_divisor".into(), toml::Value::Integer(base * i64::from(divisor)));
    Ok(toml::to_string(&table)?)
}

/// One report table of a finished folder (cases.csv or cells.csv): its header and rows keyed by the first column.
struct Table {
    header: Vec<String>,
    rows: Vec<(String, Vec<String>)>,
}

impl Table {
    fn read(path: &Path) -> Result<Table, MatrixError> {
        let mut reader = csv::Reader::from_path(path).map_err(MatrixError::io(path.display()))?;
        let header = reader.headers().map_err(MatrixError::io(path.display()))?.iter().map(String::from).collect();
        let mut rows = Vec::new();
        for record in reader.records() {
            let record = record.map_err(MatrixError::io(path.display()))?;
            let fields: Vec<String> = record.iter().map(String::from).collect();
            rows.push((fields[0].clone(), fields));
        }
        Ok(Table { header, rows })
    }

    fn column(&self, name: &str) -> Option<usize> {
        self.header.iter().position(|h| h == name)
    }

    /// The number in `column` of every row, by its key.
    fn numbers(&self, column: usize) -> HashMap<&str, f64> {
        self.rows.iter().filter_map(|(k, f)| f[column].parse().ok().map(|v| (k.as_str(), v))).collect()
    }
}

/// What the comparison found over one kind of row (cases or cells).
struct Comparison {
    /// Rows compared.
    rows: usize,
    /// Per divisor: rows whose verdict differs from the finest step's.
    flips: Vec<usize>,
    /// Per divisor: pass rate (cases) or mean pass probability (cells).
    pass: Vec<f64>,
    /// Per criterion metric, per divisor: the relative changes against the finest step, sorted by size.
    changes: Vec<(String, Vec<Vec<f64>>)>,
    /// Cells with replicates, per divisor: (cells whose verdict is undecided, decided verdicts unlike the finest
    /// step's decided one); see [`Decided`].
    decided: Option<Vec<(usize, usize)>>,
}

/// A cell's verdict as its replicates decide it: pass when the Wilson 95 % interval of P(pass) lies at or above
/// the level, fail when below it, else undecided. A cell at P = 0.5 of 20 replicates has the interval
/// [0.30, 0.70]: which side of 0.5 its P falls is a coin toss, and a "flip" there measures the replicates, not the
/// physics step.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Decided {
    Pass,
    Fail,
    Undecided,
}

impl Decided {
    fn of(low: f64, high: f64, level: f64) -> Decided {
        if low >= level - 1e-9 {
            Decided::Pass
        } else if high < level - 1e-9 {
            Decided::Fail
        } else {
            Decided::Undecided
        }
    }
}

/// Per divisor: (undecided cells, decided verdicts unlike the finest step's decided one), over the design cells.
fn decided_flips(tables: &[Table], level: f64) -> Result<Vec<(usize, usize)>, MatrixError> {
    let column = |t: &Table, name: &str| t.column(name).ok_or_else(|| MatrixError::MissingColumn(name.to_string()));
    let verdicts: Vec<HashMap<String, Decided>> = tables
        .iter()
        .map(|t| {
            let (low, high) = (t.numbers(column(t, "wilson_low")?), t.numbers(column(t, "wilson_high")?));
            Ok(low
                .iter()
                .filter(|(id, _)| id.starts_with('c'))
                .filter_map(|(id, &l)| high.get(id).map(|&h| (id.to_string(), Decided::of(l, h, level))))
                .collect())
        })
        .collect::<Result<_, MatrixError>>()?;
    let finest = &verdicts[verdicts.len() - 1];
    Ok(verdicts
        .iter()
        .map(|v| {
            let undecided = v.values().filter(|&&d| d == Decided::Undecided).count();
            let flips = v
                .iter()
                .filter(|(id, &d)| {
                    let f = finest.get(*id).copied().unwrap_or(Decided::Undecided);
                    d != Decided::Undecided && f != Decided::Undecided && d != f
                })
                .count();
            (undecided, flips)
        })
        .collect())
}

/// Runs the spec at the three steps into `options.out/step-D` and writes `verify.csv`, `verify-cells.csv` (with
/// replicates) and `verify.md` there; returns verify.md's text.
pub fn verify(spec: &Spec, text: &str, options: &Options, engine: &dyn Engine) -> Result<String, MatrixError> {
    for divisor in DIVISORS {
        let text = with_divisor(text, divisor)?;
        let refined = Spec { max_cases: spec.max_cases, ..Spec::from_toml(&text)? };
        let out = options.out.join(format!("step-{divisor}"));
        eprintln!("agv matrix verify: the physics step / {divisor} into {}", out.display());
        run_matrix(&refined, &text, &Options { out, ..options.clone() }, engine)?;
    }
    let folder = |d: u32| options.out.join(format!("step-{d}"));
    let criteria: Vec<String> = spec.criteria.0.iter().map(|(n, _)| n.clone()).collect();
    let cases: Vec<Table> =
        DIVISORS.iter().map(|&d| Table::read(&folder(d).join("cases.csv"))).collect::<Result<_, _>>()?;
    let (case_table, by_case) = compare(&cases, &criteria, "pass", |v| v == "true", |m| m.to_string())?;
    let file = options.out.join("verify.csv");
    std::fs::write(&file, case_table).map_err(MatrixError::io(file.display()))?;
    let by_cell = if spec.replicates.count > 1 {
        let cells: Vec<Table> =
            DIVISORS.iter().map(|&d| Table::read(&folder(d).join("cells.csv"))).collect::<Result<_, _>>()?;
        let level = spec.boundary.as_ref().map_or(0.5, |b| b.probability);
        let passes = move |v: &str| v.parse::<f64>().is_ok_and(|p| p >= level - 1e-9);
        let (table, mut comparison) =
            compare(&cells, &criteria, "pass_probability", passes, |m| format!("{m}_median"))?;
        comparison.decided = Some(decided_flips(&cells, level)?);
        let file = options.out.join("verify-cells.csv");
        std::fs::write(&file, table).map_err(MatrixError::io(file.display()))?;
        let medians = median_changes(&cases, &criteria)?;
        let file = options.out.join("verify-medians.csv");
        std::fs::write(&file, medians_csv(&medians)).map_err(MatrixError::io(file.display()))?;
        Some((comparison, medians))
    } else {
        None
    };
    let md = markdown(spec, &by_case, by_cell.as_ref());
    let file = options.out.join("verify.md");
    std::fs::write(&file, &md).map_err(MatrixError::io(file.display()))?;
    Ok(md)
}

/// One criterion metric's median changes: per divisor but the finest, each design cell's (by id, in id order);
/// and the same cells' distribution changes, entry for entry.
struct MedianChanges {
    metric: String,
    per_divisor: Vec<Vec<(String, MedianChange)>>,
    distributions: Vec<Vec<DistributionChange>>,
}

/// Each cell's median change of each criterion metric at each coarser step against the finest, from the
/// replicates' metrics in the cases tables (one per divisor); replicates with a non-finite metric at either step
/// are left out of that cell's pairs.
fn median_changes(cases: &[Table], criteria: &[String]) -> Result<Vec<MedianChanges>, MatrixError> {
    let finest = cases.len() - 1;
    // The design's replicates, (cell, case), grouped by cell.
    let mut replicates: Vec<(&str, &str)> = cases[finest]
        .rows
        .iter()
        .filter(|(id, _)| id.starts_with('c'))
        .map(|(id, _)| (cell_of(id), id.as_str()))
        .collect();
    replicates.sort();
    let mut all = Vec::new();
    for (m, metric) in criteria.iter().enumerate() {
        let values: Vec<HashMap<&str, f64>> = cases
            .iter()
            .map(|t| t.column(metric).map(|c| t.numbers(c)).ok_or_else(|| MatrixError::MissingColumn(metric.clone())))
            .collect::<Result<_, _>>()?;
        let (per_divisor, distributions) = (0..finest)
            .map(|k| {
                let (mut changes, mut distributions) = (Vec::new(), Vec::new());
                for (c, group) in replicates.chunk_by(|a, b| a.0 == b.0).enumerate() {
                    let pairs: Vec<(f64, f64)> = group
                        .iter()
                        .filter_map(|(_, id)| Some((*values[k].get(id)?, *values[finest].get(id)?)))
                        .filter(|(a, b)| a.is_finite() && b.is_finite())
                        .collect();
                    let seed = ((m as u64) << 40) ^ ((k as u64) << 32) ^ c as u64;
                    // Both need two pairs; the median's change also a fine median other than 0.
                    if let (Some(change), Some(distribution)) =
                        (median_change(&pairs, seed), distribution_change(&pairs))
                    {
                        changes.push((group[0].0.to_string(), change));
                        distributions.push(distribution);
                    }
                }
                (changes, distributions)
            })
            .unzip();
        all.push(MedianChanges { metric: metric.clone(), per_divisor, distributions });
    }
    Ok(all)
}

/// verify-medians.csv: one row per cell, metric and coarser step.
fn medians_csv(medians: &[MedianChanges]) -> String {
    let mut out = String::from(
        "cell,metric,step_divisor,median_change,change_low,change_high,resolution,ks_distance,ks_critical\n",
    );
    for m in medians {
        for (k, (changes, distributions)) in m.per_divisor.iter().zip(&m.distributions).enumerate() {
            for ((cell, c), d) in changes.iter().zip(distributions) {
                let resolution = format!("{:?}", c.resolution(MEDIAN_TOLERANCE)).to_lowercase();
                let _ = writeln!(
                    out,
                    "{cell},{},{},{:?},{:?},{:?},{resolution},{:?},{:?}",
                    m.metric, DIVISORS[k], c.change, c.low, c.high, d.distance, d.critical
                );
            }
        }
    }
    out
}

/// Compares the rows of the tables (one per divisor, the same design) on the verdict column `verdict` and on
/// each criterion's metric (its column named by `metric_column`); returns the comparison table and totals.
fn compare(
    tables: &[Table],
    criteria: &[String],
    verdict: &str,
    passes: impl Fn(&str) -> bool,
    metric_column: impl Fn(&str) -> String,
) -> Result<(String, Comparison), MatrixError> {
    let missing = |name: &str| MatrixError::MissingColumn(name.to_string());
    let verdicts: Vec<usize> =
        tables.iter().map(|t| t.column(verdict).ok_or_else(|| missing(verdict))).collect::<Result<_, _>>()?;
    let mut metrics = Vec::new();
    for name in criteria {
        let column = metric_column(name);
        let values: Vec<HashMap<&str, f64>> = tables
            .iter()
            .map(|t| t.column(&column).map(|c| t.numbers(c)).ok_or_else(|| missing(&column)))
            .collect::<Result<_, _>>()?;
        metrics.push((name.clone(), values));
    }
    let finest = tables.len() - 1;
    let mut out = String::from("id");
    for (name, _) in &metrics {
        for d in DIVISORS {
            let _ = write!(out, ",{name}_step{d}");
        }
        let _ = write!(out, ",{name}_change");
    }
    for d in DIVISORS {
        let _ = write!(out, ",{verdict}_step{d}");
    }
    out.push_str(",verdict_holds\n");
    let n = tables.len();
    let mut comparison = Comparison {
        rows: 0,
        flips: vec![0; n],
        pass: vec![0.0; n],
        changes: metrics.iter().map(|(name, _)| (name.clone(), vec![Vec::new(); n])).collect(),
        decided: None,
    };
    // Design rows only: the boundary search's probes differ from step to step.
    for (id, _) in tables[finest].rows.iter().filter(|(id, _)| id.starts_with('c')) {
        let rows: Option<Vec<&Vec<String>>> =
            tables.iter().map(|t| t.rows.iter().find(|(k, _)| k == id).map(|(_, f)| f)).collect();
        let Some(rows) = rows else { continue };
        comparison.rows += 1;
        let _ = write!(out, "{id}");
        for ((_, values), (_, changes)) in metrics.iter().zip(&mut comparison.changes) {
            let reference = values[finest].get(id.as_str()).copied();
            for v in values {
                let _ = write!(out, ",{}", v.get(id.as_str()).map(|x| format!("{x:?}")).unwrap_or_default());
            }
            let change = |v: Option<f64>| match (v, reference) {
                (Some(v), Some(r)) if r != 0.0 => Some((v - r) / r.abs()),
                (Some(0.0), Some(_)) => Some(0.0),
                _ => None,
            };
            let _ = write!(
                out,
                ",{}",
                change(values[0].get(id.as_str()).copied()).map(|c| format!("{c:?}")).unwrap_or_default()
            );
            for (k, v) in values.iter().enumerate() {
                if let Some(c) = change(v.get(id.as_str()).copied()) {
                    changes[k].push(c.abs());
                }
            }
        }
        let verdict_of: Vec<bool> = rows.iter().zip(&verdicts).map(|(f, &c)| passes(&f[c])).collect();
        for (k, (f, &c)) in rows.iter().zip(&verdicts).enumerate() {
            let _ = write!(out, ",{}", f[c]);
            comparison.flips[k] += usize::from(verdict_of[k] != verdict_of[finest]);
            comparison.pass[k] += f[c].parse::<f64>().unwrap_or(if f[c] == "true" { 1.0 } else { 0.0 });
        }
        let _ = writeln!(out, ",{}", verdict_of.iter().all(|&v| v == verdict_of[finest]));
    }
    for p in &mut comparison.pass {
        *p /= comparison.rows.max(1) as f64;
    }
    for (_, changes) in &mut comparison.changes {
        for c in changes {
            c.sort_by(f64::total_cmp);
        }
    }
    Ok((out, comparison))
}

/// verify.md: the tables of the comparison.
fn markdown(spec: &Spec, cases: &Comparison, cells: Option<&(Comparison, Vec<MedianChanges>)>) -> String {
    let step = spec.base.get("physics_plant").and_then(|p| p.get("physics_step")).and_then(toml::Value::as_float);
    let step = step.unwrap_or(agv_plant::PhysicsParams::default().physics_step);
    let mut md = format!(
        "# Solution verification\n\nThe spec at physics steps h, h/2 and h/4 (h = {} ms unless an axis sets it); \
         changes are relative to h/4.\n\n",
        step * 1e3
    );
    section(&mut md, "Cases", "pass rate", cases);
    if let Some(cells) = cells {
        let level = spec.boundary.as_ref().map_or(0.5, |b| b.probability);
        md.push_str(&format!(
            "\nWith {} replicates a cell: its verdict is P(pass) >= {level}; it is decided when the Wilson 95 % \
             interval of P(pass) lies on one side of {level}; the metrics are the cells' medians.\n\n",
            spec.replicates.count
        ));
        section(&mut md, "Cells", "mean P(pass)", &cells.0);
        medians_section(&mut md, &cells.1);
    }
    md
}

/// The cells' median changes resolved against [`MEDIAN_TOLERANCE`], and their mean over the cells.
fn medians_section(md: &mut String, medians: &[MedianChanges]) {
    let tolerance = 100.0 * MEDIAN_TOLERANCE;
    let _ = writeln!(
        md,
        "\nEach cell's median change with a 95 % paired-bootstrap interval ({} resamples of the replicates, \
         verify-medians.csv): *converged* when the interval lies within +-{tolerance} %, *changed* when it lies \
         beyond, else *unresolved* by the replicates. The mean change over the cells, with its 95 % interval \
         (+-1.96 standard errors), is the step's bias across the matrix. A cell's distribution is unlike the \
         finest step's when a two-sample Kolmogorov-Smirnov test of its replicates rejects at 5 % \
         (ks_distance against ks_critical; independent samples would give about 5 % of the cells by chance).\n",
        crate::median_change::RESAMPLES
    );
    let _ = writeln!(md, "| cells' medians | h | h/2 |\n| --- | --- | --- |");
    for m in medians {
        let count = |changes: &[(String, MedianChange)], r: Resolution| {
            changes.iter().filter(|(_, c)| c.resolution(MEDIAN_TOLERANCE) == r).count()
        };
        let tally: Vec<String> = m
            .per_divisor
            .iter()
            .map(|c| {
                let (yes, no, open) =
                    (count(c, Resolution::Converged), count(c, Resolution::Changed), count(c, Resolution::Unresolved));
                format!("{yes} / {no} / {open}")
            })
            .collect();
        let bias: Vec<String> = m.per_divisor.iter().map(|c| mean_with_interval(c)).collect();
        let unlike: Vec<String> = m
            .distributions
            .iter()
            .map(|d| format!("{} of {}", d.iter().filter(|d| d.rejected()).count(), d.len()))
            .collect();
        let _ = writeln!(md, "| {}: converged / changed / unresolved | {} |", m.metric, tally.join(" | "));
        let _ = writeln!(md, "| {}: mean change [95 %] | {} |", m.metric, bias.join(" | "));
        let _ = writeln!(md, "| {}: distributions unlike the finest (KS, 5 %) | {} |", m.metric, unlike.join(" | "));
    }
}

/// The mean of the cells' median changes with +-1.96 standard errors, in per cent.
fn mean_with_interval(changes: &[(String, MedianChange)]) -> String {
    let n = changes.len() as f64;
    if changes.len() < 2 {
        return "-".into();
    }
    let mean = changes.iter().map(|(_, c)| c.change).sum::<f64>() / n;
    let variance = changes.iter().map(|(_, c)| (c.change - mean).powi(2)).sum::<f64>() / (n - 1.0);
    let half = 1.96 * (variance / n).sqrt();
    format!("{:.1} % [{:.1}, {:.1}]", 100.0 * mean, 100.0 * (mean - half), 100.0 * (mean + half))
}

fn section(md: &mut String, title: &str, pass: &str, c: &Comparison) {
    let _ = writeln!(md, "## {title} ({})\n", c.rows);
    let _ = writeln!(md, "| | h | h/2 | h/4 |\n| --- | --- | --- | --- |");
    let row = |v: &[String]| v.join(" | ");
    let _ = writeln!(md, "| {pass} | {} |", row(&c.pass.iter().map(|p| format!("{:.3}", p)).collect::<Vec<_>>()));
    let _ =
        writeln!(md, "| verdicts unlike h/4 | {} |", row(&c.flips.iter().map(|f| f.to_string()).collect::<Vec<_>>()));
    if let Some(decided) = &c.decided {
        let undecided: Vec<String> = decided.iter().map(|(u, _)| u.to_string()).collect();
        let flips: Vec<String> = decided.iter().map(|(_, f)| f.to_string()).collect();
        let _ = writeln!(md, "| cells undecided (Wilson 95 % interval across the level) | {} |", row(&undecided));
        let _ = writeln!(md, "| decided verdicts unlike h/4's decided ones | {} |", row(&flips));
    }
    for (name, changes) in &c.changes {
        let stat = |q: f64| {
            changes
                .iter()
                .map(|v| quantile(v, q).map_or("-".into(), |x| format!("{:.1} %", 100.0 * x)))
                .collect::<Vec<_>>()
        };
        let _ = writeln!(md, "| {name}: median change | {} |", row(&stat(0.5)));
        let _ = writeln!(md, "| {name}: 90th percentile | {} |", row(&stat(0.9)));
        let _ = writeln!(md, "| {name}: largest | {} |", row(&stat(1.0)));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cells(rows: &[(&str, f64, f64)]) -> Table {
        let header = ["cell", "wilson_low", "wilson_high"].map(String::from).to_vec();
        let rows = rows.iter().map(|(id, l, h)| (id.to_string(), vec![id.to_string(), l.to_string(), h.to_string()]));
        Table { header, rows: rows.collect() }
    }

    #[test]
    fn only_decided_verdicts_count_as_flips() {
        // 20 replicates: 10 pass [0.30, 0.70], 7 pass [0.18, 0.57], 20 pass [0.84, 1], 0 pass [0, 0.16].
        let coarse = cells(&[("c0", 0.30, 0.70), ("c1", 0.84, 1.0), ("c2", 0.84, 1.0), ("b0", 0.0, 0.16)]);
        let fine = cells(&[("c0", 0.18, 0.57), ("c1", 0.84, 1.0), ("c2", 0.0, 0.16), ("b0", 0.84, 1.0)]);
        let found = decided_flips(&[coarse, fine], 0.5).unwrap();
        // c0 is undecided at both steps (no flip though its P crosses 0.5); c2 flips; the probe b0 is not a cell.
        assert_eq!(found, vec![(1, 1), (1, 0)]);
        assert!(Decided::of(0.5, 0.9, 0.5) == Decided::Pass && Decided::of(0.1, 0.49, 0.5) == Decided::Fail);
    }
}
