//! Gauss-Legendre quadrature on a fixed table of nodes and weights.
//!
//! A 10-point rule integrates polynomials of degree 19 exactly; the arc-length integrand |p'(u)| of an eta^3
//! segment is the square root of a degree-12 polynomial, smooth wherever the path does not stop, so a few panels
//! of this rule reach 1e-12 relative error.

use std::f64::consts::PI;
use std::sync::OnceLock;

/// Number of points of the rule.
pub const POINTS: usize = 10;

/// Nodes on [-1, 1] and their weights.
#[derive(Debug)]
pub struct GaussLegendre {
    /// Nodes on [-1, 1].
    pub nodes: [f64; POINTS],
    /// Weights, summing to 2.
    pub weights: [f64; POINTS],
}

impl GaussLegendre {
    /// The shared 10-point table, computed once (Newton on the Legendre polynomial, to machine precision).
    pub fn table() -> &'static GaussLegendre {
        static TABLE: OnceLock<GaussLegendre> = OnceLock::new();
        TABLE.get_or_init(Self::compute)
    }

    fn compute() -> GaussLegendre {
        let n = POINTS;
        let mut nodes = [0.0; POINTS];
        let mut weights = [0.0; POINTS];
        for i in 0..n {
            // Tricomi's initial guess for the i-th root, then Newton.
            let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut derivative = 0.0;
            for _ in 0..100 {
                let (p, dp) = legendre(n, x);
                derivative = dp;
                let dx = p / dp;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            let (_, dp) = legendre(n, x);
            derivative = if dp != 0.0 { dp } else { derivative };
            nodes[i] = x;
            weights[i] = 2.0 / ((1.0 - x * x) * derivative * derivative);
        }
        GaussLegendre { nodes, weights }
    }

    /// Integral of `f` over [a, b].
    pub fn integrate(&self, a: f64, b: f64, mut f: impl FnMut(f64) -> f64) -> f64 {
        let half = 0.5 * (b - a);
        let mid = 0.5 * (a + b);
        let mut sum = 0.0;
        for (x, w) in self.nodes.iter().zip(self.weights.iter()) {
            sum += w * f(mid + half * x);
        }
        sum * half
    }
}

/// Legendre polynomial P_n(x) and its derivative, by the three-term recurrence.
fn legendre(n: usize, x: f64) -> (f64, f64) {
    let (mut p0, mut p1) = (1.0, x);
    for k in 2..=n {
        let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
        p0 = p1;
        p1 = p2;
    }
    let dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
    (p1, dp)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integrates_degree_19_exactly() {
        let gl = GaussLegendre::table();
        let sum: f64 = gl.weights.iter().sum();
        assert!((sum - 2.0).abs() < 1e-14);
        // integral of x^18 over [0, 1] = 1/19
        let v = gl.integrate(0.0, 1.0, |x| x.powi(18));
        assert!((v - 1.0 / 19.0).abs() < 1e-15, "{v}");
        let c = gl.integrate(0.0, PI, f64::sin);
        assert!((c - 2.0).abs() < 1e-12, "{c}");
    }
}
