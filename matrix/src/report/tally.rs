//! What the report keeps of the design's cases as they stream past: counts, pass rates per axis value and the
//! few worst cases (the heatmaps' cells are [`super::design_cells`]); and how a case's levels are numbered.

use super::summary::{AxisRate, LevelRate, Worst};
use crate::case::Case;
use crate::keys;
use crate::ledger::{Record, Status};
use crate::spec::{Axis, Design, Spec};
use std::cmp::Reverse;
use std::collections::HashMap;

/// Worst cases listed in the summary and the report.
const WORST: usize = 10;

/// The order of the worst cases: those that did not run to the end first, then by the heatmap metric, largest
/// first, then by id.
type WorstKey = (bool, Reverse<Option<u64>>, String);

/// The values of one axis seen so far, in order of first appearance, each with its pass count.
#[derive(Default)]
struct Levels {
    rates: Vec<LevelRate>,
    slot: HashMap<String, usize>,
}

/// The running totals of the design's cases.
pub(super) struct Tally<'a> {
    spec: &'a Spec,
    pub cases: usize,
    pub ok: usize,
    pub refused: usize,
    pub diverged: usize,
    pub stopped: usize,
    pub passed: usize,
    levels: Vec<Levels>,
    worst: Vec<(WorstKey, Worst)>,
}

impl<'a> Tally<'a> {
    /// Nothing counted yet.
    pub fn new(spec: &'a Spec) -> Self {
        Tally {
            spec,
            cases: 0,
            ok: 0,
            refused: 0,
            diverged: 0,
            stopped: 0,
            passed: 0,
            levels: spec.axes.iter().map(|_| Levels::default()).collect(),
            worst: Vec::new(),
        }
    }

    /// Counts one design case with its record and the criteria it fails.
    pub fn add(&mut self, case: &Case, record: &Record, failed: &[String]) {
        let pass = failed.is_empty();
        self.cases += 1;
        match record.status {
            Status::Ok => self.ok += 1,
            Status::Refused => self.refused += 1,
            Status::Diverged => self.diverged += 1,
            Status::Stopped => self.stopped += 1,
        }
        self.passed += usize::from(pass);
        for (axis, levels) in self.spec.axes.iter().zip(&mut self.levels) {
            let value = level_label(self.spec, axis, case);
            let slot = match levels.slot.get(&value) {
                Some(&slot) => slot,
                None => {
                    levels.slot.insert(value.clone(), levels.rates.len());
                    levels.rates.push(LevelRate { value, cases: 0, passed: 0, pass_rate: 0.0 });
                    levels.rates.len() - 1
                }
            };
            levels.rates[slot].cases += 1;
            levels.rates[slot].passed += usize::from(pass);
        }
        let value = record.metrics.as_ref().and_then(|m| m.get(&self.spec.heatmap_metric));
        self.add_worst(case, record, failed, value);
    }

    /// Keeps the case if it is among the [`WORST`] so far.
    fn add_worst(&mut self, case: &Case, record: &Record, failed: &[String], value: Option<f64>) {
        let key = (record.status == Status::Ok, Reverse(value.map(f64::to_bits)), case.id.clone());
        if self.worst.len() == WORST && self.worst.last().is_some_and(|(last, _)| key >= *last) {
            return;
        }
        let worst =
            Worst { id: case.id.clone(), value, status: record.status.as_str(), failed_criteria: failed.to_vec() };
        let at = self.worst.partition_point(|(k, _)| *k < key);
        self.worst.insert(at, (key, worst));
        self.worst.truncate(WORST);
    }

    /// The pass rate per level of each axis.
    pub fn per_axis(&mut self) -> Vec<AxisRate> {
        let sampled = matches!(self.spec.design, Design::LatinHypercube | Design::Sobol);
        self.spec
            .axes
            .iter()
            .zip(std::mem::take(&mut self.levels))
            .map(|(axis, levels)| {
                let mut rates = levels.rates;
                if sampled {
                    rates.sort_by(|a, b| a.value.cmp(&b.value));
                }
                for l in &mut rates {
                    l.pass_rate = l.passed as f64 / l.cases as f64;
                }
                AxisRate { axis: axis.name(), levels: rates }
            })
            .collect()
    }

    /// The worst cases, worst first.
    pub fn worst(&self) -> Vec<Worst> {
        self.worst.iter().map(|(_, w)| w.clone()).collect()
    }
}

/// Bins a sampled interval is counted in.
const BINS: usize = 5;

/// The level of `axis` that `case` is counted under: its values, or for a sampled interval the one of
/// [`BINS`] equal bins that holds its value.
fn level_label(spec: &Spec, axis: &Axis, case: &Case) -> String {
    match (sampled_interval(spec, axis), level_index(spec, axis, case)) {
        (Some(interval), Some(bin)) => bin_label(interval, bin),
        _ => case.values_text(&axis.keys).join(", "),
    }
}

/// The label of `bin` of a sampled interval: its edges.
fn bin_label((lo, hi): (f64, f64), bin: usize) -> String {
    let edge = |k: usize| lo + (hi - lo) * k as f64 / BINS as f64;
    format!("[{:.4}, {:.4}]", edge(bin), edge(bin + 1))
}

/// How many levels of `axis` the report counts: its values, or for a sampled interval its bins.
pub(super) fn level_count(spec: &Spec, axis: &Axis) -> usize {
    match sampled_interval(spec, axis) {
        Some(_) => BINS,
        None => axis.levels.len(),
    }
}

/// The pairs (a, b), a < b, of the axes with more than one level the report counts: one heatmap each.
pub(super) fn axis_pairs(spec: &Spec) -> Vec<(usize, usize)> {
    let multi: Vec<usize> = (0..spec.axes.len()).filter(|&i| level_count(spec, &spec.axes[i]) > 1).collect();
    multi.iter().enumerate().flat_map(|(n, &a)| multi[n + 1..].iter().map(move |&b| (a, b))).collect()
}

/// The interval of `axis` when the design samples it.
fn sampled_interval(spec: &Spec, axis: &Axis) -> Option<(f64, f64)> {
    match (spec.design, axis.continuous) {
        (Design::LatinHypercube | Design::Sobol, Some(c)) => Some((c.start.min(c.stop), c.start.max(c.stop))),
        _ => None,
    }
}

/// The labels of the levels of `axis`, as [`level_index`] numbers them: its values, or for a sampled interval
/// its bins.
pub(super) fn level_labels(spec: &Spec, axis: &Axis) -> Vec<String> {
    match sampled_interval(spec, axis) {
        Some(interval) => (0..BINS).map(|bin| bin_label(interval, bin)).collect(),
        None => axis.levels.iter().map(|l| l.iter().map(keys::display).collect::<Vec<_>>().join(", ")).collect(),
    }
}

/// The level index of every axis that `case` is counted under, in the spec's axis order.
pub(super) fn case_levels(spec: &Spec, case: &Case) -> Vec<Option<usize>> {
    spec.axes.iter().map(|axis| level_index(spec, axis, case)).collect()
}

/// The index of the level (or, for a sampled interval, the bin) of `axis` that `case` is counted under.
pub(super) fn level_index(spec: &Spec, axis: &Axis, case: &Case) -> Option<usize> {
    match sampled_interval(spec, axis) {
        Some((lo, hi)) => {
            let v: f64 = case.values_text(&axis.keys).join(", ").parse().ok()?;
            Some((((v - lo) / (hi - lo) * BINS as f64) as usize).min(BINS - 1))
        }
        None => level_of(axis, case),
    }
}

/// The index of the level of `axis` that `case` assigns, if it is one of the axis's levels.
fn level_of(axis: &Axis, case: &Case) -> Option<usize> {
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
}
