//! The failure boundary: for every cell of the other axes, bisection on one key for the value at which the
//! case starts to pass or to fail, with a check of the bracket against the grid's own cases.

use super::case::Case;
use super::design::Assignments;
use super::keys;
use super::ledger::Record;
use super::runner::failed_criteria;
use super::spec::{Boundary, Spec};
use crate::error::MatrixError;
use rayon::prelude::*;
use serde::Serialize;

/// Where the boundary of one cell lies.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum Bracket {
    /// Passing at `passing`, failing at `failing`, |passing - failing| <= tolerance.
    Found {
        /// The passing end.
        passing: f64,
        /// The failing end.
        failing: f64,
    },
    /// Both ends pass.
    AllPass,
    /// Both ends fail.
    AllFail,
}

/// The boundary search of one cell.
#[derive(Clone, Debug)]
pub struct CellBoundary {
    /// The other axes' values of the cell.
    pub cell: Assignments,
    /// The result.
    pub bracket: Bracket,
    /// Grid cases of the cell that contradict a monotone boundary (value and pass), empty when none.
    pub non_monotone: Vec<(f64, bool)>,
    /// The cases the bisection ran, in order.
    pub cases: Vec<Case>,
}

/// Evaluates a case: runs it or finds it in the ledger.
pub type Evaluate<'a> = dyn Fn(&Case) -> Result<Record, MatrixError> + Sync + 'a;

fn is_boundary_key(boundary: &Boundary, key: &str) -> bool {
    key == boundary.axis || boundary.follow.iter().any(|(k, _)| k == key)
}

/// The cells: the distinct values of the other axes among the design's cases, in order of first appearance.
pub fn cells(boundary: &Boundary, design: &[Case]) -> Vec<Assignments> {
    let mut cells: Vec<Assignments> = Vec::new();
    for case in design {
        let cell: Assignments =
            case.assignments.iter().filter(|(k, _)| !is_boundary_key(boundary, k)).cloned().collect();
        if !cells.contains(&cell) {
            cells.push(cell);
        }
    }
    if cells.is_empty() {
        cells.push(Vec::new());
    }
    cells
}

fn probe(
    spec: &Spec,
    boundary: &Boundary,
    index: usize,
    cell: &Assignments,
    step: usize,
    value: f64,
) -> Result<Case, MatrixError> {
    let mut assignments = cell.clone();
    assignments.push((boundary.axis.clone(), toml::Value::Float(value)));
    assignments.extend(boundary.follow.iter().map(|(k, f)| (k.clone(), toml::Value::Float(f * value))));
    Ok(Case::of_spec(format!("b{index:03}-{step:02}"), spec, assignments)?)
}

/// Whether `passed` of `n` replicates reach the pass probability `level` (a share, exactly: no rounding).
fn passes_at(passed: usize, n: usize, level: f64) -> bool {
    passed as f64 >= level * n as f64 - 1e-9
}

fn search_cell(
    spec: &Spec,
    boundary: &Boundary,
    index: usize,
    cell: &Assignments,
    design: &[Case],
    evaluate: &Evaluate,
) -> Result<CellBoundary, MatrixError> {
    let (mut cases, mut step) = (Vec::new(), 0);
    let reps = spec.replicates;
    // A value passes when enough of its replicates do.
    let mut passes = |value: f64, cases: &mut Vec<Case>| -> Result<bool, MatrixError> {
        let case = probe(spec, boundary, index, cell, step, value)?;
        step += 1;
        let mut passed = 0;
        for r in 0..reps.count {
            let replicate = case.clone().replicate(r, &reps, &spec.engine_tag);
            passed += usize::from(failed_criteria(spec, &evaluate(&replicate)?).is_empty());
            cases.push(replicate);
        }
        Ok(passes_at(passed, reps.count, boundary.probability))
    };
    let (mut lo, mut hi) = (boundary.lo, boundary.hi);
    let lo_passes = passes(lo, &mut cases)?;
    let hi_passes = passes(hi, &mut cases)?;
    let bracket = if lo_passes == hi_passes {
        if lo_passes {
            Bracket::AllPass
        } else {
            Bracket::AllFail
        }
    } else {
        while hi - lo > boundary.tolerance {
            let mid = 0.5 * (lo + hi);
            if passes(mid, &mut cases)? == lo_passes {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        if lo_passes {
            Bracket::Found { passing: lo, failing: hi }
        } else {
            Bracket::Found { passing: hi, failing: lo }
        }
    };
    let non_monotone = contradictions(spec, boundary, cell, design, &bracket, evaluate)?;
    Ok(CellBoundary { cell: cell.clone(), bracket, non_monotone, cases })
}

/// The design's cases of this cell on the searched axis that disagree with the bracket.
fn contradictions(
    spec: &Spec,
    boundary: &Boundary,
    cell: &Assignments,
    design: &[Case],
    bracket: &Bracket,
    evaluate: &Evaluate,
) -> Result<Vec<(f64, bool)>, MatrixError> {
    // Each value's replicates: (value, passed, runs), in order of first appearance.
    let mut values: Vec<(f64, usize, usize)> = Vec::new();
    for case in design {
        let in_cell = case.assignments.iter().filter(|(k, _)| !is_boundary_key(boundary, k)).eq(cell.iter());
        let Some(value) = case.assignments.iter().find(|(k, _)| *k == boundary.axis).and_then(|(_, v)| keys::number(v))
        else {
            continue;
        };
        if !in_cell {
            continue;
        }
        let pass = usize::from(failed_criteria(spec, &evaluate(case)?).is_empty());
        match values.iter_mut().find(|(v, _, _)| *v == value) {
            Some(entry) => {
                entry.1 += pass;
                entry.2 += 1;
            }
            None => values.push((value, pass, 1)),
        }
    }
    let mut found = Vec::new();
    for (value, passed, runs) in values {
        let pass = passes_at(passed, runs, boundary.probability);
        let expected = match bracket {
            Bracket::AllPass if (boundary.lo..=boundary.hi).contains(&value) => Some(true),
            Bracket::AllFail if (boundary.lo..=boundary.hi).contains(&value) => Some(false),
            Bracket::Found { passing, failing } => {
                let on_passing_side = if passing > failing { value >= *passing } else { value <= *passing };
                let on_failing_side = if passing > failing { value <= *failing } else { value >= *failing };
                on_passing_side.then_some(true).or(on_failing_side.then_some(false))
            }
            _ => None,
        };
        if expected.is_some_and(|e| e != pass) {
            found.push((value, pass));
        }
    }
    Ok(found)
}

/// Finds a case's record in a ledger: none when the ledger lacks it.
pub type Known<'a> = dyn Fn(&Case) -> Result<Option<Record>, MatrixError> + Sync + 'a;

/// The next cases the boundary search needs that `known` lacks: for every cell, the first step of its
/// bisection whose record is missing, so that a scheduler can run one step of every cell per round. Empty when
/// the search is complete (or there is none). The design's cases must all be known.
pub fn pending(spec: &Spec, design: &[Case], known: &Known) -> Result<Vec<Case>, MatrixError> {
    let Some(boundary) = &spec.boundary else { return Ok(Vec::new()) };
    let mut waiting = Vec::new();
    for (i, cell) in cells(boundary, design).iter().enumerate() {
        let wanted = std::sync::Mutex::new(None);
        let lookup = |case: &Case| {
            known(case)?.ok_or_else(|| {
                *wanted.lock().expect("wanted lock") = Some(case.clone());
                MatrixError::Waiting
            })
        };
        match search_cell(spec, boundary, i, cell, design, &lookup) {
            Ok(_) => {}
            Err(MatrixError::Waiting) => waiting.extend(wanted.into_inner().expect("wanted lock")),
            Err(e) => return Err(e),
        }
    }
    Ok(waiting)
}

/// The boundary of every cell, cells in parallel (each bisection runs in order).
pub fn search(spec: &Spec, design: &[Case], evaluate: &Evaluate) -> Result<Vec<CellBoundary>, MatrixError> {
    let Some(boundary) = &spec.boundary else { return Ok(Vec::new()) };
    let cells = cells(boundary, design);
    cells.par_iter().enumerate().map(|(i, cell)| search_cell(spec, boundary, i, cell, design, evaluate)).collect()
}
