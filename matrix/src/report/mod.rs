//! The files of a finished matrix, from the plan and the ledger only: cases.csv, summary.json, report.md, the heatmaps,
//! report.html and the scenario files of failing and boundary cases. Nothing here depends on the order in which cases
//! finished, on the number of jobs or on wall time, so the files are byte-identical from run to run.
//!
//! The cases stream through once, in id order: each row is written as it comes and only counts, the few
//! worst cases and the heatmap cells stay in memory, so a report of ten million cases fits as one of a hundred.

mod cells;
mod design_cells;
mod explorer;
mod heatmaps;
mod markdown;
mod summary;
mod tally;
mod write;

pub use explorer::PAGE_ROWS;
pub use write::{scenario_text, write};
