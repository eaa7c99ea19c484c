//! The sampled controller: once per Ts, encoder counts in, wheel-speed commands out (the paper's Fig. 3).

use crate::kinematics::{DriveGeometry, WheelSpeeds};
use crate::law::{control, Gains};
use crate::limits::{apply, LimitFlags};
use crate::odometry::{advance, EncoderCounts, Odometry, OdometryMethod};
use crate::params::{ControllerParams, ParamError};
use crate::pose::Pose;
use crate::tracking::TrackingError;
use crate::trajectory::{Reference, Trajectory};
use serde::{Deserialize, Serialize};

/// Everything one sample computes, for the plant and for the log.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ControlOutput {
    /// Sample instant t = k Ts (s).
    pub time: f64,
    /// The reference R at t.
    pub reference: Reference,
    /// The odometry's pose estimate at t.
    pub estimate: Pose,
    /// Wheel-angle increments since the previous sample, from the encoders (rad).
    pub wheel_increments: WheelSpeeds,
    /// Tracking error (eq. 6) of the estimate.
    pub error: TrackingError,
    /// Lyapunov function V (eq. 8), m^2.
    pub lyapunov: f64,
    /// Speed command v (m/s), after the limits, acting from this instant (with `command_delay_samples` = 1: the
    /// one computed a sample ago).
    pub speed: f64,
    /// Turn-rate command w (rad/s), after the limits, acting from this instant.
    pub turn_rate: f64,
    /// Which limit was active.
    pub limits: LimitFlags,
    /// Wheel-speed commands (rad/s) from (v, w) by eq. 4.
    pub wheel_commands: WheelSpeeds,
}

/// The state that changes from sample to sample: small, `Copy`-free of heap, serializable.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ControllerState {
    /// Index k of the next sample, taken at t = k Ts.
    pub next_sample: u64,
    /// The odometry.
    pub odometry: Odometry,
    /// The command (v m/s, w rad/s) sent at the last sample, still in flight when the command acts one sample
    /// late (`command_delay_samples` = 1).
    #[serde(default)]
    pub in_flight: (f64, f64),
}

/// The controller of the paper's Fig. 3: odometry, reference, errors, law, limits and wheel kinematics.
#[derive(Clone, Debug)]
pub struct SampledController {
    params: ControllerParams,
    gains: Gains,
    geometry: DriveGeometry,
    trajectory: Trajectory,
    state: ControllerState,
}

impl SampledController {
    /// Validates `params` and builds the controller at sample 0.
    pub fn new(params: ControllerParams) -> Result<Self, ParamError> {
        let trajectory = params.trajectory()?;
        Ok(SampledController {
            gains: params.gains(),
            geometry: params.geometry(),
            trajectory,
            state: ControllerState {
                next_sample: 0,
                odometry: Odometry::new(params.initial_estimate),
                in_flight: (0.0, 0.0),
            },
            params,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &ControllerParams {
        &self.params
    }

    /// The reference trajectory.
    pub fn trajectory(&self) -> &Trajectory {
        &self.trajectory
    }

    /// The changing state.
    pub fn state(&self) -> &ControllerState {
        &self.state
    }

    /// Replaces the changing state (e.g. one taken earlier by [`SampledController::state`]).
    pub fn set_state(&mut self, state: ControllerState) {
        self.state = state;
    }

    /// Time (s) of sample k.
    pub fn sample_instant(&self, k: u64) -> f64 {
        // k Ts, not a running sum: no drift over long runs.
        k as f64 * self.params.sample_time
    }

    /// Time (s) of the next sample.
    pub fn next_sample_time(&self) -> f64 {
        self.sample_instant(self.state.next_sample)
    }

    /// What the next sample would give for `counts`, with the state it would leave, without taking it.
    /// Allocation-free.
    pub fn preview(&self, counts: EncoderCounts) -> (ControlOutput, ControllerState) {
        let p = &self.params;
        let mut state = self.state.clone();
        let time = self.sample_instant(state.next_sample);
        let wheel_increments =
            state.odometry.update(counts, p.encoder_counts_per_rev, &self.geometry, p.odometry_method);
        let estimate = state.odometry.pose;
        let reference = self.trajectory.at(time);
        let error = TrackingError::between(&estimate, &reference.pose);
        let (v, w) = if p.command_delay_samples == 0 {
            control(&self.gains, &error, reference.speed, reference.turn_rate)
        } else {
            // The command acts from the next sample: aim it at the pose the robot will have then (this
            // estimate moved by the command in flight over Ts) and at the reference there.
            let (v_flight, w_flight) = state.in_flight;
            let ts = p.sample_time;
            let predicted = advance(estimate, v_flight * ts, w_flight * ts, OdometryMethod::ExactArc);
            let ahead = self.trajectory.at(time + ts);
            control(&self.gains, &TrackingError::between(&predicted, &ahead.pose), ahead.speed, ahead.turn_rate)
        };
        let (v, w, limits) = apply(p.limit_mode, v, w, p.v_max, p.w_max);
        // What acts from this instant: this sample's command, or with a delay the one sent a sample ago (this
        // one acts from the next sample), whatever the master's coupling.
        let (speed, turn_rate) = if p.command_delay_samples == 0 { (v, w) } else { state.in_flight };
        state.in_flight = (v, w);
        state.next_sample += 1;
        let output = ControlOutput {
            time,
            reference,
            estimate,
            wheel_increments,
            error,
            lyapunov: error.lyapunov(self.gains.k2),
            speed,
            turn_rate,
            limits,
            wheel_commands: self.geometry.wheel_speeds(speed, turn_rate),
        };
        (output, state)
    }

    /// Takes the next sample with the cumulative encoder `counts` and advances to the one after.
    pub fn sample(&mut self, counts: EncoderCounts) -> ControlOutput {
        let (output, state) = self.preview(counts);
        self.state = state;
        output
    }
}
