//! Floor markers (QR or DataMatrix codes, or transponders) and ultrasonic beacons, and what their readers
//! report of them.

use crate::param::{within, ParamError, MAX_COORDINATE};
use crate::pose::Pose;
use serde::{Deserialize, Serialize};

/// A marker on the floor: its id and its pose (m, m, rad). The pose is where the map says it is, or where it
/// truly lies (the map's pose with the survey's error).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Marker {
    /// The code it carries.
    pub id: u32,
    /// x position (m).
    pub x: f64,
    /// y position (m).
    pub y: f64,
    /// Heading of the marker's x axis (rad).
    pub theta: f64,
}

impl Marker {
    /// The marker's pose.
    pub fn pose(&self) -> Pose {
        Pose::new(self.x, self.y, self.theta)
    }

    /// Where the reader is in the world when it sees itself at `relative` (m, m, rad) in this marker's frame.
    pub fn reader_pose(&self, relative: &Pose) -> Pose {
        self.pose().compose(relative)
    }

    /// The reader's pose `world` (m, m, rad) in this marker's frame.
    pub fn relative_pose(&self, world: &Pose) -> Pose {
        let local = self.pose().local(world);
        Pose { theta: crate::angle::wrap_angle(local.theta), ..local }
    }
}

/// The marker reader's latest reading, as the plant sends it: each new reading counts one up, so that the
/// controller fuses each once whatever its sample rate.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct MarkerReading {
    /// Readings so far: 0 before the first.
    pub count: u32,
    /// The id read.
    pub id: u32,
    /// The reader's pose in the marker's frame (m, m, rad), with the reader's noise.
    pub relative: Pose,
    /// When the image or the transponder's field was taken (s): the reading reaches the controller the
    /// reader's latency later.
    pub captured_at: f64,
}

/// Most beacons a map may hold: the receiver's reading has a slot for each.
pub const MAX_BEACONS: usize = 8;

/// An ultrasonic beacon at a fixed place (Kim et al.'s indoor GPS, the paper's reference [1]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Beacon {
    /// x position (m).
    pub x: f64,
    /// y position (m).
    pub y: f64,
    /// Height above the robot's receiver (m): a ceiling beacon's.
    pub height: f64,
}

/// Refuses a beacon out of range: its position beyond [`MAX_COORDINATE`], its height beyond 100 m (named
/// `beacons[i].x`, `.y`, `.height`).
pub fn check_beacons(beacons: &[Beacon]) -> Result<(), ParamError> {
    for (i, b) in beacons.iter().enumerate() {
        within(&format!("beacons[{i}].x"), b.x, -MAX_COORDINATE, MAX_COORDINATE)?;
        within(&format!("beacons[{i}].y"), b.y, -MAX_COORDINATE, MAX_COORDINATE)?;
        within(&format!("beacons[{i}].height"), b.height, -100.0, 100.0)?;
    }
    Ok(())
}

impl Beacon {
    /// The range (m) from a receiver at `pose` (its position) to this beacon.
    pub fn range(&self, pose: &Pose) -> f64 {
        (self.x - pose.x).hypot(self.y - pose.y).hypot(self.height)
    }
}

/// The beacon receiver's latest reading, as the plant sends it: one epoch's ranges to the map's beacons, in
/// their order; each new epoch counts one up.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct BeaconReading {
    /// Epochs so far: 0 before the first.
    pub count: u32,
    /// The range (m) to each beacon, NaN where none came (a dropout, out of range, no such beacon).
    pub ranges: [f64; MAX_BEACONS],
    /// When the epoch's pulses were sent (s).
    pub captured_at: f64,
}
