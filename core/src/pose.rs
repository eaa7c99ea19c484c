//! A planar pose.

use serde::{Deserialize, Serialize};
use std::str::FromStr;

/// A planar pose: position (m) and heading (rad, from the x axis, counter-clockwise). Fields left out of a
/// scenario file are 0.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Pose {
    /// x position (m).
    pub x: f64,
    /// y position (m).
    pub y: f64,
    /// Heading (rad).
    pub theta: f64,
}

impl Pose {
    /// A pose from its parts.
    pub const fn new(x: f64, y: f64, theta: f64) -> Self {
        Self { x, y, theta }
    }

    /// Euclidean distance (m) between the positions of two poses.
    pub fn distance(&self, other: &Pose) -> f64 {
        (self.x - other.x).hypot(self.y - other.y)
    }

    /// The pose reached from this one by `local` (m, m, rad), given in this pose's frame.
    pub fn compose(&self, local: &Pose) -> Pose {
        let (sin, cos) = self.theta.sin_cos();
        Pose::new(
            self.x + cos * local.x - sin * local.y,
            self.y + sin * local.x + cos * local.y,
            self.theta + local.theta,
        )
    }

    /// `other` in this pose's frame: the inverse of [`Pose::compose`] (the heading's difference unwrapped).
    pub fn local(&self, other: &Pose) -> Pose {
        let (sin, cos) = self.theta.sin_cos();
        let (dx, dy) = (other.x - self.x, other.y - self.y);
        Pose::new(cos * dx + sin * dy, -sin * dx + cos * dy, other.theta - self.theta)
    }

    /// True when every component is finite.
    pub fn is_finite(&self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.theta.is_finite()
    }
}

/// Why a pose's text (`x,y,theta`) is refused.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum PoseError {
    /// Not three comma-separated parts.
    #[error("expected x,y,theta, got {0:?}")]
    Shape(String),
    /// A part that is not a number.
    #[error("{part:?}: {source}")]
    Number {
        /// The part as given.
        part: String,
        /// What the number parser said.
        source: std::num::ParseFloatError,
    },
}

impl FromStr for Pose {
    type Err = PoseError;

    /// A pose from "x,y,theta" (m, m, rad), as the command line gives it.
    fn from_str(text: &str) -> Result<Pose, PoseError> {
        let parts: Vec<&str> = text.split(',').map(str::trim).collect();
        if parts.len() != 3 {
            return Err(PoseError::Shape(text.to_string()));
        }
        let mut v = [0.0; 3];
        for (slot, part) in v.iter_mut().zip(&parts) {
            *slot = part.parse::<f64>().map_err(|source| PoseError::Number { part: part.to_string(), source })?;
        }
        Ok(Pose::new(v[0], v[1], v[2]))
    }
}
