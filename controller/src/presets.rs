//! Named reference paths for test matrices: the paper's, the UMBmark square both ways, a lane change, a
//! figure eight and a warehouse loop for long missions. Each starts at the origin heading along +x, so that the
//! default initial pose is on the path.

use crate::spline::SplineEnd;
use agv_core::pose::Pose;
use serde::{Deserialize, Serialize};
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

/// UMBmark square side (m): Borenstein and Feng, "UMBmark: a benchmark test for measuring odometry errors in
/// mobile robots", SPIE 1995, drive a 4 m x 4 m square clockwise and counter-clockwise.
pub const UMBMARK_SIDE: f64 = 4.0;

/// How far (m) from each square corner the eta^3 corner arc starts and ends (the robot cannot turn on the spot
/// while tracking a path at constant speed).
pub const UMBMARK_CORNER_CUT: f64 = 0.5;

/// A named reference path.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PathPreset {
    /// The paper's path: A(0, 0, 0) to B(1.4, 1.4, pi/12), one eta^3 segment.
    Paper,
    /// The UMBmark square (4 m sides, eta^3 corners), clockwise: right turns.
    UmbmarkCw,
    /// The UMBmark square, counter-clockwise: left turns. Run with [`PathPreset::UmbmarkCw`], the two separate
    /// a wheel-radius error (the end points move apart) from a half-track error (they move alike).
    UmbmarkCcw,
    /// A 0.5 m lane change to the left over 1 m, with 1 m straights before and after.
    LaneChange,
    /// A figure eight: a right-turning lobe then a left-turning one, radius about 0.7 m, back at the start.
    FigureEight,
    /// A warehouse loop of about 102.6 m, counter-clockwise: a 40 m main aisle along +x, an 8 m cross aisle, the
    /// return aisle with a 1 m jog around a rack end (right then left), and a cross aisle back to the start;
    /// corners of 1 m cut. Ends where it starts, so that a mission can drive it for laps.
    WarehouseLoop,
}

impl PathPreset {
    /// The waypoints of the path (poses with zero curvature and curvature rate: the joints are G3).
    pub fn waypoints(self) -> Vec<SplineEnd> {
        let poses = match self {
            PathPreset::Paper => vec![Pose::new(0.0, 0.0, 0.0), Pose::new(1.4, 1.4, PI / 12.0)],
            PathPreset::UmbmarkCcw => umbmark_ccw(),
            PathPreset::UmbmarkCw => umbmark_ccw().into_iter().map(|p| Pose::new(p.x, -p.y, -p.theta)).collect(),
            PathPreset::LaneChange => vec![
                Pose::new(0.0, 0.0, 0.0),
                Pose::new(1.0, 0.0, 0.0),
                Pose::new(2.0, 0.5, 0.0),
                Pose::new(3.0, 0.5, 0.0),
            ],
            PathPreset::FigureEight => figure_eight(),
            PathPreset::WarehouseLoop => warehouse_loop(),
        };
        poses.into_iter().map(SplineEnd::straight).collect()
    }
}

/// The square counter-clockwise, starting on its first side at the origin: straight legs and corner arcs.
fn umbmark_ccw() -> Vec<Pose> {
    let (side, cut) = (UMBMARK_SIDE, UMBMARK_CORNER_CUT);
    // Corners of the square, chosen so that the path starts at the origin one cut after the first corner.
    let corners = [(side - cut, 0.0), (side - cut, side), (-cut, side), (-cut, 0.0)];
    let mut poses = vec![Pose::new(0.0, 0.0, 0.0)];
    for (k, (cx, cy)) in corners.iter().enumerate() {
        let heading_in = k as f64 * FRAC_PI_2;
        let heading_out = heading_in + FRAC_PI_2;
        let (si, ci) = heading_in.sin_cos();
        let (so, co) = heading_out.sin_cos();
        poses.push(Pose::new(cx - cut * ci, cy - cut * si, heading_in));
        poses.push(Pose::new(cx + cut * co, cy + cut * so, heading_out));
    }
    // The last corner arc ends at the start point, one full turn on.
    poses.pop();
    poses.push(Pose::new(0.0, 0.0, 2.0 * PI));
    poses
}

/// The warehouse loop: a rounded rectangle 42 m by 10 m (corners cut 1 m), the jog on its return aisle.
fn warehouse_loop() -> Vec<Pose> {
    let (straight, down) = (FRAC_PI_2, 3.0 * FRAC_PI_2);
    vec![
        Pose::new(0.0, 0.0, 0.0),
        Pose::new(40.0, 0.0, 0.0),
        Pose::new(41.0, 1.0, straight),
        Pose::new(41.0, 9.0, straight),
        Pose::new(40.0, 10.0, PI),
        // The jog: 1 m towards the main aisle over 4 m, 8 m along, and back.
        Pose::new(27.0, 10.0, PI),
        Pose::new(23.0, 9.0, PI),
        Pose::new(15.0, 9.0, PI),
        Pose::new(11.0, 10.0, PI),
        Pose::new(0.0, 10.0, PI),
        Pose::new(-1.0, 9.0, down),
        Pose::new(-1.0, 1.0, down),
        Pose::new(0.0, 0.0, 2.0 * PI),
    ]
}

/// The figure eight, built with its crossing heading pi/4 and turned by -pi/4 so that it starts along +x.
fn figure_eight() -> Vec<Pose> {
    let r = 0.7;
    let local = [
        (0.0, 0.0, FRAC_PI_4),
        (1.0, r, 0.0),
        (1.0 + r, 0.0, -FRAC_PI_2),
        (1.0, -r, -PI),
        (0.0, 0.0, -PI - FRAC_PI_4),
        (-1.0, r, -PI),
        (-1.0 - r, 0.0, -FRAC_PI_2),
        (-1.0, -r, 0.0),
        (0.0, 0.0, FRAC_PI_4),
    ];
    let (s, c) = (-FRAC_PI_4).sin_cos();
    local.iter().map(|&(x, y, theta)| Pose::new(c * x - s * y, s * x + c * y, theta - FRAC_PI_4)).collect()
}
