//! The heatmaps' tally, kept once: per cell of the design (its level of every axis, replicates together), the
//! cases, how many pass, how many did not run to the end, the first ids and each metric's worst value. The
//! heatmap PNGs and report.html's `heatmaps` are its sums over the other axes; the page sums the cells of the
//! slice it shows, and its test compares the two.

use super::write::Line;
use serde::Serialize;
use std::collections::BTreeMap;

/// Ids a cell keeps for the page's tooltip; the rest are counted.
pub const CELL_IDS: usize = 8;

/// One cell's counts, or a sum of cells.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct CellCount {
    /// Cases in the cell.
    pub cases: usize,
    /// Cases that pass every criterion.
    pub passed: usize,
    /// Cases that did not run to the end (refused, diverged or stopped).
    pub unfinished: usize,
    /// The first [`CELL_IDS`] case ids, in the report's order.
    pub ids: Vec<String>,
    /// Per metric (in `Metrics::names()` order), its largest value over the cases that ran to the end and have
    /// it (not NaN); `None` when none does. The page gets six significant digits (as its trajectories): its
    /// sums of cells are then the rounded sums, since rounding keeps the order.
    #[serde(serialize_with = "six_digits")]
    pub worst: Vec<Option<f64>>,
}

impl CellCount {
    fn new(metrics: usize) -> Self {
        CellCount { worst: vec![None; metrics], ..CellCount::default() }
    }

    /// Adds one case.
    fn add_line(&mut self, line: &Line) {
        self.cases += 1;
        self.passed += usize::from(line.failed.is_empty());
        self.unfinished += usize::from(line.record.status.as_str() != "ok");
        if self.ids.len() < CELL_IDS {
            self.ids.push(line.case.id.clone());
        }
        for (worst, &value) in self.worst.iter_mut().zip(line.metrics.iter().flatten()) {
            raise(worst, Some(value));
        }
    }

    /// Adds another cell's counts.
    fn add(&mut self, other: &CellCount) {
        self.cases += other.cases;
        self.passed += other.passed;
        self.unfinished += other.unfinished;
        let room = CELL_IDS.saturating_sub(self.ids.len());
        self.ids.extend(other.ids.iter().take(room).cloned());
        for (worst, &value) in self.worst.iter_mut().zip(&other.worst) {
            raise(worst, value);
        }
    }
}

fn six_digits<S: serde::Serializer>(worst: &[Option<f64>], serializer: S) -> Result<S::Ok, S::Error> {
    use serde::ser::SerializeSeq;
    let mut seq = serializer.serialize_seq(Some(worst.len()))?;
    for value in worst {
        seq.serialize_element(&value.map(super::explorer::six_digits))?;
    }
    seq.end()
}

/// `worst` raised to `value` when that is a number and larger.
fn raise(worst: &mut Option<f64>, value: Option<f64>) {
    if let Some(v) = value.filter(|v| !v.is_nan()) {
        *worst = Some(worst.map_or(v, |w| w.max(v)));
    }
}

/// A cell of the design: its level of each axis (`None` where a case's value is none of the axis's levels).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DesignCell {
    /// The level index of each axis, in the spec's axis order.
    pub levels: Vec<Option<usize>>,
    /// Its cases' counts.
    #[serde(flatten)]
    pub count: CellCount,
}

/// The cells of the design, gathered as its cases stream past.
pub(super) struct DesignCells {
    metrics: usize,
    cells: BTreeMap<Vec<Option<usize>>, CellCount>,
}

impl DesignCells {
    /// No cell yet; `metrics` values a case.
    pub fn new(metrics: usize) -> Self {
        DesignCells { metrics, cells: BTreeMap::new() }
    }

    /// Counts one design case at its `levels`.
    pub fn add(&mut self, levels: Vec<Option<usize>>, line: &Line) {
        self.cells.entry(levels).or_insert_with(|| CellCount::new(self.metrics)).add_line(line);
    }

    /// The cells, in the order of their levels.
    pub fn cells(&self) -> Vec<DesignCell> {
        self.cells.iter().map(|(levels, count)| DesignCell { levels: levels.clone(), count: count.clone() }).collect()
    }

    /// The heatmap of axes `a` (x) and `b` (y): `grid[ix][iy]`, the sum of the cells at levels ix of a and iy of
    /// b, over every level of the other axes.
    pub fn grid(&self, (a, b): (usize, usize), (nx, ny): (usize, usize)) -> Vec<Vec<CellCount>> {
        let mut grid = vec![vec![CellCount::new(self.metrics); ny]; nx];
        for (levels, count) in &self.cells {
            if let (Some(ix), Some(iy)) = (levels[a], levels[b]) {
                grid[ix][iy].add(count);
            }
        }
        grid
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn count(cases: usize, passed: usize, worst: f64) -> CellCount {
        CellCount { cases, passed, unfinished: 0, ids: vec![format!("c{cases}")], worst: vec![Some(worst), None] }
    }

    #[test]
    fn a_grid_sums_the_cells_over_the_other_axes() {
        let mut cells = DesignCells::new(2);
        cells.cells.insert(vec![Some(0), Some(1), Some(0)], count(3, 1, 0.5));
        cells.cells.insert(vec![Some(0), Some(1), Some(1)], count(2, 2, 0.7));
        cells.cells.insert(vec![Some(1), Some(1), Some(1)], count(4, 0, f64::NAN));
        cells.cells.insert(vec![None, Some(0), Some(1)], count(5, 5, 9.0));
        let grid = cells.grid((0, 1), (2, 2));
        assert_eq!((grid[0][1].cases, grid[0][1].passed, grid[0][1].worst.clone()), (5, 3, vec![Some(0.7), None]));
        assert_eq!(grid[0][1].ids, ["c3", "c2"]);
        // A NaN is no value; a case off the axis's levels is in no cell of it.
        assert_eq!((grid[1][1].cases, grid[1][1].worst[0]), (4, None));
        assert_eq!(grid[0][0].cases + grid[1][0].cases, 0);
        // Over axes 1 and 2 the off-level case counts.
        assert_eq!(cells.grid((1, 2), (2, 2))[0][1].cases, 5);
    }
}
