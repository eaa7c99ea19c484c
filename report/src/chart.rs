//! The line charts of every PNG plot: panels of labelled series, drawn one above the other with the embedded
//! font, so that a plot renders the same on any machine.

use crate::font::register_font;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use std::path::Path;

/// Why a plot could not be drawn or written: plotters' error for its bitmap backend (the file, the drawing).
pub type PlotError = DrawingAreaErrorKind<<BitMapBackend<'static> as DrawingBackend>::ErrorType>;

/// One line of a plot: legend, colour, points.
pub struct Series {
    /// The legend's text; empty keeps the line out of the legend (the second line of a band).
    pub label: &'static str,
    /// The line's colour.
    pub color: RGBColor,
    /// The points, in drawing order.
    pub points: Vec<(f64, f64)>,
}

/// One panel: title, axis labels and its lines.
pub struct Panel {
    /// The panel's title.
    pub title: &'static str,
    /// The x axis's label, with its unit.
    pub x_label: &'static str,
    /// The y axis's label, with its unit.
    pub y_label: &'static str,
    /// Its lines.
    pub series: Vec<Series>,
}

/// Grey: the reference, a given value, a band.
pub const REFERENCE: RGBColor = RGBColor(120, 120, 120);
/// Blue: the truth, the first of several.
pub const TRUTH: RGBColor = RGBColor(31, 119, 180);
/// Red: the estimate, the second of several.
pub const ESTIMATE: RGBColor = RGBColor(214, 39, 40);
/// Green: a third line.
pub const SECOND: RGBColor = RGBColor(44, 160, 44);
/// Purple: a fourth line.
pub const FOURTH: RGBColor = RGBColor(148, 103, 189);

/// Range of all points of a panel, padded so that flat lines still show.
fn bounds(series: &[Series], equal_aspect: bool) -> ((f64, f64), (f64, f64)) {
    let mut x = (f64::INFINITY, f64::NEG_INFINITY);
    let mut y = (f64::INFINITY, f64::NEG_INFINITY);
    for (px, py) in series.iter().flat_map(|s| s.points.iter()) {
        x = (x.0.min(*px), x.1.max(*px));
        y = (y.0.min(*py), y.1.max(*py));
    }
    if equal_aspect {
        let half = 0.5 * (x.1 - x.0).max(y.1 - y.0);
        let (cx, cy) = (0.5 * (x.0 + x.1), 0.5 * (y.0 + y.1));
        x = (cx - half, cx + half);
        y = (cy - half, cy + half);
    }
    let pad = |(lo, hi): (f64, f64)| {
        let span = (hi - lo).max(1e-9 * hi.abs().max(1.0)).max(1e-12);
        (lo - 0.05 * span, hi + 0.05 * span)
    };
    (pad(x), pad(y))
}

/// Draws `panels` one above the other into the PNG `file` of `size` pixels; `equal_aspect` gives x and y the
/// same scale (a path).
pub fn draw(file: &Path, size: (u32, u32), panels: &[Panel], equal_aspect: bool) -> Result<(), PlotError> {
    register_font();
    let root = BitMapBackend::new(file, size).into_drawing_area();
    root.fill(&WHITE)?;
    let areas = root.split_evenly((panels.len(), 1));
    for (panel, area) in panels.iter().zip(areas.iter()) {
        let ((x0, x1), (y0, y1)) = bounds(&panel.series, equal_aspect);
        let mut chart = ChartBuilder::on(area)
            .caption(panel.title, ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, y0..y1)?;
        chart.configure_mesh().x_desc(panel.x_label).y_desc(panel.y_label).label_style(("sans-serif", 13)).draw()?;
        for s in &panel.series {
            let color = s.color;
            let drawn = chart.draw_series(LineSeries::new(s.points.iter().copied(), color.stroke_width(2)))?;
            // A series without a label (the second line of a band) stays out of the legend.
            if !s.label.is_empty() {
                drawn
                    .label(s.label)
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2)));
            }
        }
        legend(&mut chart)?;
    }
    root.present()
}

/// Draws the legend of `chart`'s labelled series, as every plot here shows it.
pub fn legend<'a>(
    chart: &mut ChartContext<'a, BitMapBackend<'a>, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
) -> Result<(), PlotError> {
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 13))
        .draw()
}
