//! One drive: wheel-speed PI loop, DC motor, gearbox and encoder on the motor shaft.
//!
//! Motor: L di/dt = V - R i - Ke w_m, torque Kt i, friction b w_m + tau_c sgn(w_m) (smoothed). The current is
//! advanced with the exact zero-order-hold solution over each step (tau_e = L / R ~ 0.46 ms: explicit Euler
//! diverges at 1 ms). Gearbox: ratio N, efficiency eta applied by the direction of power flow, and optional
//! backlash: inside the gap the motor side and the wheel turn freely, each with its own inertia; when the gap
//! closes the two meet inelastically (momentum kept) and turn together until the gear's torque turns against
//! the stop.

use super::params::{Drive, SpeedLoop};
use serde::{Deserialize, Serialize};

/// Motor shaft speed (rad/s) below which Coulomb friction is smoothed (tanh), so that it stays finite at rest.
const COULOMB_SMOOTHING: f64 = 0.5;

/// The changing state of one drive.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct DriveState {
    /// Armature current (A).
    pub current: f64,
    /// Armature voltage (V), the PI loop's output.
    pub voltage: f64,
    /// Wheel speed (rad/s).
    pub wheel_speed: f64,
    /// Wheel angle (rad), from t = 0.
    pub wheel_angle: f64,
    /// PI integrator (V).
    pub integral: f64,
    /// Speed of the gear's output (motor speed / N, rad/s): the wheel's speed but in the backlash gap.
    pub gear_speed: f64,
    /// Backlash gap (rad at the wheel): gear output angle minus wheel angle, within +-backlash / 2.
    pub gap: f64,
    /// The gear's teeth touch (always without backlash).
    pub engaged: bool,
    /// The PI loop's setpoint after the firmware's ramp (rad/s); the command itself without a ramp.
    #[serde(default)]
    pub ramped_setpoint: f64,
}

impl DriveState {
    /// Reflected rotor inertia at the wheel: N^2 J_rotor (kg m^2).
    pub fn gear_inertia(drive: &Drive) -> f64 {
        drive.gear_ratio * drive.gear_ratio * drive.rotor_inertia
    }

    /// Motor shaft angle (rad): the encoder's shaft, the wheel's angle plus the backlash gap, times N.
    pub fn motor_angle(&self, drive: &Drive) -> f64 {
        (self.wheel_angle + self.gap) * drive.gear_ratio
    }

    /// True when the gear drives the wheel this step.
    pub fn is_engaged(&self, drive: &Drive) -> bool {
        drive.backlash == 0.0 || self.engaged
    }

    /// The wheel's spin inertia (kg m^2) and the torque driving it (N m) this step: with the gear engaged
    /// J_wheel + N^2 J_rotor and the gear's torque, in the backlash gap J_wheel and nothing.
    pub fn spin(&self, drive: &Drive, gear_torque: f64) -> (f64, f64) {
        if self.is_engaged(drive) {
            (drive.wheel_inertia + Self::gear_inertia(drive), gear_torque)
        } else {
            (drive.wheel_inertia, 0.0)
        }
    }

    /// Advances both sides of the gear over `dt` with the gear's torque and the tire's longitudinal force `fx`
    /// (N) at wheel radius `radius`; `braked` holds the wheel.
    pub fn finish_step(&mut self, drive: &Drive, gear_torque: f64, fx: f64, radius: f64, dt: f64, braked: bool) {
        let (j_wheel, j_gear) = (drive.wheel_inertia, Self::gear_inertia(drive));
        let gear_before = self.gear_speed;
        let half = 0.5 * drive.backlash;
        if self.is_engaged(drive) {
            self.wheel_speed += dt * (gear_torque - radius * fx) / (j_wheel + j_gear);
            if braked {
                self.wheel_speed = 0.0;
            }
            self.gear_speed = self.wheel_speed;
            // The torque the teeth pass on: the gear's less what accelerates the rotor. It must push into the
            // stop the gap rests against; when it turns the other way the teeth part.
            let passed = gear_torque - j_gear * (self.gear_speed - gear_before) / dt;
            if half > 0.0 && passed * self.gap < 0.0 {
                self.engaged = false;
            }
        } else {
            self.wheel_speed += dt * (-radius * fx) / j_wheel;
            if braked {
                self.wheel_speed = 0.0;
            }
            self.gear_speed += dt * gear_torque / j_gear;
            self.gap += dt * (self.gear_speed - self.wheel_speed);
            if self.gap.abs() >= half {
                // The teeth meet: an inelastic impact that keeps the angular momentum.
                self.gap = self.gap.clamp(-half, half);
                let common = (j_wheel * self.wheel_speed + j_gear * self.gear_speed) / (j_wheel + j_gear);
                self.wheel_speed = if braked { 0.0 } else { common };
                self.gear_speed = self.wheel_speed;
                self.engaged = true;
            }
        }
        // Semi-implicit Euler, as rapier moves the chassis (by the step's end velocity): the encoders then count
        // the motion the chassis makes. The trapezoid here lagged the chassis by half a step of every change of
        // speed, Delta omega dt / 2 of heading at a turn's start: the step's first-order error while moving
        // (`plant/examples/transition_study.rs`, book/src/physics/verification.md).
        self.wheel_angle += dt * self.wheel_speed;
    }

    /// One PI update toward the wheel-speed `command` (rad/s), ramped by at most `ramp` (rad/s^2, 0: none), from
    /// the measured wheel speed. The PIC18F4431 measures speed by
    /// timing encoder edges; that measurement is taken as exact here. Anti-windup: the integrator holds while
    /// the output is saturated in the direction the error pushes.
    pub fn update_speed_loop(&mut self, command: f64, gains: &SpeedLoop, ramp: f64) {
        let setpoint = if ramp > 0.0 {
            let reach = ramp * gains.period;
            self.ramped_setpoint += (command - self.ramped_setpoint).clamp(-reach, reach);
            self.ramped_setpoint
        } else {
            command
        };
        // The encoder sits on the motor shaft: the loop sees the gear side.
        let error = setpoint - self.gear_speed;
        let integral = self.integral + gains.kp / gains.integral_time * error * gains.period;
        let unclamped = gains.kp * error + integral;
        let limit = gains.supply_voltage;
        let saturated_same_way = (unclamped > limit && error > 0.0) || (unclamped < -limit && error < 0.0);
        if !saturated_same_way {
            self.integral = integral.clamp(-limit, limit);
        }
        self.voltage = (gains.kp * error + self.integral).clamp(-limit, limit);
    }

    /// Advances the current over `dt` with the voltage held and returns the torque the gearbox delivers to the
    /// wheel (N m), motor friction included, for the wheel speed at the start of the step.
    pub fn motor_torque(&mut self, drive: &Drive, dt: f64) -> f64 {
        let motor_speed = drive.gear_ratio * self.gear_speed;
        let steady = (self.voltage - drive.torque_constant * motor_speed) / drive.resistance;
        let mean_current = if drive.inductance > 0.0 {
            let tau = drive.inductance / drive.resistance;
            let decay = (-dt / tau).exp();
            let mean = steady + (self.current - steady) * tau * (1.0 - decay) / dt;
            self.current = steady + (self.current - steady) * decay;
            mean
        } else {
            self.current = steady;
            steady
        };
        let friction =
            drive.viscous_friction * motor_speed + drive.coulomb_friction * (motor_speed / COULOMB_SMOOTHING).tanh();
        let net = drive.torque_constant * mean_current - friction;
        // Power flows from the motor when its net torque and speed agree; back-driven the gearbox loses the
        // other way: the wheel sees a larger resisting torque.
        if net * motor_speed >= 0.0 {
            drive.gear_ratio * drive.gear_efficiency * net
        } else {
            drive.gear_ratio * net / drive.gear_efficiency
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_current_update_is_stable_at_large_steps() {
        let drive = Drive::default();
        let mut state = DriveState { voltage: 12.0, ..Default::default() };
        for _ in 0..10 {
            state.motor_torque(&drive, 1e-3);
        }
        // Stalled: the current settles at V / R.
        assert!((state.current - 12.0 / drive.resistance).abs() < 1e-6, "{}", state.current);
    }

    #[test]
    fn speed_loop_saturates_without_winding_up() {
        let gains = SpeedLoop::default();
        let mut state = DriveState::default();
        for _ in 0..10_000 {
            state.update_speed_loop(1000.0, &gains, 0.0);
        }
        assert_eq!(state.voltage, gains.supply_voltage);
        assert!(state.integral <= gains.supply_voltage);
        // The setpoint drops: the output leaves saturation at once, not after unwinding a huge integral.
        state.update_speed_loop(-1000.0, &gains, 0.0);
        assert!(state.voltage < 0.0);
    }
}
