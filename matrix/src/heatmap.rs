//! Heatmaps of a full-grid matrix: for each pair of axes, the worst value of one metric over the other axes in
//! each cell (log colour scale), the pass/fail contour along the cell edges and the boundary line.

use super::spec::Axis;
use plotters::prelude::*;
use std::path::Path;

/// One heatmap's data: the pair of axes and, per cell (x level, y level), the worst metric value and whether
/// every case in the cell passes.
pub struct Grid<'a> {
    /// Axis along x.
    pub x: &'a Axis,
    /// Axis along y.
    pub y: &'a Axis,
    /// `cells[ix][iy]`: the worst metric value over the cases that ran to the end there (`None`: none did),
    /// and how many of the cell's cases pass, of how many.
    pub cells: Vec<Vec<Cell>>,
    /// The boundary in level coordinates: (x, y) points of the line, if the searched key is on this map.
    pub boundary: Vec<(f64, f64)>,
}

/// One cell of a heatmap.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Cell {
    /// Worst (largest) metric value among the cases that ran to the end.
    pub worst: Option<f64>,
    /// Cases that pass.
    pub passed: usize,
    /// Cases in the cell.
    pub cases: usize,
}

impl Cell {
    fn all_pass(&self) -> bool {
        self.cases > 0 && self.passed == self.cases
    }
}

/// Colour of `t` in [0, 1]: dark blue (good, small) to yellow (large).
fn ramp(t: f64) -> RGBColor {
    const STOPS: [(f64, (u8, u8, u8)); 4] =
        [(0.0, (68, 1, 84)), (0.33, (49, 104, 142)), (0.66, (53, 183, 121)), (1.0, (253, 231, 37))];
    let t = t.clamp(0.0, 1.0);
    let k = STOPS.iter().position(|(s, _)| *s >= t).unwrap_or(3).max(1);
    let ((s0, c0), (s1, c1)) = (STOPS[k - 1], STOPS[k]);
    let f = (t - s0) / (s1 - s0);
    let mix = |a: u8, b: u8| (a as f64 + f * (b as f64 - a as f64)).round() as u8;
    RGBColor(mix(c0.0, c1.0), mix(c0.1, c1.1), mix(c0.2, c1.2))
}

fn level_label(axis: &Axis, i: usize) -> String {
    axis.levels[i].iter().map(super::keys::display).collect::<Vec<_>>().join(", ")
}

/// Draws `grid` coloured by `metric` into `file`.
pub fn draw(file: &Path, grid: &Grid, metric: &str) -> Result<(), String> {
    crate::font::register_font();
    let err = |e: &dyn std::fmt::Display| e.to_string();
    let (nx, ny) = (grid.x.levels.len(), grid.y.levels.len());
    let values: Vec<f64> = grid.cells.iter().flatten().filter_map(|c| c.worst).map(|v| v.max(1e-12)).collect();
    let (lo, hi) =
        values.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v.log10()), b.max(v.log10())));
    let span = if hi > lo { hi - lo } else { 1.0 };
    let root = BitMapBackend::new(file, (900, 720)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let title = format!("{metric}: worst over the other axes (log colour), cases passing; black: all-pass edge");
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 16))
        .margin(14)
        .x_label_area_size(50)
        .y_label_area_size(110)
        .build_cartesian_2d(-0.5..nx as f64 - 0.5, -0.5..ny as f64 - 0.5)
        .map_err(|e| err(&e))?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_labels(nx)
        .y_labels(ny)
        .x_label_formatter(&|v| {
            if (v - v.round()).abs() < 1e-6 && (0..nx as i64).contains(&(v.round() as i64)) {
                level_label(grid.x, v.round() as usize)
            } else {
                String::new()
            }
        })
        .y_label_formatter(&|v| {
            if (v - v.round()).abs() < 1e-6 && (0..ny as i64).contains(&(v.round() as i64)) {
                level_label(grid.y, v.round() as usize)
            } else {
                String::new()
            }
        })
        .x_desc(grid.x.name())
        .y_desc(grid.y.name())
        .label_style(("sans-serif", 13))
        .draw()
        .map_err(|e| err(&e))?;
    for (ix, column) in grid.cells.iter().enumerate() {
        for (iy, cell) in column.iter().enumerate() {
            let (x, y) = (ix as f64, iy as f64);
            let shade = cell.worst.map(|v| (v.max(1e-12).log10() - lo) / span);
            let (fill, text) = match (shade, cell.worst) {
                (Some(t), Some(v)) => (ramp(t), format!("{v:.4}")),
                _ => (RGBColor(200, 200, 200), "no run".to_string()),
            };
            chart
                .draw_series(std::iter::once(Rectangle::new([(x - 0.5, y - 0.5), (x + 0.5, y + 0.5)], fill.filled())))
                .map_err(|e| err(&e))?;
            let ink = if shade.is_some_and(|t| t > 0.6) { BLACK } else { WHITE };
            let font = ("sans-serif", 14).into_font().color(&ink);
            let lines = [(text, 0.12), (format!("{}/{} pass", cell.passed, cell.cases), -0.08)];
            for (line, dy) in lines {
                chart
                    .draw_series(std::iter::once(Text::new(line, (x - 0.3, y + dy), font.clone())))
                    .map_err(|e| err(&e))?;
            }
        }
    }
    let passes = |ix: usize, iy: usize| grid.cells[ix][iy].all_pass();
    let mut edges = Vec::new();
    for ix in 0..nx {
        for iy in 0..ny {
            if ix + 1 < nx && passes(ix, iy) != passes(ix + 1, iy) {
                edges.push(vec![(ix as f64 + 0.5, iy as f64 - 0.5), (ix as f64 + 0.5, iy as f64 + 0.5)]);
            }
            if iy + 1 < ny && passes(ix, iy) != passes(ix, iy + 1) {
                edges.push(vec![(ix as f64 - 0.5, iy as f64 + 0.5), (ix as f64 + 0.5, iy as f64 + 0.5)]);
            }
        }
    }
    for edge in edges {
        chart.draw_series(std::iter::once(PathElement::new(edge, BLACK.stroke_width(4)))).map_err(|e| err(&e))?;
    }
    if !grid.boundary.is_empty() {
        // Markers at each level where a boundary was found, joined only between neighbouring levels.
        for pair in grid.boundary.windows(2) {
            let step = (pair[1].0 - pair[0].0).abs().max((pair[1].1 - pair[0].1).abs());
            let neighbours =
                (pair[1].0.round() - pair[0].0.round()).abs() + (pair[1].1.round() - pair[0].1.round()).abs();
            if step > 0.0 && neighbours <= 2.0 {
                chart
                    .draw_series(std::iter::once(PathElement::new(pair.to_vec(), RED.stroke_width(3))))
                    .map_err(|e| err(&e))?;
            }
        }
        chart
            .draw_series(grid.boundary.iter().map(|&p| Circle::new(p, 6, RED.filled())))
            .map_err(|e| err(&e))?
            .label("boundary (bisection, most demanding cell)")
            .legend(|(x, y)| Circle::new((x + 10, y), 6, RED.filled()));
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 13))
            .draw()
            .map_err(|e| err(&e))?;
    }
    root.present().map_err(|e| err(&e))
}

/// Where `value` falls in level coordinates of a numeric single-key axis (piecewise linear between levels).
pub fn level_coordinate(axis: &Axis, value: f64) -> Option<f64> {
    let numbers: Vec<f64> = axis.levels.iter().map(|l| super::keys::number(&l[0])).collect::<Option<_>>()?;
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
