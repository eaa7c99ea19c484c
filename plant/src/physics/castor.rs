//! The castor's swivel: the plant's own rotational degree of freedom, as a drive wheel's spin is. The castor's
//! mass rides on the chassis at the swivel pin; its yaw inertia about the pin turns on its own, against the
//! pin's Coulomb friction and the lateral force of its wheel at the trail behind the pin. Its swivel mode is the
//! plant's stiffest (tau = I / (k d^2) ~ 0.06 ms at the defaults), so it is solved with the tire forces
//! (`contact.rs`) rather than left to a joint of its own in rapier, whose step could not see the tires.

use serde::{Deserialize, Serialize};

/// The swivel's changing state.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct CastorState {
    /// Swivel angle beta relative to the chassis (rad), unwrapped; 0 when the wheel trails straight behind.
    pub angle: f64,
    /// The castor's absolute yaw rate (rad/s): the chassis's plus the swivel rate.
    pub yaw_rate: f64,
}

impl CastorState {
    /// The unit vectors along and across the castor wheel in the body frame, for its swivel angle.
    pub fn axes(&self) -> ((f64, f64), (f64, f64)) {
        let (s, c) = self.angle.sin_cos();
        ((c, s), (-s, c))
    }

    /// The contact point in the body frame (m): `trail` behind the pin at (`pin_x`, `pin_y`) along the wheel.
    pub fn contact_point(&self, pin: (f64, f64), trail: f64) -> (f64, f64) {
        let ((c, s), _) = self.axes();
        (pin.0 - trail * c, pin.1 - trail * s)
    }

    /// Ends the step: the castor's yaw rate under the lateral tire force `lateral` (N) at the trail and the pin's
    /// friction torque `torque` (N m) over `dt` (s), then the swivel angle with the chassis's end-of-step yaw
    /// rate (semi-implicit Euler, as rapier integrates the chassis).
    pub fn finish_step(&mut self, inertia: f64, trail: f64, lateral: f64, torque: f64, chassis_yaw_rate: f64, dt: f64) {
        self.yaw_rate += dt * (-trail * lateral + torque) / inertia;
        self.angle += dt * (self.yaw_rate - chassis_yaw_rate);
    }
}
