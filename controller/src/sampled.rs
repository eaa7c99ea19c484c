//! The sampled controller: once per Ts, encoder counts in, wheel-speed commands out (the paper's Fig. 3).

use crate::ekf::fix::{FixOutcome, RangeOutcome};
use crate::estimator::{Estimator, GyroTrack, OdometrySource};
use crate::fixes;
use crate::odometry::Odometry;
use crate::params::ControllerParams;
use crate::profile::SpeedProfile;
use crate::tracking::TrackingError;
use crate::{ekf, ekf::Innovation};
use crate::{law::control, law::Gains};
use crate::{limits::apply, limits::LimitFlags};
use crate::{trajectory::Reference, trajectory::Trajectory};
use agv_core::counts::{EncoderCounts, Measurements};
use agv_core::dead_reckoning::advance;
use agv_core::dead_reckoning::OdometryMethod;
use agv_core::kinematics::DriveGeometry;
use agv_core::kinematics::WheelSpeeds;
use agv_core::param::ParamError;
use agv_core::pose::Pose;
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
    /// What the estimator holds besides the pose (see [`ekf::FilterState`]): the gyro bias (rad/s), zero for
    /// the encoders; the EKF's scale errors and covariance, zero for the other estimators.
    pub filter: ekf::FilterState,
    /// The EKF's gyro innovation of this sample (rad and rad^2); zero for the other estimators.
    #[serde(default)]
    pub innovation: Innovation,
    /// The EKF's marker fix of this sample: whether a reading came, was fused or rejected, and its NIS.
    #[serde(default)]
    pub fix: FixOutcome,
    /// The EKF's beacon ranges of this sample: whether an epoch came, and how many ranges were fused and
    /// rejected.
    #[serde(default)]
    pub ranges: RangeOutcome,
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
    /// What the gyro estimators keep: the gyro's last sum, the bias, the EKF's covariance.
    #[serde(default)]
    pub gyro: GyroTrack,
}

/// The controller of the paper's Fig. 3: odometry, reference, errors, law, limits and wheel kinematics.
#[derive(Clone, Debug)]
pub struct SampledController {
    params: ControllerParams,
    gains: Gains,
    geometry: DriveGeometry,
    /// The geometry and counts per revolution of the wheels the odometry reads.
    odometry_wheels: (DriveGeometry, u32),
    trajectory: Trajectory,
    /// The EKF's noises, from the parameters once.
    ekf_noise: ekf::EkfNoise,
    state: ControllerState,
}

impl SampledController {
    /// Validates `params` and builds the controller at sample 0.
    pub fn new(params: ControllerParams) -> Result<Self, ParamError> {
        let trajectory = params.trajectory()?;
        let geometry = params.geometry();
        let odometry_wheels = params.odometry_wheels();
        let ekf_noise = ekf_noise(&params, &odometry_wheels);
        // The EKF's priors hold from the first sample; a standstill then measures the bias.
        let filter = if params.estimator == Estimator::Ekf {
            ekf_start(&params, &ekf_noise, 0.0, 0.0)
        } else {
            ekf::FilterState::default()
        };
        Ok(SampledController {
            gains: params.gains(),
            geometry,
            odometry_wheels,
            trajectory,
            ekf_noise,
            state: ControllerState {
                next_sample: 0,
                odometry: Odometry::new(params.initial_estimate),
                in_flight: (0.0, 0.0),
                gyro: GyroTrack { filter, ..GyroTrack::default() },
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

    /// What the next sample would give for the sensors' `measured` values, with the state it would leave,
    /// without taking it. Allocation-free.
    pub fn preview(&self, measured: impl Into<Measurements>) -> (ControlOutput, ControllerState) {
        let measured = measured.into();
        let p = &self.params;
        let mut state = self.state.clone();
        let time = self.sample_instant(state.next_sample);
        let (lsb_per_dps, output_rate) = p.gyro_scale();
        let gyro_turn = state.gyro.turned(measured.gyro, lsb_per_dps, output_rate);
        let delay = p.path_delay();
        // Time along the path: the reference waits at the start while the robot stands for the gyro's bias.
        let on_path = time - delay;
        let wheel_increments = if on_path < -1e-9 * p.sample_time {
            self.stand(&mut state, measured)
        } else {
            if delay > 0.0 && state.gyro.standstill_start.is_some() {
                self.end_standstill(&mut state, measured.gyro, on_path + delay);
            }
            self.estimate(&mut state, measured, gyro_turn, time)
        };
        let estimate = state.odometry.pose;
        let standing = on_path < -1e-9 * p.sample_time;
        let at = |t: f64| {
            let mut reference = self.trajectory.at(t.max(0.0));
            if t < -1e-9 * p.sample_time {
                reference.speed = 0.0;
                reference.turn_rate = 0.0;
            }
            reference
        };
        let reference = at(on_path);
        let error = TrackingError::between(&estimate, &reference.pose);
        let gains = self.gains_at(reference.speed);
        let (v, w) = if standing {
            (0.0, 0.0)
        } else if p.command_delay_samples == 0 {
            control(&gains, &error, reference.speed, reference.turn_rate)
        } else {
            // The command acts from the next sample: aim it at the pose the robot will have then (this
            // estimate moved by the command in flight over Ts) and at the reference there.
            let (v_flight, w_flight) = state.in_flight;
            let ts = p.sample_time;
            let predicted = advance(estimate, v_flight * ts, w_flight * ts, OdometryMethod::ExactArc);
            let ahead = at(on_path + ts);
            let ahead_gains = self.gains_at(ahead.speed);
            control(&ahead_gains, &TrackingError::between(&predicted, &ahead.pose), ahead.speed, ahead.turn_rate)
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
            lyapunov: error.lyapunov(gains.k2),
            speed,
            turn_rate,
            limits,
            wheel_commands: self.geometry.wheel_speeds(speed, turn_rate),
            filter: state.gyro.filter,
            innovation: state.gyro.innovation,
            fix: state.gyro.fix,
            ranges: state.gyro.ranges,
        };
        (output, state)
    }

    /// The gains for the reference speed `v_r` (m/s): the cruise gains under the step profile, scheduled on
    /// v_r under a limited one (see [`crate::params::GainSchedule::Damping`]).
    fn gains_at(&self, v_r: f64) -> Gains {
        match self.params.speed_profile {
            SpeedProfile::Step => self.gains,
            SpeedProfile::Limited => self.params.gains_at(v_r),
        }
    }

    /// A sample of the standstill: the encoders followed (the robot is still), the gyro's sum at its start kept.
    fn stand(&self, state: &mut ControllerState, measured: Measurements) -> WheelSpeeds {
        state.gyro.standstill_start.get_or_insert(measured.gyro);
        state.odometry.increments(self.odometry_counts(&measured), self.odometry_wheels.1)
    }

    /// The end of the standstill after `elapsed` seconds: the bias is the mean rate the gyro read, known to the
    /// variance of its white noise averaged over that time.
    fn end_standstill(&self, state: &mut ControllerState, gyro_sum: i32, elapsed: f64) {
        let p = &self.params;
        let (lsb_per_dps, output_rate) = p.gyro_scale();
        let start = state.gyro.standstill_start.take().unwrap_or(gyro_sum);
        let turned = (f64::from(gyro_sum.wrapping_sub(start)) / (lsb_per_dps * output_rate)).to_radians();
        let density = self.ekf_noise.gyro_noise_density;
        state.gyro.filter = ekf_start(p, &self.ekf_noise, turned / elapsed, density * density / elapsed);
    }

    /// One sample of the estimator in force, on the path, at `time` (s): the wheel-angle increments it read.
    fn estimate(&self, state: &mut ControllerState, measured: Measurements, gyro_turn: f64, time: f64) -> WheelSpeeds {
        let (p, counts) = (&self.params, self.odometry_counts(&measured));
        let (geometry, cpr) = (&self.odometry_wheels.0, self.odometry_wheels.1);
        match p.estimator {
            Estimator::Encoders => state.odometry.update(counts, cpr, geometry, p.odometry_method),
            Estimator::Gyrodometry => {
                let increments = state.odometry.increments(counts, cpr);
                let (ds, encoder_turn) = geometry.body_velocity(increments);
                let gyro_turn = gyro_turn - state.gyro.filter.bias * p.sample_time;
                let differ = (gyro_turn - encoder_turn).abs() > p.gyrodometry_threshold * p.sample_time;
                let turn = if differ { gyro_turn } else { encoder_turn };
                state.odometry.pose = advance(state.odometry.pose, ds, turn, p.odometry_method);
                increments
            }
            Estimator::Ekf => {
                let increments = state.odometry.increments(counts, cpr);
                let before = state.odometry.pose;
                let g = &mut state.gyro;
                g.innovation = ekf::step(
                    &mut state.odometry.pose,
                    &mut g.filter,
                    increments,
                    geometry,
                    gyro_turn,
                    &self.ekf_noise,
                );
                let mut at = fixes::FixSample { params: p, state, time, before };
                let fix = fixes::marker(&mut at, &measured.marker);
                let ranges = fixes::ranges(&mut at, &measured.beacons);
                (state.gyro.fix, state.gyro.ranges) = (fix, ranges);
                increments
            }
        }
    }

    /// The counts of the wheels the odometry reads.
    fn odometry_counts(&self, measured: &Measurements) -> EncoderCounts {
        match self.params.odometry_source {
            OdometrySource::Drive => measured.encoders,
            OdometrySource::Measuring => measured.measuring,
        }
    }

    /// Takes the next sample with the sensors' `measured` values and advances to the one after.
    pub fn sample(&mut self, measured: impl Into<Measurements>) -> ControlOutput {
        let (output, state) = self.preview(measured);
        self.state = state;
        output
    }
}

/// The EKF's noises in SI units (rad, not deg), each from its parameter (see [`ekf::EkfNoise`]).
fn ekf_noise(params: &ControllerParams, (geometry, counts_per_rev): &(DriveGeometry, u32)) -> ekf::EkfNoise {
    let (lsb_per_dps, output_rate) = params.gyro_scale();
    let gyro = params.ekf_gyro_noise();
    ekf::EkfNoise {
        encoder_noise: params.ekf_encoder_noise,
        along_slip_noise: params.ekf_along_slip_noise,
        lateral_slip_noise: params.ekf_lateral_slip_noise,
        // One encoder count's travel (m), at the mean radius.
        count_travel: std::f64::consts::TAU * geometry.mean_radius() / f64::from(*counts_per_rev),
        gyro_noise_density: gyro.noise_density.to_radians(),
        gyro_word_angle: (1.0 / (lsb_per_dps * output_rate)).to_radians(),
        gyro_words_per_sample: output_rate * params.sample_time,
        bias_random_walk: gyro.bias_random_walk.to_radians(),
        turn_scale_walk: params.ekf_turn_scale_walk,
        sample_time: params.sample_time,
        slip_gate: params.ekf_slip_gate,
    }
}

/// The EKF at the start of the path, the bias `bias` (rad/s) known to `bias_variance` (rad^2/s^2): without a
/// standstill, 0 and known, as the firmware has no other figure for it.
fn ekf_start(params: &ControllerParams, noise: &ekf::EkfNoise, bias: f64, bias_variance: f64) -> ekf::FilterState {
    let priors = ekf::Priors {
        scale_variance: params.ekf_gyro_noise().scale_sigma.powi(2),
        radius_variance: params.ekf_radius_ratio_sigma.powi(2),
        turn_scale_variance: params.ekf_turn_scale_sigma.powi(2),
        travel_scale_variance: params.ekf_travel_scale_sigma.powi(2),
    };
    ekf::FilterState::start(bias, bias_variance, priors, noise.count_travel)
}
