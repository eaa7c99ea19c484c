//! The plot of `agv calibrate`: UMBmark's return errors before and after the correction.

use crate::umbmark::Benchmark;
use agv_report::chart::{PlotError, ESTIMATE, REFERENCE, SECOND, TRUTH};
use agv_report::font::register_font;
use plotters::prelude::*;
use std::path::Path;

/// Draws the UMBmark return errors (mm) of both directions, before and after the correction, into `file`.
pub fn umbmark(file: &Path, before: &Benchmark, after: &Benchmark) -> Result<(), PlotError> {
    register_font();
    let root = BitMapBackend::new(file, (800, 800)).into_drawing_area();
    root.fill(&WHITE)?;
    let clouds = [
        ("cw, before", &before.cw, TRUTH),
        ("ccw, before", &before.ccw, ESTIMATE),
        ("cw, after", &after.cw, SECOND),
        ("ccw, after", &after.ccw, REFERENCE),
    ];
    let extent = clouds
        .iter()
        .flat_map(|(_, c, _)| c.errors.iter())
        .fold(1.0f64, |m, e| m.max(1e3 * e.0.abs()).max(1e3 * e.1.abs()))
        * 1.15;
    let mut chart = ChartBuilder::on(&root)
        .caption("UMBmark return errors: true minus odometry end position", ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(-extent..extent, -extent..extent)?;
    chart.configure_mesh().x_desc("x error (mm)").y_desc("y error (mm)").draw()?;
    for (label, cloud, color) in clouds {
        let points: Vec<(f64, f64)> = cloud.errors.iter().map(|e| (1e3 * e.0, 1e3 * e.1)).collect();
        chart
            .draw_series(points.into_iter().map(|p| Circle::new(p, 5, color.filled())))?
            .label(label)
            .legend(move |(x, y)| Circle::new((x + 10, y), 5, color.filled()));
    }
    chart.configure_series_labels().background_style(WHITE.mix(0.85)).border_style(BLACK).draw()?;
    root.present()
}
