//! The floor's markers in a scenario: the map (a list, or a grid along the route) and the survey's error that
//! separates where the map says they are from where they truly lie.
//!
//! The controller's EKF gets the map; the physics plant's reader sees the true markers, each moved from its map
//! pose by the survey's error, drawn from the reader's seed (so replicates draw other surveys).

use agv_controller::trajectory::Trajectory;
use agv_core::marker::Marker;
use agv_core::param::{within, ParamError, MAX_COORDINATE, MAX_HEADING};
use serde::{Deserialize, Serialize};

/// Fewest metres between markers of a grid.
pub const MIN_SPACING: f64 = 0.05;

/// Most markers a map may hold.
pub const MAX_MARKERS: usize = 100_000;

/// `[marker_grid]`: markers on the route's centre line every `spacing` metres of one lap, heading along it, ids
/// 1, 2, ... in the order the robot meets them.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MarkerGrid {
    /// Arc length (m) between neighbouring markers.
    pub spacing: f64,
    /// Arc length (m) of the first marker from the lap's start; `None`: `spacing`.
    #[serde(default)]
    pub first: Option<f64>,
}

/// `[marker_survey]`: how far the true markers lie from the map's poses (1 sigma, white per marker).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MarkerSurvey {
    /// Each position coordinate's error (m). Default 0: the map is exact.
    pub position_error: f64,
    /// The heading's error (rad). Default 0.
    pub angle_error: f64,
}

impl MarkerSurvey {
    /// Checks both errors.
    pub fn validate(&self) -> Result<(), ParamError> {
        within("marker_survey.position_error", self.position_error, 0.0, 1.0)?;
        within("marker_survey.angle_error", self.angle_error, 0.0, 1.0)
    }
}

/// The map of `markers` or of `grid` along one lap of `trajectory` (`laps` laps long). Refuses both at once,
/// a marker out of range and an id used twice.
pub fn map(
    markers: &[Marker],
    grid: Option<&MarkerGrid>,
    trajectory: &Trajectory,
    laps: u32,
) -> Result<Vec<Marker>, ParamError> {
    let map = match grid {
        Some(_) if !markers.is_empty() => {
            return Err(ParamError::new("marker_grid", "give the markers either as a list or as a grid, not both"))
        }
        Some(grid) => along(grid, trajectory, laps)?,
        None => markers.to_vec(),
    };
    check(&map)?;
    Ok(map)
}

/// The grid's markers along the route's first lap.
fn along(grid: &MarkerGrid, trajectory: &Trajectory, laps: u32) -> Result<Vec<Marker>, ParamError> {
    within("marker_grid.spacing", grid.spacing, MIN_SPACING, MAX_COORDINATE)?;
    let first = grid.first.unwrap_or(grid.spacing);
    within("marker_grid.first", first, 0.0, MAX_COORDINATE)?;
    let lap = trajectory.path().length() / f64::from(laps);
    let count = if first < lap { ((lap - first) / grid.spacing).ceil() as usize } else { 0 };
    if count > MAX_MARKERS {
        return Err(ParamError::new(
            "marker_grid.spacing",
            format!("{count} markers over the {lap:.1} m lap: more than {MAX_MARKERS}"),
        ));
    }
    Ok((0..count)
        .map(|k| {
            let point = trajectory.path().at(first + k as f64 * grid.spacing);
            Marker { id: k as u32 + 1, x: point.x, y: point.y, theta: agv_core::angle::wrap_angle(point.heading) }
        })
        .collect())
}

/// Refuses a marker out of range and an id used twice.
fn check(map: &[Marker]) -> Result<(), ParamError> {
    let mut ids: Vec<u32> = Vec::with_capacity(map.len());
    for (i, m) in map.iter().enumerate() {
        within(&format!("markers[{i}].x"), m.x, -MAX_COORDINATE, MAX_COORDINATE)?;
        within(&format!("markers[{i}].y"), m.y, -MAX_COORDINATE, MAX_COORDINATE)?;
        within(&format!("markers[{i}].theta"), m.theta, -MAX_HEADING, MAX_HEADING)?;
        ids.push(m.id);
    }
    ids.sort_unstable();
    if let Some(pair) = ids.windows(2).find(|w| w[0] == w[1]) {
        return Err(ParamError::new("markers", format!("the id {} is on the map twice", pair[0])));
    }
    Ok(())
}
