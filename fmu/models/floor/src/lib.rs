//! The floor's markers and beacons as parameters of an FMU, where no list can be given (FMI 2 has no arrays):
//! a rectangular grid of floor codes (the DataMatrix or QR grid a downward camera reads) and up to
//! [`MAX_BEACONS`] ultrasonic beacons in numbered slots. AgvController takes them as its map, AgvPlant as what
//! lies on the floor; [`floor_rows!`] writes their rows once for both tables.

use agv_core::marker::{Beacon, Marker, MAX_BEACONS};
use agv_core::param::{within, ParamError, MAX_COORDINATE};

/// Most markers a grid may hold.
pub const MAX_GRID_MARKERS: u32 = 100_000;

/// A rectangular grid of markers, all heading along +x: `columns` along x and `rows` along y, `spacing` apart,
/// the first at (`x`, `y`). Ids count row by row from 1: the marker of column c and row r (from 0) is
/// 1 + r columns + c.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FloorGrid {
    /// Distance between neighbouring markers (m); 0: no markers. Default 0.
    pub spacing: f64,
    /// Markers along x. Default 1.
    pub columns: u32,
    /// Markers along y. Default 1.
    pub rows: u32,
    /// x of the first marker (m). Default 0.
    pub x: f64,
    /// y of the first marker (m). Default 0.
    pub y: f64,
}

impl Default for FloorGrid {
    fn default() -> Self {
        FloorGrid { spacing: 0.0, columns: 1, rows: 1, x: 0.0, y: 0.0 }
    }
}

impl FloorGrid {
    /// Refuses a negative or non-finite spacing, a grid of more than [`MAX_GRID_MARKERS`] markers and one that
    /// reaches beyond the floor's coordinates.
    pub fn validate(&self) -> Result<(), ParamError> {
        within("grid.spacing", self.spacing, 0.0, MAX_COORDINATE)?;
        within("grid.x", self.x, -MAX_COORDINATE, MAX_COORDINATE)?;
        within("grid.y", self.y, -MAX_COORDINATE, MAX_COORDINATE)?;
        let count = u64::from(self.columns) * u64::from(self.rows);
        if self.spacing > 0.0 && count > u64::from(MAX_GRID_MARKERS) {
            return Err(ParamError::new(
                "grid.columns",
                format!("{} x {} markers: more than {MAX_GRID_MARKERS}", self.columns, self.rows),
            ));
        }
        let far = self.spacing * f64::from(self.columns.max(self.rows).saturating_sub(1));
        if self.x.abs().max(self.y.abs()) + far > MAX_COORDINATE {
            return Err(ParamError::new("grid.spacing", format!("the grid reaches beyond {MAX_COORDINATE} m")));
        }
        Ok(())
    }

    /// The grid's markers, row by row; none when the spacing is 0.
    pub fn markers(&self) -> Vec<Marker> {
        if self.spacing == 0.0 {
            return Vec::new();
        }
        (0..self.rows)
            .flat_map(|r| (0..self.columns).map(move |c| (r, c)))
            .map(|(r, c)| Marker {
                id: 1 + r * self.columns + c,
                x: self.x + f64::from(c) * self.spacing,
                y: self.y + f64::from(r) * self.spacing,
                theta: 0.0,
            })
            .collect()
    }
}

/// The floor of an FMU: its marker grid and its beacons.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FloorLayout {
    /// The marker grid.
    pub grid: FloorGrid,
    /// How many of the beacon slots hold a beacon: slots 1 to this. Default 0.
    pub beacon_count: u32,
    /// The beacon slots, in the order of the receiver's ranges.
    pub beacons: [Beacon; MAX_BEACONS],
}

impl FloorLayout {
    /// Refuses a grid [`FloorGrid::validate`] refuses, more than [`MAX_BEACONS`] beacons and a beacon out of
    /// range, naming them by their keys under the floor (`grid.spacing`, `beacons[2].height`).
    pub fn validate(&self) -> Result<(), ParamError> {
        self.grid.validate()?;
        if self.beacon_count as usize > MAX_BEACONS {
            return Err(ParamError::new("beacon_count", format!("must be at most {MAX_BEACONS}")));
        }
        agv_core::marker::check_beacons(&self.beacons)
    }

    /// The markers of the grid.
    pub fn markers(&self) -> Vec<Marker> {
        self.grid.markers()
    }

    /// The beacons of slots 1 to [`FloorLayout::beacon_count`].
    pub fn beacons(&self) -> Vec<Beacon> {
        self.beacons[..(self.beacon_count as usize).min(MAX_BEACONS)].to_vec()
    }
}

/// A beacon range as the FMUs carry it: 0 for none (NaN in the plant and the controller), as FMI outputs stay
/// finite.
pub fn range_or_zero(range: f64) -> f64 {
    if range.is_nan() {
        0.0
    } else {
        range
    }
}

/// A beacon range as the FMUs carry it, back: none (NaN) for 0.
pub fn zero_as_none(range: f64) -> f64 {
    if range == 0.0 {
        f64::NAN
    } else {
        range
    }
}

/// A Real parameter of beacon slot `$slot` (from 0), field `$field`, in a table whose parameters have a
/// `floor: FloorLayout`.
#[doc(hidden)]
#[macro_export]
macro_rules! beacon_parameter {
    ($name:literal, $slot:literal, $field:ident, $description:literal) => {
        ::agv_fmi::row::Row::parameter(
            $name,
            ::agv_fmi::variable::VarType::Real,
            "m",
            $description,
            concat!("floor.beacons[", $slot, "].", stringify!($field)),
            &|p| ::agv_fmi::variable::Value::Real(p.floor.beacons[$slot].$field),
            &|p, v| {
                p.floor.beacons[$slot].$field = v.real();
                Ok(())
            },
        )
    };
}

/// Rows in the floor's part of a table: the grid's five, the beacon count and the eight slots' three each.
pub const FLOOR_ROW_COUNT: usize = 6 + 3 * MAX_BEACONS;

/// The floor's rows for a table whose parameters have a field `floor: FloorLayout`: an array of
/// [`FLOOR_ROW_COUNT`] rows, for a `static`.
#[macro_export]
macro_rules! floor_rows {
    () => {
        [
            ::agv_fmi::real_parameter!(
                "markerGridSpacing",
                floor.grid.spacing,
                "m",
                "Floor markers: a rectangular grid of codes heading along +x, this far apart (0: no markers); ids \
                count row by row from 1 (column c, row r from 0: 1 + r markerGridColumns + c)"
            ),
            ::agv_fmi::count_parameter!("markerGridColumns", floor.grid.columns, u32, ">= 0", "Floor markers along x"),
            ::agv_fmi::count_parameter!("markerGridRows", floor.grid.rows, u32, ">= 0", "Floor markers along y"),
            ::agv_fmi::real_parameter!("markerGridX", floor.grid.x, "m", "x of the grid's first marker (id 1)"),
            ::agv_fmi::real_parameter!("markerGridY", floor.grid.y, "m", "y of the grid's first marker (id 1)"),
            ::agv_fmi::count_parameter!(
                "beaconCount",
                floor.beacon_count,
                u32,
                ">= 0",
                "Ultrasonic beacons: slots 1 to this (at most 8) hold one, in the order of the receiver's ranges"
            ),
            $crate::beacon_parameter!("beacon1X", 0, x, "x of beacon 1 (m)"),
            $crate::beacon_parameter!("beacon1Y", 0, y, "y of beacon 1 (m)"),
            $crate::beacon_parameter!("beacon1Height", 0, height, "Height of beacon 1 above the receiver (m)"),
            $crate::beacon_parameter!("beacon2X", 1, x, "x of beacon 2 (m)"),
            $crate::beacon_parameter!("beacon2Y", 1, y, "y of beacon 2 (m)"),
            $crate::beacon_parameter!("beacon2Height", 1, height, "Height of beacon 2 above the receiver (m)"),
            $crate::beacon_parameter!("beacon3X", 2, x, "x of beacon 3 (m)"),
            $crate::beacon_parameter!("beacon3Y", 2, y, "y of beacon 3 (m)"),
            $crate::beacon_parameter!("beacon3Height", 2, height, "Height of beacon 3 above the receiver (m)"),
            $crate::beacon_parameter!("beacon4X", 3, x, "x of beacon 4 (m)"),
            $crate::beacon_parameter!("beacon4Y", 3, y, "y of beacon 4 (m)"),
            $crate::beacon_parameter!("beacon4Height", 3, height, "Height of beacon 4 above the receiver (m)"),
            $crate::beacon_parameter!("beacon5X", 4, x, "x of beacon 5 (m)"),
            $crate::beacon_parameter!("beacon5Y", 4, y, "y of beacon 5 (m)"),
            $crate::beacon_parameter!("beacon5Height", 4, height, "Height of beacon 5 above the receiver (m)"),
            $crate::beacon_parameter!("beacon6X", 5, x, "x of beacon 6 (m)"),
            $crate::beacon_parameter!("beacon6Y", 5, y, "y of beacon 6 (m)"),
            $crate::beacon_parameter!("beacon6Height", 5, height, "Height of beacon 6 above the receiver (m)"),
            $crate::beacon_parameter!("beacon7X", 6, x, "x of beacon 7 (m)"),
            $crate::beacon_parameter!("beacon7Y", 6, y, "y of beacon 7 (m)"),
            $crate::beacon_parameter!("beacon7Height", 6, height, "Height of beacon 7 above the receiver (m)"),
            $crate::beacon_parameter!("beacon8X", 7, x, "x of beacon 8 (m)"),
            $crate::beacon_parameter!("beacon8Y", 7, y, "y of beacon 8 (m)"),
            $crate::beacon_parameter!("beacon8Height", 7, height, "Height of beacon 8 above the receiver (m)"),
        ]
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_grid_counts_its_ids_row_by_row() {
        let grid = FloorGrid { spacing: 0.5, columns: 3, rows: 2, x: 1.0, y: -1.0 };
        let markers = grid.markers();
        assert_eq!(markers.len(), 6);
        assert_eq!(markers[4], Marker { id: 5, x: 1.5, y: -0.5, theta: 0.0 });
        assert!(FloorGrid::default().markers().is_empty());
    }

    #[test]
    fn bad_grids_and_beacons_are_refused_by_key() {
        let refused = |floor: FloorLayout| floor.validate().err().map(|e| e.name);
        let grid = |spacing, columns| FloorLayout {
            grid: FloorGrid { spacing, columns, ..Default::default() },
            ..Default::default()
        };
        assert_eq!(refused(grid(-0.1, 1)), Some("grid.spacing".into()));
        assert_eq!(refused(grid(f64::NAN, 1)), Some("grid.spacing".into()));
        assert_eq!(refused(grid(1.0, u32::MAX)), Some("grid.columns".into()));
        assert_eq!(refused(grid(0.0, u32::MAX)), None, "no markers: the counts do not matter");
        assert_eq!(refused(FloorLayout { beacon_count: 9, ..Default::default() }), Some("beacon_count".into()));
        let mut far = FloorLayout::default();
        far.beacons[2].height = 1e9;
        assert_eq!(refused(far), Some("beacons[2].height".into()));
        assert_eq!(FloorLayout { beacon_count: 3, ..far }.beacons().len(), 3);
    }
}
