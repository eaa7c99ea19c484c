//! The Lyapunov control law (eq. 10).
//!
//! With V of eq. 8 and the error dynamics of eq. 7, this law gives dV/dt = -k1 e1^2 - (k3 / k2) sin^2 e3 <= 0
//! (eq. 9; Kanayama et al. 1990 with K_y = k2). Saturation of v or w breaks that cancellation.

use crate::tracking::TrackingError;
use serde::{Deserialize, Serialize};

/// Gains of eq. 10, all positive.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Gains {
    /// k1 (1/s): tangential error to speed.
    pub k1: f64,
    /// k2 (1/m^2): lateral error times v_r to turn rate.
    pub k2: f64,
    /// k3 (1/s): heading error to turn rate.
    pub k3: f64,
}

impl Default for Gains {
    /// The paper's gains (section 4.2): k1 = 9, k2 = 4000, k3 = 1.
    fn default() -> Self {
        Gains { k1: 9.0, k2: 4000.0, k3: 1.0 }
    }
}

/// Eq. 10: the robot's commanded speed v (m/s) and turn rate w (rad/s), before limits.
pub fn control(gains: &Gains, error: &TrackingError, v_ref: f64, w_ref: f64) -> (f64, f64) {
    let v = v_ref * error.heading.cos() + gains.k1 * error.tangential;
    let w = w_ref + gains.k2 * error.lateral * v_ref + gains.k3 * error.heading.sin();
    (v, w)
}

/// Eq. 9: dV/dt for the inputs (v, w), from the error dynamics of eq. 7.
pub fn lyapunov_rate(gains: &Gains, error: &TrackingError, v: f64, w: f64, v_ref: f64, w_ref: f64) -> f64 {
    let (de1, de2, de3) = error.rate(v, w, v_ref, w_ref);
    error.tangential * de1 + error.lateral * de2 + error.heading.sin() * de3 / gains.k2
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unsaturated_law_makes_lyapunov_rate_negative_semidefinite() {
        let gains = Gains::default();
        let e = TrackingError { tangential: 0.01, lateral: -0.003, heading: 0.2 };
        let (v, w) = control(&gains, &e, 0.05, 0.1);
        let rate = lyapunov_rate(&gains, &e, v, w, 0.05, 0.1);
        let expected = -gains.k1 * e.tangential.powi(2) - gains.k3 / gains.k2 * e.heading.sin().powi(2);
        assert!((rate - expected).abs() < 1e-15, "{rate} vs {expected}");
    }
}
