//! Floor markers (QR or DataMatrix codes, or transponders) and what a marker reader reports of them.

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
