//! A heatmap over a pair of axes: per cell the worst value of one metric (log colour scale) and how many cases
//! pass, the pass/fail contour along the cell edges, and a boundary line. It draws what it is given: the
//! matrix fills the cells (agv-matrix's report/heatmaps.rs).

use crate::chart::PlotError;
use plotters::prelude::*;
use std::path::Path;

/// One axis of a heatmap: its name and its levels' labels, in level order.
pub struct HeatmapAxis {
    /// The axis's name, for the axis title.
    pub name: String,
    /// Each level's label.
    pub levels: Vec<String>,
}

/// One heatmap's data: the pair of axes and, per cell (x level, y level), the worst metric value and whether
/// every case in the cell passes.
pub struct Grid<'a> {
    /// Axis along x.
    pub x: &'a HeatmapAxis,
    /// Axis along y.
    pub y: &'a HeatmapAxis,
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

/// Draws `grid` coloured by `metric` into `file`.
pub fn draw(file: &Path, grid: &Grid, metric: &str) -> Result<(), PlotError> {
    crate::font::register_font();
    let (nx, ny) = (grid.x.levels.len(), grid.y.levels.len());
    let values: Vec<f64> = grid.cells.iter().flatten().filter_map(|c| c.worst).map(|v| v.max(1e-12)).collect();
    let (lo, hi) =
        values.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v.log10()), b.max(v.log10())));
    let span = if hi > lo { hi - lo } else { 1.0 };
    let root = BitMapBackend::new(file, (900, 720)).into_drawing_area();
    root.fill(&WHITE)?;
    let title = format!("{metric}: worst over the other axes (log colour), cases passing; black: all-pass edge");
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 16))
        .margin(14)
        .x_label_area_size(50)
        .y_label_area_size(110)
        .build_cartesian_2d(-0.5..nx as f64 - 0.5, -0.5..ny as f64 - 0.5)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_labels(nx)
        .y_labels(ny)
        .x_label_formatter(&|v| {
            if (v - v.round()).abs() < 1e-6 && (0..nx as i64).contains(&(v.round() as i64)) {
                grid.x.levels[v.round() as usize].clone()
            } else {
                String::new()
            }
        })
        .y_label_formatter(&|v| {
            if (v - v.round()).abs() < 1e-6 && (0..ny as i64).contains(&(v.round() as i64)) {
                grid.y.levels[v.round() as usize].clone()
            } else {
                String::new()
            }
        })
        .x_desc(&grid.x.name)
        .y_desc(&grid.y.name)
        .label_style(("sans-serif", 13))
        .draw()?;
    for (ix, column) in grid.cells.iter().enumerate() {
        for (iy, cell) in column.iter().enumerate() {
            let (x, y) = (ix as f64, iy as f64);
            let shade = cell.worst.map(|v| (v.max(1e-12).log10() - lo) / span);
            let (fill, text) = match (shade, cell.worst) {
                (Some(t), Some(v)) => (ramp(t), format!("{v:.4}")),
                _ => (RGBColor(200, 200, 200), "no run".to_string()),
            };
            chart.draw_series(std::iter::once(Rectangle::new(
                [(x - 0.5, y - 0.5), (x + 0.5, y + 0.5)],
                fill.filled(),
            )))?;
            let ink = if shade.is_some_and(|t| t > 0.6) { BLACK } else { WHITE };
            let font = ("sans-serif", 14).into_font().color(&ink);
            let lines = [(text, 0.12), (format!("{}/{} pass", cell.passed, cell.cases), -0.08)];
            for (line, dy) in lines {
                chart.draw_series(std::iter::once(Text::new(line, (x - 0.3, y + dy), font.clone())))?;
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
        chart.draw_series(std::iter::once(PathElement::new(edge, BLACK.stroke_width(4))))?;
    }
    if !grid.boundary.is_empty() {
        // Markers at each level where a boundary was found, joined only between neighbouring levels.
        for pair in grid.boundary.windows(2) {
            let step = (pair[1].0 - pair[0].0).abs().max((pair[1].1 - pair[0].1).abs());
            let neighbours =
                (pair[1].0.round() - pair[0].0.round()).abs() + (pair[1].1.round() - pair[0].1.round()).abs();
            if step > 0.0 && neighbours <= 2.0 {
                chart.draw_series(std::iter::once(PathElement::new(pair.to_vec(), RED.stroke_width(3))))?;
            }
        }
        chart
            .draw_series(grid.boundary.iter().map(|&p| Circle::new(p, 6, RED.filled())))?
            .label("boundary (bisection, most demanding cell)")
            .legend(|(x, y)| Circle::new((x + 10, y), 6, RED.filled()));
        crate::chart::legend(&mut chart)?;
    }
    root.present()
}
