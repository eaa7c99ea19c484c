//! The heatmap files of a full design, from the grids that [`super::design_cells`] counted, with the boundary
//! drawn on them.

use super::design_cells::{CellCount, DesignCells};
use crate::boundary::{Bracket, CellBoundary};
use crate::spec::{Axis, Design, Spec};
use crate::MatrixError;
use agv_report::heatmap::{self, Cell, Grid, HeatmapAxis};
use std::path::Path;

/// The heatmap metric's index in `Metrics::names()`.
fn heatmap_metric(spec: &Spec) -> Option<usize> {
    agv_sim::Metrics::names().iter().position(|n| *n == spec.heatmap_metric)
}

/// Draws one heatmap PNG per pair of axes into `dir`, for a full design; returns the file names.
pub(super) fn write(
    dir: &Path,
    spec: &Spec,
    design_cells: &DesignCells,
    boundary: &[CellBoundary],
) -> Result<Vec<String>, MatrixError> {
    let mut files = Vec::new();
    if spec.design != Design::Full {
        return Ok(files);
    }
    let metric = heatmap_metric(spec);
    for grid in design_cells.grids() {
        let (a, b) = (grid.x, grid.y);
        let worst = |c: &CellCount| metric.map(|m| c.worst[m]).filter(|v| !v.is_nan());
        let cell = |c: &CellCount| Cell { worst: worst(c), passed: c.passed, cases: c.cases };
        let cells = grid.cells.iter().map(|column| column.iter().map(cell).collect()).collect();
        let (x, y) = (&spec.axes[a], &spec.axes[b]);
        let name = format!("heatmap_{}__{}.png", file_stem(&x.name()), file_stem(&y.name()));
        let (x_axis, y_axis) = (labelled(x), labelled(y));
        let grid = Grid { x: &x_axis, y: &y_axis, cells, boundary: boundary_line(spec, x, y, boundary) };
        heatmap::draw(&dir.join(&name), &grid, &spec.heatmap_metric).map_err(MatrixError::io(&name))?;
        files.push(name);
    }
    Ok(files)
}

/// For report.html, the boundary on every pair of axes (as the heatmaps pair them) that it can be drawn on:
/// `{x, y, points}`, the axes by index and the points in their level coordinates.
pub(super) fn boundary_lines(spec: &Spec, boundary: &[CellBoundary]) -> Vec<serde_json::Value> {
    let mut lines = Vec::new();
    for (a, b) in super::tally::axis_pairs(spec) {
        let points = boundary_line(spec, &spec.axes[a], &spec.axes[b], boundary);
        if !points.is_empty() {
            lines.push(serde_json::json!({ "x": a, "y": b, "points": points }));
        }
    }
    lines
}

fn file_stem(name: &str) -> String {
    let last = name.split('+').next().unwrap_or(name);
    last.rsplit('.').next().unwrap_or(last).to_string()
}

/// The boundary in the map's level coordinates when the searched key is on one of its axes: for each level of
/// the other axis, the largest passing value over the cells of that level (the most demanding).
fn boundary_line(spec: &Spec, x: &Axis, y: &Axis, boundary: &[CellBoundary]) -> Vec<(f64, f64)> {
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
        if let Some(coordinate) = passing.reduce(f64::max).and_then(|v| level_coordinate(searched, v)) {
            points.push(if swap { (i as f64, coordinate) } else { (coordinate, i as f64) });
        }
    }
    points
}

/// An axis as the heatmap shows it: its name and its levels' labels.
fn labelled(axis: &Axis) -> HeatmapAxis {
    let label = |level: &Vec<toml::Value>| level.iter().map(crate::keys::display).collect::<Vec<_>>().join(", ");
    HeatmapAxis { name: axis.name(), levels: axis.levels.iter().map(label).collect() }
}

/// Where `value` falls in level coordinates of a numeric single-key axis (piecewise linear between levels).
fn level_coordinate(axis: &Axis, value: f64) -> Option<f64> {
    let numbers: Vec<f64> = axis.levels.iter().map(|l| crate::keys::number(&l[0])).collect::<Option<_>>()?;
    let ascending = numbers.windows(2).all(|w| w[0] < w[1]);
    if !ascending || numbers.is_empty() {
        return None;
    }
    if value <= numbers[0] {
        return Some(-0.5_f64.max((value - numbers[0]) / (numbers.get(1).map_or(1.0, |n| n - numbers[0])).max(1e-300)));
    }
    for (i, w) in numbers.windows(2).enumerate() {
        if value <= w[1] {
            return Some(i as f64 + (value - w[0]) / (w[1] - w[0]));
        }
    }
    Some(numbers.len() as f64 - 0.5)
}
