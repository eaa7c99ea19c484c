//! The report room: what every command shows a user, in one place. The one-file HTML page and its assets
//! (the matrix's, the tuner's and calibration's report.html), the PNG plots (line charts, the heatmap, a search's
//! convergence) and the embedded font they share. It draws what it is given; the
//! matrix, the tuner, calibration and `agv simulate` decide what to show.

pub mod chart;
pub mod convergence;
pub mod font;
pub mod heatmap;
pub mod page;
pub mod run_plots;
