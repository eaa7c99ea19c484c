//! Passive measuring wheels: two unpowered, spring-loaded wheels with their own encoders, on the axle line at
//! +-`half_track` from C (a vendor's "measuring wheel" or "odometry wheel" module). They carry no drive torque, so
//! their slip is only what their own inertia and bearing drag ask of the tyre: the drive wheels' wheelspin and
//! scrub do not reach their counts.
//!
//! Each step, a wheel's contact moves along the chassis at v = v_C - w y (y its lateral place, + left). Its spin
//! w_m obeys J dw_m/dt = r F - tau_b, with the tyre force F = k s at the slip speed s = v - w_m r, k the floor's
//! small-slip stiffness 2 mu N / v_adh under the preload N (the slip-velocity law of `tire.rs`, whose time
//! constant J / (k r^2) is tens of microseconds: the step solves it implicitly, in closed form). The force is
//! capped at the friction mu N. The wheels' forces on the chassis are left out: their preload and drag (a few
//! newtons) against the drive wheels' loads (tens of newtons).

use super::floor::Floor;
use super::params::Tire;
use super::tire::secant_stiffness;
use crate::encoder;
use agv_core::counts::EncoderCounts;
use agv_core::param::{all_within, counts_per_rev, ParamError};
use agv_core::wheels::Wheels;
use agv_core::Pose;
use serde::{Deserialize, Serialize};

/// The scenario's `[physics_plant.measuring_wheels]`. Values are estimates for a 60 mm wheel on a swing arm.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MeasuringWheels {
    /// Whether the robot carries them. Default false.
    pub enabled: bool,
    /// Wheel radius (m). Default 0.03.
    pub radius: f64,
    /// Distance of each wheel from C along the axle (m). Default 0.17, outboard of the drive wheels.
    pub half_track: f64,
    /// Encoder counts per wheel revolution (x4 decoding). Default 8192: a 2048-line encoder on the wheel's shaft.
    pub counts_per_rev: u32,
    /// The spring's preload on each wheel (N). Default 40.
    pub preload: f64,
    /// Each wheel's spin inertia (kg m^2). Default 3e-5.
    pub inertia: f64,
    /// Each wheel's bearing drag torque (N m). Default 2e-3.
    pub bearing_torque: f64,
}

impl Default for MeasuringWheels {
    fn default() -> Self {
        MeasuringWheels {
            enabled: false,
            radius: 0.03,
            half_track: 0.17,
            counts_per_rev: 8192,
            preload: 40.0,
            inertia: 3e-5,
            bearing_torque: 2e-3,
        }
    }
}

impl MeasuringWheels {
    /// Checks every value; names are relative to `measuring_wheels`.
    pub fn validate(&self) -> Result<(), ParamError> {
        let ranges = [
            ("radius", self.radius, 1e-3, 1.0),
            ("half_track", self.half_track, 1e-2, 5.0),
            ("preload", self.preload, 1e-3, 1e4),
            ("inertia", self.inertia, 1e-9, 10.0),
            ("bearing_torque", self.bearing_torque, 0.0, 10.0),
        ];
        all_within("measuring_wheels", &ranges)?;
        counts_per_rev("measuring_wheels.counts_per_rev", self.counts_per_rev)
    }
}

/// Speed (m/s) below which the bearing's drag fades linearly to zero, so that a wheel at rest stays at rest.
const DRAG_FADE: f64 = 1e-3;

/// The wheels' changing state: each one's angle (rad) and spin (rad/s).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct MeasuringState {
    angle: Wheels<f64>,
    spin: Wheels<f64>,
}

impl MeasuringState {
    /// Advances both wheels by `dt` (s) under the chassis at `pose` moving at `forward_speed` (m/s) and
    /// `turn_rate` (rad/s).
    pub fn advance(
        &mut self,
        wheels: &MeasuringWheels,
        (tire, floor): (&Tire, &Floor),
        motion: (&Pose, f64, f64),
        dt: f64,
    ) {
        let (pose, forward_speed, turn_rate) = motion;
        let (sin, cos) = pose.theta.sin_cos();
        for (side, y) in [(0, -wheels.half_track), (1, wheels.half_track)] {
            let (x_w, y_w) = (pose.x - sin * y, pose.y + cos * y);
            let grip = floor.grip_at(x_w, y_w);
            let ground = forward_speed - turn_rate * y;
            let spin = if side == 0 { &mut self.spin.right } else { &mut self.spin.left };
            let k = secant_stiffness(tire, grip, 0.0, ground.abs(), wheels.preload);
            *spin = spin_after(wheels, k, ground, *spin, dt, grip.mu_adhesion * wheels.preload);
            let angle = if side == 0 { &mut self.angle.right } else { &mut self.angle.left };
            *angle += *spin * dt;
        }
    }

    /// The encoders' cumulative counts.
    pub fn counts(&self, wheels: &MeasuringWheels) -> EncoderCounts {
        self.angle.map(|a| encoder::counts(a, wheels.counts_per_rev))
    }
}

/// A wheel's spin (rad/s) after `dt` (s) from `spin`, its contact moving at `ground` (m/s) over a tyre of
/// stiffness `k` (N per m/s) with the force capped at `limit` (N): implicit in the spin,
/// J (w' - w) / dt = r k (ground - w' r) - tau_b.
fn spin_after(wheels: &MeasuringWheels, k: f64, ground: f64, spin: f64, dt: f64, limit: f64) -> f64 {
    let (r, j) = (wheels.radius, wheels.inertia);
    let drag = wheels.bearing_torque * (spin * r / DRAG_FADE).clamp(-1.0, 1.0);
    let next = (j * spin / dt + r * k * ground - drag) / (j / dt + r * r * k);
    let force = k * (ground - next * r);
    if force.abs() <= limit {
        return next;
    }
    // Sliding: the force is the friction's, and the spin follows from it.
    spin + (r * limit.copysign(force) - drag) * dt / j
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_measuring_wheel_rolls_with_the_ground_within_its_drag_s_slip() {
        let wheels = MeasuringWheels { enabled: true, ..Default::default() };
        let (tire, floor) = (Tire::default(), Floor::new(&Tire::default(), &[]));
        let mut state = MeasuringState::default();
        // 10 s straight at 0.2 m/s, 1 ms steps.
        for k in 1..=10_000 {
            let pose = Pose::new(0.2 * k as f64 * 1e-3, 0.0, 0.0);
            state.advance(&wheels, (&tire, &floor), (&pose, 0.2, 0.0), 1e-3);
        }
        let travelled = state.angle.right * wheels.radius;
        // The drag's slip: tau_b / (r k), k = 2 mu N / v_adh = 2 * 0.8 * 40 / 0.01: 2e-3 / (0.03 * 6400) m/s.
        let slip = 2e-3 / (0.03 * 6400.0);
        // Within the first step's spin-up from rest (about 1 um).
        assert!((travelled - (2.0 - 10.0 * slip)).abs() < 3e-6, "travelled {travelled} m");
        assert_eq!(state.angle.right, state.angle.left);
        let counts = state.counts(&wheels);
        assert_eq!(counts.right, (travelled / (std::f64::consts::TAU * 0.03) * 8192.0).floor() as i32);
        // Turning on the spot, the wheels turn opposite ways at +-w b.
        let mut turning = MeasuringState::default();
        turning.advance(&wheels, (&tire, &floor), (&Pose::default(), 0.0, 1.0), 1e-3);
        assert!(turning.spin.right > 0.0 && turning.spin.left < 0.0, "{turning:?}");
    }
}
