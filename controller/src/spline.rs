//! The eta^3-spline: a 7th-order polynomial path segment with G3 continuity at its ends.
//!
//! Source: A. Piazzi, C. Guarino Lo Bianco, M. Romano, "eta^3-Splines for the Smooth Path Generation of Wheeled
//! Mobile Robots", IEEE T-RO 23(5), 2007. The segment p(u) = (x(u), y(u)), u in [0, 1], meets at each end a pose,
//! a curvature kappa (1/m) and a curvature derivative dkappa/ds (1/m^2). The six shaping parameters eta (all in
//! m, since u has no unit) are free: eta1, eta2 are the parametric speeds |p'| at the ends, eta3..eta6 shape p''
//! and p''' there. The default eta = (|AB|, |AB|, 0, 0, 0, 0) gives a smooth, nearly shortest curve.
//!
//! The end conditions, with t = (cos theta, sin theta) and n = (-sin theta, cos theta):
//! p'(0) = eta1 t_A, p''(0) = eta3 t_A + eta1^2 kappa_A n_A,
//! p'''(0) = eta5 t_A + (eta1^3 kappa'_A + 3 eta1 eta3 kappa_A) n_A, and alike at u = 1 with eta2, eta4, eta6.

use crate::quadrature::GaussLegendre;
use agv_core::pose::Pose;
use serde::{Deserialize, Serialize};
use std::fmt;

/// Most panels of the arc-length table of one segment. Panels are split where the 10-point rule is not yet
/// converged (near a sharp turn |p'| bends quickly), so smooth segments use few and hard ones more.
pub const MAX_PANELS: usize = 128;

/// Panels the arc-length table starts from.
const INITIAL_PANELS: usize = 8;

/// One end of a segment: pose, curvature and curvature derivative along the arc.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SplineEnd {
    /// Position x (m).
    pub x: f64,
    /// Position y (m).
    pub y: f64,
    /// Tangent heading (rad).
    pub theta: f64,
    /// Curvature kappa (1/m), positive to the left.
    pub curvature: f64,
    /// Curvature derivative dkappa/ds (1/m^2).
    pub curvature_rate: f64,
}

impl SplineEnd {
    /// An end with zero curvature and curvature derivative.
    pub const fn straight(pose: Pose) -> Self {
        Self { x: pose.x, y: pose.y, theta: pose.theta, curvature: 0.0, curvature_rate: 0.0 }
    }

    /// The end's pose.
    pub const fn pose(&self) -> Pose {
        Pose::new(self.x, self.y, self.theta)
    }
}

/// Why a segment could not be built.
#[derive(Clone, Debug, PartialEq)]
pub enum SplineError {
    /// A value is NaN or infinite.
    NotFinite(&'static str),
    /// eta1 or eta2 is not positive: the path would stop or reverse at an end.
    EndSpeedNotPositive(&'static str),
    /// |p'(u)| vanishes inside the segment: a cusp, where heading and curvature are undefined.
    Cusp { u: f64 },
    /// A path needs at least two waypoints.
    TooFewWaypoints(usize),
}

impl fmt::Display for SplineError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SplineError::NotFinite(what) => write!(f, "{what} must be a finite number"),
            SplineError::EndSpeedNotPositive(what) => {
                write!(f, "{what} must be > 0 (it is the path speed |p'| at that end)")
            }
            SplineError::Cusp { u } => {
                write!(f, "the path has a cusp near u = {u:.4}: choose other eta values or poses")
            }
            SplineError::TooFewWaypoints(n) => write!(f, "a path needs at least two waypoints, got {n}"),
        }
    }
}

impl std::error::Error for SplineError {}

/// An eta^3 path segment with its arc-length table.
#[derive(Clone, Debug, PartialEq)]
pub struct Eta3Segment {
    /// Polynomial coefficients of x(u), lowest power first.
    x: [f64; 8],
    /// Polynomial coefficients of y(u), lowest power first.
    y: [f64; 8],
    /// Number of panels in use.
    panels: usize,
    /// Panel boundaries in u, increasing from 0 to 1 (the first `panels + 1` entries are used).
    bounds: [f64; MAX_PANELS + 1],
    /// Arc length (m) from u = 0 to each panel boundary.
    cumulative: [f64; MAX_PANELS + 1],
}

/// Inverse of the matrix mapping (a4..a7) to (q(1), q'(1), q''(1), q'''(1)) for q = sum a_k u^k, k = 4..7.
const END_INVERSE: [[f64; 4]; 4] = [
    [35.0, -15.0, 5.0 / 2.0, -1.0 / 6.0],
    [-84.0, 39.0, -7.0, 1.0 / 2.0],
    [70.0, -34.0, 13.0 / 2.0, -1.0 / 2.0],
    [-20.0, 10.0, -2.0, 1.0 / 6.0],
];

/// Derivatives 0..=3 of p at one end, in one coordinate, from the end conditions.
fn end_derivatives(end: &SplineEnd, speed: f64, accel: f64, jerk: f64, coordinate: usize) -> [f64; 4] {
    let (s, c) = end.theta.sin_cos();
    let (t, n) = if coordinate == 0 { (c, -s) } else { (s, c) };
    let k = end.curvature;
    let dk = end.curvature_rate;
    let position = if coordinate == 0 { end.x } else { end.y };
    [
        position,
        speed * t,
        accel * t + speed * speed * k * n,
        jerk * t + (speed.powi(3) * dk + 3.0 * speed * accel * k) * n,
    ]
}

impl Eta3Segment {
    /// Builds the segment from `start` to `goal` with shaping parameters `eta`.
    pub fn new(start: SplineEnd, goal: SplineEnd, eta: [f64; 6]) -> Result<Self, SplineError> {
        let checks: [(&'static str, f64); 13] = [
            ("start x", start.x),
            ("start y", start.y),
            ("start theta", start.theta),
            ("start curvature", start.curvature),
            ("start curvature rate", start.curvature_rate),
            ("goal x", goal.x),
            ("goal y", goal.y),
            ("goal theta", goal.theta),
            ("goal curvature", goal.curvature),
            ("goal curvature rate", goal.curvature_rate),
            ("eta1", eta[0]),
            ("eta2", eta[1]),
            ("eta3..eta6", eta[2] + eta[3] + eta[4] + eta[5]),
        ];
        for (name, value) in checks {
            if !value.is_finite() {
                return Err(SplineError::NotFinite(name));
            }
        }
        if eta[0] <= 0.0 {
            return Err(SplineError::EndSpeedNotPositive("eta1"));
        }
        if eta[1] <= 0.0 {
            return Err(SplineError::EndSpeedNotPositive("eta2"));
        }
        let mut coefficients = [[0.0; 8]; 2];
        for (coordinate, a) in coefficients.iter_mut().enumerate() {
            let d0 = end_derivatives(&start, eta[0], eta[2], eta[4], coordinate);
            let d1 = end_derivatives(&goal, eta[1], eta[3], eta[5], coordinate);
            a[0] = d0[0];
            a[1] = d0[1];
            a[2] = d0[2] / 2.0;
            a[3] = d0[3] / 6.0;
            // What the cubic part leaves to the quartic..septic part at u = 1.
            let rest = [
                d1[0] - (a[0] + a[1] + a[2] + a[3]),
                d1[1] - (a[1] + 2.0 * a[2] + 3.0 * a[3]),
                d1[2] - (2.0 * a[2] + 6.0 * a[3]),
                d1[3] - 6.0 * a[3],
            ];
            for (row, inverse) in END_INVERSE.iter().enumerate() {
                a[4 + row] = inverse.iter().zip(rest.iter()).map(|(m, r)| m * r).sum();
            }
        }
        let mut segment = Eta3Segment {
            x: coefficients[0],
            y: coefficients[1],
            panels: 0,
            bounds: [0.0; MAX_PANELS + 1],
            cumulative: [0.0; MAX_PANELS + 1],
        };
        segment.check_regular()?;
        segment.build_arc_length_table();
        Ok(segment)
    }

    /// Splits [0, 1] into panels on which the 10-point rule has converged to about 1e-14 of the length, then
    /// accumulates the arc length over them.
    fn build_arc_length_table(&mut self) {
        let gl = GaussLegendre::table();
        let integral = |a: f64, b: f64| gl.integrate(a, b, |u| self.speed(u));
        let rough = integral(0.0, 1.0).max(f64::MIN_POSITIVE);
        // Depth-first split of the initial panels; `pending` is a stack of (a, b) in reverse order of u.
        let mut pending = [(0.0, 0.0); MAX_PANELS];
        let mut top = 0;
        for i in (0..INITIAL_PANELS).rev() {
            pending[top] = (i as f64 / INITIAL_PANELS as f64, (i + 1) as f64 / INITIAL_PANELS as f64);
            top += 1;
        }
        let mut bounds = [0.0; MAX_PANELS + 1];
        let mut lengths = [0.0; MAX_PANELS];
        let mut count = 0;
        while top > 0 {
            top -= 1;
            let (a, b) = pending[top];
            let m = 0.5 * (a + b);
            let whole = integral(a, b);
            let halves = integral(a, m) + integral(m, b);
            // Room to split: the panels done, the ones pending and the two halves must fit.
            let room = count + top + 2 <= MAX_PANELS;
            if (whole - halves).abs() > 1e-14 * rough && room {
                pending[top] = (m, b);
                pending[top + 1] = (a, m);
                top += 2;
            } else {
                bounds[count] = a;
                lengths[count] = halves;
                count += 1;
            }
        }
        bounds[count] = 1.0;
        self.panels = count;
        self.bounds = bounds;
        for (i, length) in lengths.iter().take(count).enumerate() {
            self.cumulative[i + 1] = self.cumulative[i] + length;
        }
    }

    /// Index of the panel that holds u in [0, 1].
    fn panel_of(&self, u: f64) -> usize {
        self.bounds[1..self.panels].partition_point(|&b| b <= u)
    }

    /// Refuses a segment whose speed |p'(u)| nearly vanishes (a cusp).
    fn check_regular(&self) -> Result<(), SplineError> {
        const SAMPLES: usize = 512;
        let chord = (self.x.iter().sum::<f64>() - self.x[0]).hypot(self.y.iter().sum::<f64>() - self.y[0]);
        let scale = chord.max(self.speed(0.0)).max(self.speed(1.0));
        let mut previous = self.derivative(0.0, 1);
        for i in 0..=SAMPLES {
            let u = i as f64 / SAMPLES as f64;
            let d = self.derivative(u, 1);
            // Near zero speed, or the tangent turning by more than 90 degrees between close samples: the speed
            // passed through zero in between.
            if d.0.hypot(d.1) <= 1e-6 * scale || d.0 * previous.0 + d.1 * previous.1 < 0.0 {
                return Err(SplineError::Cusp { u });
            }
            previous = d;
        }
        Ok(())
    }

    /// Coefficients of x(u) and y(u), lowest power first.
    pub fn coefficients(&self) -> (&[f64; 8], &[f64; 8]) {
        (&self.x, &self.y)
    }

    /// The `order`-th derivative of p with respect to u (order 0..=3), as (x, y).
    pub fn derivative(&self, u: f64, order: usize) -> (f64, f64) {
        (poly_derivative(&self.x, u, order), poly_derivative(&self.y, u, order))
    }

    /// Position p(u) (m).
    pub fn position(&self, u: f64) -> (f64, f64) {
        self.derivative(u, 0)
    }

    /// Parametric speed |p'(u)| (m per unit of u).
    pub fn speed(&self, u: f64) -> f64 {
        let (dx, dy) = self.derivative(u, 1);
        dx.hypot(dy)
    }

    /// Unit tangent at u.
    pub fn tangent(&self, u: f64) -> (f64, f64) {
        let (dx, dy) = self.derivative(u, 1);
        let n = dx.hypot(dy);
        (dx / n, dy / n)
    }

    /// Heading (rad) of the tangent at u, in (-pi, pi].
    pub fn heading(&self, u: f64) -> f64 {
        let (dx, dy) = self.derivative(u, 1);
        dy.atan2(dx)
    }

    /// Curvature kappa (1/m) at u.
    pub fn curvature(&self, u: f64) -> f64 {
        let (dx, dy) = self.derivative(u, 1);
        let (ddx, ddy) = self.derivative(u, 2);
        (dx * ddy - dy * ddx) / dx.hypot(dy).powi(3)
    }

    /// Curvature derivative along the arc, dkappa/ds (1/m^2), at u.
    pub fn curvature_rate(&self, u: f64) -> f64 {
        let (dx, dy) = self.derivative(u, 1);
        let (ddx, ddy) = self.derivative(u, 2);
        let (dddx, dddy) = self.derivative(u, 3);
        let speed2 = dx * dx + dy * dy;
        let cross = dx * ddy - dy * ddx;
        let dcross = dx * dddy - dy * dddx;
        let dspeed2 = 2.0 * (dx * ddx + dy * ddy);
        // d/du [cross / speed^3] divided by ds/du = speed.
        (dcross * speed2 - 1.5 * cross * dspeed2) / speed2.powi(3)
    }

    /// Total arc length (m).
    pub fn length(&self) -> f64 {
        self.cumulative[self.panels]
    }

    /// Arc length (m) from u = 0 to u (u clamped to [0, 1]).
    pub fn arc_length(&self, u: f64) -> f64 {
        if u >= 1.0 {
            return self.length();
        }
        let u = u.max(0.0);
        let panel = self.panel_of(u);
        self.cumulative[panel] + GaussLegendre::table().integrate(self.bounds[panel], u, |v| self.speed(v))
    }

    /// The parameter u at arc length s (m, clamped to [0, length]), by Newton's method safeguarded by bisection
    /// inside the panel that holds s.
    pub fn parameter_at(&self, s: f64) -> f64 {
        if s <= 0.0 {
            return 0.0;
        }
        if s >= self.length() {
            return 1.0;
        }
        // The panel that holds s: the last boundary not beyond it.
        let panel = self.cumulative[1..self.panels].partition_point(|&c| c <= s);
        let (mut lo, mut hi) = (self.bounds[panel], self.bounds[panel + 1]);
        let (s_lo, s_hi) = (self.cumulative[panel], self.cumulative[panel + 1]);
        let mut u = lo + (hi - lo) * (s - s_lo) / (s_hi - s_lo);
        for _ in 0..60 {
            let f = self.arc_length(u) - s;
            if f > 0.0 {
                hi = u;
            } else {
                lo = u;
            }
            let mut next = u - f / self.speed(u);
            if !(next > lo && next < hi) {
                next = 0.5 * (lo + hi);
            }
            if (next - u).abs() <= 1e-15 {
                return next;
            }
            u = next;
        }
        u
    }
}

/// The `order`-th derivative of a degree-7 polynomial at u, by Horner's rule.
fn poly_derivative(a: &[f64; 8], u: f64, order: usize) -> f64 {
    let mut value = 0.0;
    for k in (order..8).rev() {
        // k! / (k - order)!
        let factor: f64 = ((k - order + 1)..=k).map(|f| f as f64).product();
        value = value * u + factor * a[k];
    }
    value
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn horner_derivatives_match_powers() {
        let a = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0];
        let u: f64 = 0.3;
        let p: f64 = (0..8).map(|k| a[k] * u.powi(k as i32)).sum();
        let dp: f64 = (1..8).map(|k| k as f64 * a[k] * u.powi(k as i32 - 1)).sum();
        assert!((poly_derivative(&a, u, 0) - p).abs() < 1e-14);
        assert!((poly_derivative(&a, u, 1) - dp).abs() < 1e-13);
    }

    #[test]
    fn refuses_non_positive_end_speed_and_nan() {
        let a = SplineEnd::straight(Pose::new(0.0, 0.0, 0.0));
        let b = SplineEnd::straight(Pose::new(1.0, 0.0, 0.0));
        assert_eq!(
            Eta3Segment::new(a, b, [0.0, 1.0, 0.0, 0.0, 0.0, 0.0]),
            Err(SplineError::EndSpeedNotPositive("eta1"))
        );
        assert!(matches!(Eta3Segment::new(a, b, [1.0, f64::NAN, 0.0, 0.0, 0.0, 0.0]), Err(SplineError::NotFinite(_))));
    }
}
