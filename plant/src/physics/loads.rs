//! Normal loads on the three contacts: the static weight distribution, and the load transfer under
//! acceleration (m a h / l) when the centre of mass has a height.

use super::params::PhysicsParams;
use serde::{Deserialize, Serialize};

/// Normal loads (N) on the contacts.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct NormalLoads {
    /// Right wheel.
    pub right: f64,
    /// Left wheel.
    pub left: f64,
    /// Castor.
    pub castor: f64,
}

/// Static weight distribution over the two wheels (at y = -+b on the axle) and the castor (at its swivel), for a
/// robot of `mass` (kg) with its centre of mass at `com` (m, body frame).
pub fn static_loads(params: &PhysicsParams, mass: f64, com: [f64; 2]) -> NormalLoads {
    let weight = mass * params.gravity;
    let castor = weight * com[0] / params.castor.swivel_x;
    let wheels = weight - castor;
    // Moments about the x axis; the castor's y offset shifts load between the wheels.
    let roll = (weight * com[1] - castor * params.castor.swivel_y) / (2.0 * params.half_track);
    NormalLoads { right: 0.5 * wheels - roll, left: 0.5 * wheels + roll, castor }
}

/// The loads under the body-frame acceleration `(ax, ay)` (m/s^2) of the centre of mass at height
/// `body.com_height`: m a_x h / l moves from the castor to the wheels when accelerating forward, m a_y h / (2 b)
/// to the outer wheel in a turn. A contact never pulls: the loads stay >= 0.
pub fn transferred(rest: NormalLoads, params: &PhysicsParams, mass: f64, (ax, ay): (f64, f64)) -> NormalLoads {
    let h = params.body.com_height;
    let longitudinal = mass * ax * h / params.castor.swivel_x;
    let lateral = mass * ay * h / (2.0 * params.half_track);
    NormalLoads {
        // Accelerating to the left (a_y > 0), the high centre of mass leans the chassis onto its right wheel.
        right: (rest.right + 0.5 * longitudinal + lateral).max(0.0),
        left: (rest.left + 0.5 * longitudinal - lateral).max(0.0),
        castor: (rest.castor - longitudinal).max(0.0),
    }
}
