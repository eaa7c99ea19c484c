//! A path of one or more eta^3 segments, parametrised by arc length.

use crate::{spline::Eta3Segment, spline::SplineEnd, spline::SplineError};
use agv_core::pose::Pose;

/// The geometry of the path at one arc length.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PathPoint {
    /// Position x (m).
    pub x: f64,
    /// Position y (m).
    pub y: f64,
    /// Tangent heading (rad).
    pub heading: f64,
    /// Curvature (1/m).
    pub curvature: f64,
    /// Curvature derivative along the arc (1/m^2).
    pub curvature_rate: f64,
}

/// Default shaping parameters of a segment: eta = (|AB|, |AB|, 0, 0, 0, 0).
pub fn default_eta(start: &Pose, goal: &Pose) -> [f64; 6] {
    let chord = start.distance(goal);
    [chord, chord, 0.0, 0.0, 0.0, 0.0]
}

/// Segments joined end to start with matching pose, curvature and curvature derivative (G3 joints).
#[derive(Clone, Debug, PartialEq)]
pub struct Path {
    segments: Vec<Eta3Segment>,
    /// Arc length (m) at the start of each segment.
    starts: Vec<f64>,
    length: f64,
}

impl Path {
    /// A path of one segment.
    pub fn single(segment: Eta3Segment) -> Self {
        let length = segment.length();
        Path { segments: vec![segment], starts: vec![0.0], length }
    }

    /// A path through `waypoints` (at least two), one segment between each pair. `eta` gives each segment's
    /// shaping parameters; `None` takes [`default_eta`]. Because neighbouring segments share the waypoint's pose,
    /// curvature and curvature derivative, the joints are G3.
    pub fn through(waypoints: &[SplineEnd], eta: Option<&[[f64; 6]]>) -> Result<Self, SplineError> {
        if waypoints.len() < 2 {
            return Err(SplineError::TooFewWaypoints(waypoints.len()));
        }
        let mut segments = Vec::with_capacity(waypoints.len() - 1);
        for (i, pair) in waypoints.windows(2).enumerate() {
            let shape = match eta.and_then(|e| e.get(i)) {
                Some(e) => *e,
                None => default_eta(&pair[0].pose(), &pair[1].pose()),
            };
            segments.push(Eta3Segment::new(pair[0], pair[1], shape)?);
        }
        let mut starts = Vec::with_capacity(segments.len());
        let mut length = 0.0;
        for s in &segments {
            starts.push(length);
            length += s.length();
        }
        Ok(Path { segments, starts, length })
    }

    /// Total arc length (m).
    pub fn length(&self) -> f64 {
        self.length
    }

    /// The segments, in order.
    pub fn segments(&self) -> &[Eta3Segment] {
        &self.segments
    }

    /// The geometry at arc length `s` (m), clamped to [0, length]. Allocation-free.
    pub fn at(&self, s: f64) -> PathPoint {
        let s = s.clamp(0.0, self.length);
        // Last segment whose start is not beyond s.
        let index = self.starts.partition_point(|&start| start <= s).saturating_sub(1);
        let segment = &self.segments[index];
        let u = segment.parameter_at(s - self.starts[index]);
        let (x, y) = segment.position(u);
        PathPoint {
            x,
            y,
            heading: segment.heading(u),
            curvature: segment.curvature(u),
            curvature_rate: segment.curvature_rate(u),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn joints_are_g3_and_length_adds_up() {
        let w = [
            SplineEnd::straight(Pose::new(0.0, 0.0, 0.0)),
            SplineEnd { x: 1.0, y: 0.5, theta: 0.6, curvature: 0.8, curvature_rate: -0.3 },
            SplineEnd::straight(Pose::new(2.0, 0.0, -0.4)),
        ];
        let path = Path::through(&w, None).unwrap();
        let l0 = path.segments()[0].length();
        let total: f64 = path.segments().iter().map(|s| s.length()).sum();
        assert!((path.length() - total).abs() < 1e-15);
        let before = path.at(l0 * (1.0 - 1e-12));
        let after = path.at(l0 * (1.0 + 1e-12));
        assert!((before.x - after.x).abs() < 1e-9 && (before.y - after.y).abs() < 1e-9);
        assert!((before.heading - 0.6).abs() < 1e-9 && (after.heading - 0.6).abs() < 1e-9);
        assert!((before.curvature - 0.8).abs() < 1e-8 && (after.curvature - 0.8).abs() < 1e-8);
        assert!((before.curvature_rate + 0.3).abs() < 1e-6 && (after.curvature_rate + 0.3).abs() < 1e-6);
    }
}
