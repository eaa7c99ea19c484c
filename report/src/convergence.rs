//! The plot of `agv tune`: how the search converged.

use crate::chart::{draw, Panel, PlotError, Series, ESTIMATE, REFERENCE, TRUTH};
use std::path::Path;

/// Draws a search's convergence into `file`: each evaluation's pass rate (of `pass_rates`, fractions, in
/// evaluation order), the best so far, and the given point's `given` (%).
pub fn convergence(file: &Path, pass_rates: &[f64], given: f64) -> Result<(), PlotError> {
    let mut best = f64::NEG_INFINITY;
    let each: Vec<(f64, f64)> = pass_rates.iter().enumerate().map(|(i, p)| ((i + 1) as f64, 100.0 * p)).collect();
    let best_so_far = each
        .iter()
        .map(|&(i, p)| {
            best = best.max(p);
            (i, best)
        })
        .collect();
    let given = vec![(1.0, 100.0 * given), (each.len().max(1) as f64, 100.0 * given)];
    let panel = Panel {
        title: "agv tune: pass rate of each evaluation",
        x_label: "evaluation",
        y_label: "pass rate (%)",
        series: vec![
            Series { label: "given gains", color: REFERENCE, points: given },
            Series { label: "evaluation", color: TRUTH, points: each },
            Series { label: "best so far", color: ESTIMATE, points: best_so_far },
        ],
    };
    draw(file, (900, 500), &[panel], false)
}
