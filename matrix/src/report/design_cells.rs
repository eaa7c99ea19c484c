//! The heatmaps' tally, counted once as the design's cases stream past: per heatmap (each pair of axes with more
//! than one level) its grid of cells, and, while the design has at most a page's worth of them, one cell per
//! design point (its level of every axis, replicates together), which the page sums over the slice it shows.
//! A cell holds the cases, how many pass, how many did not run to the end, the first ids and each metric's worst
//! value. The heatmap PNGs and report.html's `heatmaps` are the grids; the page's test checks that its sums of
//! the design's cells are the grids.
//!
//! Memory: the grids are bounded by the axes' levels; the design's cells by the limit (about 0.6 kB each), so
//! that a report of ten million cases needs no more than one of a hundred thousand.

use super::write::Line;
use crate::ledger::Status;
use serde::Serialize;
use std::collections::BTreeMap;

/// Ids a cell keeps for the page's tooltip; the rest are counted.
pub const CELL_IDS: usize = 8;

/// One case as a cell counts it.
#[derive(Clone, Copy, Debug)]
pub(super) struct Outcome<'a> {
    /// Its id.
    pub id: &'a str,
    /// Whether it passes every criterion.
    pub passed: bool,
    /// Whether it ran to the end (not refused, diverged or stopped).
    pub finished: bool,
    /// Its metrics in `Metrics::names()` order, when its record has them.
    pub metrics: Option<&'a [f64]>,
}

impl<'a> Outcome<'a> {
    /// The outcome of a report line.
    pub fn of(line: &'a Line) -> Self {
        Outcome {
            id: &line.case.id,
            passed: line.failed.is_empty(),
            finished: line.record.status == Status::Ok,
            metrics: line.metrics.as_deref(),
        }
    }
}

/// One cell's counts, or a sum of cells.
#[derive(Clone, Debug, Default, Serialize)]
pub struct CellCount {
    /// Cases in the cell.
    pub cases: usize,
    /// Cases that pass every criterion.
    pub passed: usize,
    /// Cases that did not run to the end (refused, diverged or stopped).
    pub unfinished: usize,
    /// The first [`CELL_IDS`] case ids, in the report's order.
    pub ids: Vec<String>,
    /// Per metric (in `Metrics::names()` order), its largest value over the cases that have it (a record with
    /// metrics, the value not NaN); NaN when none does (8 bytes a metric where an `Option` takes 16: a heatmap
    /// may have tens of thousands of cells). The page gets six significant digits (as its trajectories), and
    /// `null` for NaN: its sums of cells are then the rounded sums, since rounding keeps the order.
    #[serde(serialize_with = "six_digits")]
    pub worst: Box<[f64]>,
}

impl CellCount {
    fn new(metrics: usize) -> Self {
        CellCount { worst: vec![f64::NAN; metrics].into(), ..CellCount::default() }
    }

    /// Adds one case.
    fn add(&mut self, case: Outcome) {
        self.cases += 1;
        self.passed += usize::from(case.passed);
        self.unfinished += usize::from(!case.finished);
        if self.ids.len() < CELL_IDS {
            self.ids.push(case.id.to_owned());
        }
        for (worst, &value) in self.worst.iter_mut().zip(case.metrics.into_iter().flatten()) {
            // f64::max keeps the number of a NaN and a number.
            *worst = worst.max(value);
        }
    }
}

fn six_digits<S: serde::Serializer>(worst: &[f64], serializer: S) -> Result<S::Ok, S::Error> {
    use serde::ser::SerializeSeq;
    let mut seq = serializer.serialize_seq(Some(worst.len()))?;
    for &value in worst {
        seq.serialize_element(&Some(value).filter(|v| !v.is_nan()).map(super::explorer::six_digits))?;
    }
    seq.end()
}

/// A cell of the design as the page gets it: its level of each axis (`None` where a case's value is none of the
/// axis's levels) and its counts.
#[derive(Serialize)]
struct DesignCell<'a> {
    levels: &'a [Option<usize>],
    #[serde(flatten)]
    count: &'a CellCount,
}

/// The design's cells, serialised as they are kept (no copy): `[{levels, cases, passed, ...}, ...]`, or `null`
/// past the limit.
pub(super) struct PageCells<'a>(Option<&'a BTreeMap<Vec<Option<usize>>, CellCount>>);

impl Serialize for PageCells<'_> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        match self.0 {
            Some(cells) => serializer
                .collect_seq(cells.iter().map(|(levels, count)| DesignCell { levels: levels.as_slice(), count })),
            None => serializer.serialize_none(),
        }
    }
}

/// One heatmap's cells: axes `x` and `y` (indices in the spec's axis order), `cells[ix][iy]`.
#[derive(Clone, Debug, Serialize)]
pub struct Grid {
    /// The axis along x.
    pub x: usize,
    /// The axis along y.
    pub y: usize,
    /// `cells[ix][iy]`: the cases at level ix of x and iy of y, over every level of the other axes.
    pub cells: Vec<Vec<CellCount>>,
}

/// The grids and the design's cells, gathered as the cases stream past.
pub(super) struct DesignCells {
    metrics: usize,
    /// Design cells kept at most; past that, none are.
    limit: usize,
    cells: Option<BTreeMap<Vec<Option<usize>>, CellCount>>,
    grids: Vec<Grid>,
}

impl DesignCells {
    /// Nothing counted yet: a grid for each of `pairs` of axes `(x, y)`, axis `i` having `levels(i)` levels;
    /// `metrics` values a case; at most `limit` design cells.
    pub fn new(pairs: &[(usize, usize)], levels: impl Fn(usize) -> usize, metrics: usize, limit: usize) -> Self {
        let grid =
            |&(x, y): &(usize, usize)| Grid { x, y, cells: vec![vec![CellCount::new(metrics); levels(y)]; levels(x)] };
        DesignCells { metrics, limit, cells: Some(BTreeMap::new()), grids: pairs.iter().map(grid).collect() }
    }

    /// Counts one design case at its `levels` (one per axis).
    pub fn add(&mut self, levels: &[Option<usize>], case: Outcome) {
        for grid in &mut self.grids {
            if let (Some(ix), Some(iy)) = (levels[grid.x], levels[grid.y]) {
                grid.cells[ix][iy].add(case);
            }
        }
        if let Some(cells) = &mut self.cells {
            cells.entry(levels.to_vec()).or_insert_with(|| CellCount::new(self.metrics)).add(case);
            if cells.len() > self.limit {
                self.cells = None;
            }
        }
    }

    /// The design's cells for the page.
    pub fn page_cells(&self) -> PageCells<'_> {
        PageCells(self.cells.as_ref())
    }

    /// The heatmaps' grids, in the order of the pairs given.
    pub fn grids(&self) -> &[Grid] {
        &self.grids
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn case(id: &'static str, passed: bool, metrics: Option<&'static [f64]>) -> Outcome<'static> {
        Outcome { id, passed, finished: metrics.is_some(), metrics }
    }

    /// A cell's worst values, `None` for none.
    fn worst(cell: &CellCount) -> Vec<Option<f64>> {
        cell.worst.iter().map(|&v| Some(v).filter(|v| !v.is_nan())).collect()
    }

    /// Three axes of two levels; the grids of axes (0, 1) and (1, 2).
    fn counted(limit: usize) -> DesignCells {
        let mut cells = DesignCells::new(&[(0, 1), (1, 2)], |_| 2, 2, limit);
        cells.add(&[Some(0), Some(1), Some(0)], case("a", true, Some(&[0.5, 1.0])));
        cells.add(&[Some(0), Some(1), Some(0)], case("b", false, Some(&[0.2, f64::NAN])));
        cells.add(&[Some(0), Some(1), Some(1)], case("c", true, Some(&[0.7, 2.0])));
        cells.add(&[Some(1), Some(1), Some(1)], case("d", false, None));
        cells.add(&[None, Some(0), Some(1)], case("e", true, Some(&[9.0, 9.0])));
        cells
    }

    #[test]
    fn a_grid_counts_the_cases_over_the_other_axes() {
        let cells = counted(10);
        let grid = &cells.grids()[0].cells;
        let c = &grid[0][1];
        assert_eq!((c.cases, c.passed, c.unfinished), (3, 2, 0));
        assert_eq!((c.ids.clone(), worst(c)), (vec!["a".into(), "b".into(), "c".into()], vec![Some(0.7), Some(2.0)]));
        // A case that did not finish counts, with no value; a case off an axis's levels is in no cell of it.
        assert_eq!((grid[1][1].cases, grid[1][1].unfinished, worst(&grid[1][1])), (1, 1, vec![None, None]));
        assert_eq!(grid[0][0].cases + grid[1][0].cases, 0);
        // Over axes 1 and 2 the case off axis 0's levels counts.
        assert_eq!(cells.grids()[1].cells[0][1].cases, 1);
    }

    #[test]
    fn the_grids_are_the_sums_of_the_design_cells() {
        let cells = counted(10);
        let design: Vec<_> = cells.cells.as_ref().expect("within the limit").iter().collect();
        assert_eq!(design.len(), 4);
        for grid in cells.grids() {
            for (ix, column) in grid.cells.iter().enumerate() {
                for (iy, cell) in column.iter().enumerate() {
                    let inside = design.iter().filter(|d| d.0[grid.x] == Some(ix) && d.0[grid.y] == Some(iy));
                    let cases: usize = inside.clone().map(|d| d.1.cases).sum();
                    let passed: usize = inside.map(|d| d.1.passed).sum();
                    assert_eq!(
                        (cell.cases, cell.passed),
                        (cases, passed),
                        "grid ({}, {}) cell ({ix}, {iy})",
                        grid.x,
                        grid.y
                    );
                }
            }
        }
    }

    #[test]
    fn past_the_limit_only_the_grids_are_kept() {
        let cells = counted(3);
        assert!(cells.cells.is_none());
        assert_eq!(serde_json::to_string(&cells.page_cells()).unwrap(), "null");
        assert_eq!(cells.grids()[0].cells[0][1].cases, 3);
    }
}
