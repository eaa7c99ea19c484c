//! The controller's parameters, their defaults (the paper's values) and their validation.

use crate::ekf::fix::{FixNoise, RangeNoise};
use crate::estimator::{Estimator, OdometrySource};
use crate::law::Gains;
use crate::limits::LimitMode;
use crate::mission::Mission;
use crate::presets::PathPreset;
use crate::trajectory::Trajectory;
use crate::{path::default_eta, path::Path};
use crate::{profile::ProfileLimits, profile::SpeedPlan, profile::SpeedProfile, profile::GRAVITY};
use crate::{spline::Eta3Segment, spline::SplineEnd};
use agv_core::dead_reckoning::OdometryMethod;
use agv_core::kinematics::DriveGeometry;
use agv_core::marker::{Beacon, Marker};
use agv_core::pose::Pose;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

use agv_core::param::{within, ParamError, MAX_COORDINATE, MAX_CURVATURE, MAX_CURVATURE_RATE, MAX_ETA, MAX_HEADING};

/// Every parameter of the sampled controller. `Default` gives the paper's values (section 4.2).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ControllerParams {
    /// Gain k1 of eq. 10 (1/s).
    pub k1: f64,
    /// Gain k2 of eq. 10 (1/m^2).
    pub k2: f64,
    /// Gain k3 of eq. 10 (1/s).
    pub k3: f64,
    /// Nominal wheel radius r (m): both wheels', unless `wheel_radius_right` or `wheel_radius_left` says otherwise.
    pub wheel_radius: f64,
    /// The right wheel's radius r_R (m) as calibrated (for example by `agv calibrate`); `None`: `wheel_radius`.
    pub wheel_radius_right: Option<f64>,
    /// The left wheel's radius r_L (m) as calibrated; `None`: `wheel_radius`.
    pub wheel_radius_left: Option<f64>,
    /// Nominal half track b (m): distance of each drive wheel from the centre C.
    pub half_track: f64,
    /// Sample time Ts (s).
    pub sample_time: f64,
    /// Reference speed v_r (m/s).
    pub reference_speed: f64,
    /// Speed limit v_max (m/s).
    pub v_max: f64,
    /// Turn-rate limit w_max (rad/s).
    pub w_max: f64,
    /// Encoder counts per wheel revolution.
    pub encoder_counts_per_rev: u32,
    /// Start of the path A: pose, curvature (1/m), curvature derivative (1/m^2).
    pub start: SplineEnd,
    /// Goal of the path B.
    pub goal: SplineEnd,
    /// The eta^3 shaping parameters (m) of the path from `start` to `goal`; `None` takes (|AB|, |AB|, 0, 0, 0, 0).
    pub eta: Option<[f64; 6]>,
    /// A named path instead of `start` and `goal`; `None`: the path from `start` to `goal`.
    pub path: Option<PathPreset>,
    /// A path through these waypoints (at least two; each segment with the default eta) instead of `start`
    /// and `goal`; empty: the path from `start` to `goal`.
    pub waypoints: Vec<SplineEnd>,
    /// The odometry's initial estimate of the pose.
    pub initial_estimate: Pose,
    /// Odometry update rule.
    pub odometry_method: OdometryMethod,
    /// How the limits are applied.
    pub limit_mode: LimitMode,
    /// Samples between reading the counts and the command taking effect: 0, the paper's timing (the command
    /// acts from its own sample instant); 1, the command acts one sample later, as in a Jacobi co-simulation
    /// or a master/slave bus that sends it with the next exchange. With 1 the controller predicts its pose one
    /// sample ahead with the command in flight and computes the command for that instant.
    pub command_delay_samples: u32,
    /// How the pose is estimated (see [`crate::estimator`]): `encoders` (the default), `gyrodometry`, `ekf`.
    pub estimator: Estimator,
    /// The gyro's output scale (LSB per deg/s) as the firmware knows it; `None`: the plant's gyro's (in a
    /// scenario), or the ideal grade's 1000 (alone, or in the FMU).
    pub gyro_lsb_per_dps: Option<f64>,
    /// The gyro's output data rate (Hz) as the firmware knows it; `None` as for `gyro_lsb_per_dps` (ideal: 1000).
    pub gyro_output_rate: Option<f64>,
    /// Gyrodometry's threshold (rad/s): over a sample in which the gyro's and the encoders' turn rates differ
    /// by more, the gyro's heading increment is taken. Default 0.01 rad/s, above a count's quantisation of the
    /// encoders' turn rate over Ts (0.004 rad/s at the paper's values).
    pub gyrodometry_threshold: f64,
    /// Time (s) the robot stands still before the path starts when the estimator reads the gyro, measuring its
    /// bias. Default 5 s.
    pub standstill_time: f64,
    /// The EKF's slip noise: variance of a wheel's ground travel against its encoder's, per metre travelled
    /// (m^2/m). Default 1e-5: over the default matrix's floors, the value at which the best configuration (EKF,
    /// damping schedule, ADIS16448 class) passes 100 of 108 cells, against 83 at 1e-7 and 98 at 1e-4
    /// (book/src/estimators.md, "Is the EKF consistent?"). The counts' quantisation is the filter's own state
    /// (see [`crate::ekf`]).
    pub ekf_encoder_noise: f64,
    /// The EKF's along-track slip: variance of C's ground travel against the encoders' mean, common to both
    /// wheels, per metre travelled (m^2/m). It moves the position only, which the gyro cannot see: it widens the
    /// position's covariance and changes no estimate (but a marker's or beacon's fix, which it weighs).
    /// Default 0.
    pub ekf_along_slip_noise: f64,
    /// The EKF's lateral slip: variance of C's sideways travel (the tyres' slip angles, the castor's side
    /// force), per metre travelled (m^2/m); the encoders do not see it. Like the along-track slip it moves the
    /// position only. Default 0.
    pub ekf_lateral_slip_noise: f64,
    /// The EKF's gyro angle random walk (deg/s/sqrt(Hz)); `None`: the gyro's, as the scenario's plant gives it,
    /// else 0 (the ideal grade's).
    pub ekf_gyro_noise_density: Option<f64>,
    /// The EKF's gyro bias random walk (deg/s/sqrt(s)); `None`: the gyro's sigma sqrt(2 / T), from its bias
    /// stability and correlation time, else 0.
    pub ekf_bias_random_walk: Option<f64>,
    /// The EKF's prior standard deviation of the gyro's scale error (fraction); `None`: the gyro's scale error
    /// as its grade gives it, else 0.
    pub ekf_gyro_scale_sigma: Option<f64>,
    /// The EKF's prior standard deviation of the right wheel's radius error against the left's (fraction).
    /// Default 0.005: an uncalibrated pair of polyurethane treads (estimate); after `agv calibrate`, less.
    pub ekf_radius_ratio_sigma: f64,
    /// The EKF's prior standard deviation of the turn's scale error (fraction): the chassis turns (1 + kappa)
    /// times what the encoders' difference says, as the tyres and the castor resist the yaw. Default 0 (not
    /// estimated).
    pub ekf_turn_scale_sigma: f64,
    /// The EKF's random walk of the turn's scale error, per radian the encoders turn (1/sqrt(rad)). Default 0.
    pub ekf_turn_scale_walk: f64,
    /// The EKF's prior standard deviation of the travel's scale error (fraction): C travels (1 + lambda) times
    /// the encoders' mean, as the tyres slip along the track. Encoders and gyro cannot see it; a fix can.
    /// Default 0 (not estimated).
    pub ekf_travel_scale_sigma: f64,
    /// The EKF's slip gate: a sample whose innovation's NIS exceeds it is taken as slip (see [`crate::ekf`]).
    /// Default 6.63, chi-square(1)'s 99 % point.
    pub ekf_slip_gate: f64,
    /// How k2 and k3 are chosen (see [`GainSchedule`]). Default `fixed`.
    pub gain_schedule: GainSchedule,
    /// The heading loop's natural frequency omega_n (rad/s) under the `damping` schedule. Default 2.
    pub natural_frequency: f64,
    /// The heading loop's damping ratio zeta under the `damping` schedule. Default 0.8.
    pub damping_ratio: f64,
    /// How the reference point moves along the path (see [`crate::profile`]): `step` (the paper's, the
    /// default) or `limited`.
    pub speed_profile: SpeedProfile,
    /// Limited profile: largest acceleration along the path (m/s^2). Default 0.15: on a floor of mu 0.2 at
    /// 0.2 m/s it keeps the start's odometry drift under 1 mm (0.25 gives 1.4 mm; see book/src/motion.md), for 1 %
    /// more mission time on the paper's path at the paper's speed.
    pub max_acceleration: f64,
    /// Limited profile: largest deceleration along the path (m/s^2, positive). Default 0.15.
    pub max_deceleration: f64,
    /// Limited profile: largest jerk (m/s^3): the S-curve at start and stop. Default 1.
    pub max_jerk: f64,
    /// Limited profile: largest lateral acceleration v_r^2 |kappa| (m/s^2). Default 0.5.
    pub max_lateral_acceleration: f64,
    /// Limited profile: the floor's friction coefficient the profile is planned for; `None` (the default): no
    /// friction circle, only the bounds above.
    pub design_friction: Option<f64>,
    /// Limited profile with `design_friction`: the share of the friction circle the profile may use,
    /// sqrt(a_t^2 + a_lat^2) <= friction_margin * design_friction * g. Default 0.5.
    pub friction_margin: f64,
    /// Damping schedule with a varying v_r: k2 is scheduled on max(v_r, v_floor), with
    /// v_floor = min(schedule_floor_speed, reference_speed) (m/s). Default 0.02 (see [`GainSchedule`]).
    pub schedule_floor_speed: f64,
    /// The mission: laps of the path and stops on it (see [`crate::mission`]). A scenario's top-level
    /// `[mission]`, not a key of `[controller]`. Default one lap, no stop.
    #[serde(skip)]
    pub mission: Mission,
    /// The EKF's standard deviation of each position coordinate of a marker fix (m): the reader's and the
    /// map's error. `None`: in a scenario, the plant's reader's and the survey's in quadrature; alone, 5e-4.
    pub ekf_marker_position_sigma: Option<f64>,
    /// The EKF's standard deviation of a marker fix's heading (rad); `None` as for the position: alone,
    /// 1.745e-3 (0.1 deg).
    pub ekf_marker_angle_sigma: Option<f64>,
    /// The EKF's gate on a marker fix: a fix whose NIS exceeds it is rejected as an outlier (see
    /// [`crate::ekf::fix`]). Default 11.34, chi-square(3)'s 99 % point.
    pub ekf_marker_gate: f64,
    /// The floor markers as the map gives them: a scenario's top-level `[[markers]]` or `[marker_grid]`, not
    /// a key of `[controller]`. The EKF fuses a reading of a marker on the map; the other estimators ignore
    /// the readings. Default none.
    #[serde(skip)]
    pub marker_map: Vec<Marker>,
    /// The EKF's standard deviation of a beacon range (m); `None`: in a scenario, the plant's receiver's;
    /// alone, 0.01.
    pub ekf_beacon_range_sigma: Option<f64>,
    /// The EKF's gate on a beacon range: a range whose NIS exceeds it is rejected as an echo. Default 6.63,
    /// chi-square(1)'s 99 % point.
    pub ekf_beacon_gate: f64,
    /// The ultrasonic beacons, where they are (a scenario's top-level `[[beacons]]`, at most
    /// [`agv_core::marker::MAX_BEACONS`]), in the order of the receiver's ranges. The EKF fuses the ranges; the
    /// other estimators ignore them. Default none.
    #[serde(skip)]
    pub beacon_map: Vec<Beacon>,
    /// Which encoders the odometry reads: `drive` (the default) or `measuring` (the passive measuring wheels
    /// of `[physics_plant.measuring_wheels]`, with the three values below).
    pub odometry_source: OdometrySource,
    /// The measuring wheels' radius (m) as calibrated. Default 0.03.
    pub measuring_wheel_radius: f64,
    /// The measuring wheels' distance from C along the axle (m). Default 0.17.
    pub measuring_half_track: f64,
    /// The measuring wheels' encoder counts per revolution. Default 8192.
    pub measuring_counts_per_rev: u32,
}

/// How the gains of eq. 10 are chosen.
///
/// Near the path (e1, e2, e3 small, v = v_r) eq. 7 with eq. 10 gives de2/dt = v_r e3 and
/// de3/dt = -k2 v_r e2 - k3 e3, so d2e2/dt2 + k3 de2/dt + k2 v_r^2 e2 = 0: the lateral and heading errors form a
/// second-order loop with omega_n = v_r sqrt(k2) and zeta = k3 / (2 omega_n). The paper's gains give
/// omega_n = 3.2 rad/s and zeta = 0.16 at v_r = 0.05 m/s, zeta = 0.08 at 0.1 m/s.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GainSchedule {
    /// k1, k2, k3 as given.
    #[default]
    Fixed,
    /// k2 and k3 that place the poles of the sampled loop where a continuous loop of `natural_frequency`
    /// omega_n and `damping_ratio` zeta has them after a sample time Ts, at the reference speed v_r.
    ///
    /// The sampled loop, linear about the path, with the command held over Ts and the Euler odometry of eq. 13:
    /// e2[k+1] = e2[k] + Ts v_r e3[k], e3[k+1] = e3[k] - Ts (k2 v_r^2 e2[k] + k3 e3[k]) (the lateral term of
    /// eq. 10 is k2 v_r e2 turn rate, which moves e3 by v_r per unit of it). Its characteristic polynomial is
    /// z^2 - (2 - Ts k3) z + (1 - Ts k3 + Ts^2 v_r^2 k2). The poles asked for, z = exp(s Ts) for the roots s of
    /// s^2 + 2 zeta omega_n s + omega_n^2, have the product r^2 with r = exp(-zeta omega_n Ts) and the sum
    /// 2 r cos(omega_d Ts), omega_d = omega_n sqrt(1 - zeta^2) (2 r cosh(omega_n sqrt(zeta^2 - 1) Ts) when
    /// zeta > 1). Matching the coefficients:
    /// k3 = (2 - sum) / Ts, k2 = (product - 1 + Ts k3) / (v_r^2 Ts^2).
    /// Both are positive for any poles inside the unit circle: Ts^2 v_r^2 k2 = (1 - z1)(1 - z2). The continuous
    /// design k2 = (omega_n / v_r)^2, k3 = 2 zeta omega_n is its limit as Ts goes to 0. At the defaults
    /// (omega_n 2 rad/s, zeta 0.8, Ts 0.1 s) the sampled loop has, by this model, zeta 0.757 and omega_n
    /// 2.17 rad/s under that design, 0.877 and 2.20 under agv 0.1's k3 = 2 zeta omega_n + omega_n^2 Ts, and
    /// 0.8 and 2.0 under this one (k2 v_r^2 = 3.41 s^-2, k3 = 3.08 1/s, for any v_r).
    /// `sim/tests/gain_schedule.rs` measures zeta and omega_n from the response. k1 stays as given: the
    /// tangential error obeys de1/dt = -k1 e1 near the path, a first-order loop with no damping to set.
    ///
    /// With a limited speed profile v_r varies, and k2, which goes as 1 / v_r^2, would grow without bound as v_r
    /// falls to 0 at the start and the stop: the turn rate asked per metre of lateral error, k2 v_r = c / v_r
    /// with c = (1 - z1)(1 - z2) / Ts^2 (near omega_n^2), with it. The rule: schedule on max(v_r, v_floor). At
    /// and above v_floor the loop has the requested omega_n and zeta; below it k2 holds at c / v_floor^2, the
    /// loop's natural frequency falls with v_r (as it must: de2/dt = v_r e3, the lateral error has no authority
    /// at rest), and the turn rate per metre of lateral error stays below c / v_floor.
    /// Under the step profile v_r is the cruise speed whenever R moves, so the gains are the cruise ones.
    Damping,
}

impl GainSchedule {
    /// Integer code of the FMU parameter `gainSchedule`: 0 fixed, 1 damping.
    pub fn code(self) -> i32 {
        match self {
            GainSchedule::Fixed => 0,
            GainSchedule::Damping => 1,
        }
    }

    /// The schedule of an integer code, if it is one.
    pub fn from_code(code: i32) -> Option<Self> {
        [GainSchedule::Fixed, GainSchedule::Damping].into_iter().find(|g| g.code() == code)
    }
}

/// The gyro's noises as the EKF assumes them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EkfGyroNoise {
    /// Angle random walk (deg/s/sqrt(Hz)).
    pub noise_density: f64,
    /// Bias random walk (deg/s/sqrt(s)).
    pub bias_random_walk: f64,
    /// Prior standard deviation of the scale error (fraction).
    pub scale_sigma: f64,
}

/// The ideal gyro grade's output scale (LSB per deg/s) and data rate (Hz): the controller's defaults.
pub const IDEAL_GYRO_SCALE: (f64, f64) = (1000.0, 1000.0);

impl Default for ControllerParams {
    fn default() -> Self {
        let gains = Gains::default();
        ControllerParams {
            k1: gains.k1,
            k2: gains.k2,
            k3: gains.k3,
            wheel_radius: 0.051,
            wheel_radius_right: None,
            wheel_radius_left: None,
            half_track: 0.12,
            sample_time: 0.1,
            reference_speed: 0.05,
            v_max: 0.2,
            w_max: 0.785,
            // 64 counts per motor revolution (x4) behind a 50:1 gearbox (see plant-physics notes).
            encoder_counts_per_rev: 3200,
            start: SplineEnd::straight(Pose::new(0.0, 0.0, 0.0)),
            goal: SplineEnd::straight(Pose::new(1.4, 1.4, PI / 12.0)),
            eta: None,
            path: None,
            waypoints: Vec::new(),
            initial_estimate: Pose::new(0.0, 0.0, 0.0),
            odometry_method: OdometryMethod::Euler,
            limit_mode: LimitMode::Clip,
            command_delay_samples: 0,
            estimator: Estimator::Encoders,
            gyro_lsb_per_dps: None,
            gyro_output_rate: None,
            gyrodometry_threshold: 0.01,
            standstill_time: 5.0,
            ekf_encoder_noise: 1e-5,
            ekf_along_slip_noise: 0.0,
            ekf_lateral_slip_noise: 0.0,
            ekf_gyro_noise_density: None,
            ekf_bias_random_walk: None,
            ekf_gyro_scale_sigma: None,
            ekf_radius_ratio_sigma: 0.005,
            ekf_turn_scale_sigma: 0.0,
            ekf_turn_scale_walk: 0.0,
            ekf_travel_scale_sigma: 0.0,
            ekf_slip_gate: 6.63,
            gain_schedule: GainSchedule::Fixed,
            natural_frequency: 2.0,
            damping_ratio: 0.8,
            speed_profile: SpeedProfile::Step,
            max_acceleration: 0.15,
            max_deceleration: 0.15,
            max_jerk: 1.0,
            max_lateral_acceleration: 0.5,
            design_friction: None,
            friction_margin: 0.5,
            schedule_floor_speed: 0.02,
            mission: Mission::default(),
            ekf_marker_position_sigma: None,
            ekf_marker_angle_sigma: None,
            ekf_marker_gate: 11.34,
            marker_map: Vec::new(),
            ekf_beacon_range_sigma: None,
            ekf_beacon_gate: 6.63,
            beacon_map: Vec::new(),
            odometry_source: OdometrySource::Drive,
            measuring_wheel_radius: 0.03,
            measuring_half_track: 0.17,
            measuring_counts_per_rev: 8192,
        }
    }
}

/// Checks a path end: position, heading, curvature and its derivative in their ranges.
pub fn validate_end(name: &str, end: &SplineEnd) -> Result<(), ParamError> {
    within(&format!("{name}.x"), end.x, -MAX_COORDINATE, MAX_COORDINATE)?;
    within(&format!("{name}.y"), end.y, -MAX_COORDINATE, MAX_COORDINATE)?;
    within(&format!("{name}.theta"), end.theta, -MAX_HEADING, MAX_HEADING)?;
    within(&format!("{name}.curvature"), end.curvature, -MAX_CURVATURE, MAX_CURVATURE)?;
    within(&format!("{name}.curvature_rate"), end.curvature_rate, -MAX_CURVATURE_RATE, MAX_CURVATURE_RATE)
}

impl ControllerParams {
    /// The gains of eq. 10 at the cruise speed, as the gain schedule sets them.
    pub fn gains(&self) -> Gains {
        self.gains_for(self.reference_speed)
    }

    /// The gains of eq. 10 for a reference speed `v_r` (m/s): under the damping schedule k2 is scheduled on
    /// max(v_r, v_floor) (see [`GainSchedule::Damping`]).
    pub fn gains_at(&self, v_r: f64) -> Gains {
        self.gains_for(v_r.max(self.floor_speed()))
    }

    /// Refuses a limited speed profile whose reference cannot reach the end of the path by `stop_time` (s) when
    /// the controller starts at `start_time` (s); the refusal names `stop_name`, the stop time's name where it
    /// comes from (`stop_time` in a scenario, `stopTime` in an FMU's experiment). The step profile is not
    /// checked: stopping it early is how a run is cut short on purpose.
    pub fn check_finishes_by(&self, start_time: f64, stop_time: f64, stop_name: &str) -> Result<(), ParamError> {
        if self.speed_profile != SpeedProfile::Limited {
            return Ok(());
        }
        let finish = start_time + self.path_delay() + self.trajectory()?.duration();
        if finish > stop_time {
            return Err(ParamError::new(
                stop_name,
                format!(
                    "{stop_time} s is before the limited speed profile reaches the end of the path, at {finish:.3} s"
                ),
            ));
        }
        Ok(())
    }

    /// The damping schedule's floor speed v_floor = min(schedule_floor_speed, reference_speed) (m/s): never above
    /// the cruise speed, so that at cruise the loop is the one asked for.
    pub fn floor_speed(&self) -> f64 {
        self.schedule_floor_speed.min(self.reference_speed)
    }

    fn gains_for(&self, speed: f64) -> Gains {
        match self.gain_schedule {
            GainSchedule::Fixed => Gains { k1: self.k1, k2: self.k2, k3: self.k3 },
            GainSchedule::Damping => {
                let (sum, product) = self.sampled_poles();
                let ts = self.sample_time;
                let k3 = (2.0 - sum) / ts;
                Gains { k1: self.k1, k2: (product - 1.0 + ts * k3) / (speed * ts).powi(2), k3 }
            }
        }
    }

    /// The sum and the product (z1 + z2, z1 z2) of the sampled loop's poles that the damping schedule asks for:
    /// z = exp(s Ts) for the roots s of s^2 + 2 zeta omega_n s + omega_n^2 (see [`GainSchedule::Damping`]).
    fn sampled_poles(&self) -> (f64, f64) {
        let (zeta, omega_n, ts) = (self.damping_ratio, self.natural_frequency, self.sample_time);
        let r = (-zeta * omega_n * ts).exp();
        let spread = omega_n * ts * (1.0 - zeta * zeta).abs().sqrt();
        let sum = if zeta < 1.0 { 2.0 * r * spread.cos() } else { 2.0 * r * spread.cosh() };
        (sum, r * r)
    }

    /// The bounds of the limited speed profile.
    pub fn profile_limits(&self) -> ProfileLimits {
        ProfileLimits {
            cruise_speed: self.reference_speed,
            max_acceleration: self.max_acceleration,
            max_deceleration: self.max_deceleration,
            max_jerk: self.max_jerk,
            max_lateral_acceleration: self.max_lateral_acceleration,
            friction_limit: self.design_friction.map(|mu| self.friction_margin * mu * GRAVITY),
        }
    }

    /// The gyro's output scale (LSB per deg/s) and data rate (Hz) as the firmware knows them.
    pub fn gyro_scale(&self) -> (f64, f64) {
        (self.gyro_lsb_per_dps.unwrap_or(IDEAL_GYRO_SCALE.0), self.gyro_output_rate.unwrap_or(IDEAL_GYRO_SCALE.1))
    }

    /// The gyro noises the EKF assumes, `None`s resolved to the ideal grade's (none).
    pub fn ekf_gyro_noise(&self) -> EkfGyroNoise {
        EkfGyroNoise {
            noise_density: self.ekf_gyro_noise_density.unwrap_or(0.0),
            bias_random_walk: self.ekf_bias_random_walk.unwrap_or(0.0),
            scale_sigma: self.ekf_gyro_scale_sigma.unwrap_or(0.0),
        }
    }

    /// Time (s) from t = 0 to the start of the path: the standstill when the estimator reads the gyro.
    pub fn path_delay(&self) -> f64 {
        if self.estimator.uses_gyro() {
            self.standstill_time
        } else {
            0.0
        }
    }

    /// The drive geometry the controller assumes.
    pub fn geometry(&self) -> DriveGeometry {
        DriveGeometry {
            radius_right: self.wheel_radius_right.unwrap_or(self.wheel_radius),
            radius_left: self.wheel_radius_left.unwrap_or(self.wheel_radius),
            half_track: self.half_track,
        }
    }

    /// The geometry and the counts per revolution of the wheels the odometry reads ([`OdometrySource`]).
    pub fn odometry_wheels(&self) -> (DriveGeometry, u32) {
        match self.odometry_source {
            OdometrySource::Drive => (self.geometry(), self.encoder_counts_per_rev),
            OdometrySource::Measuring => (
                DriveGeometry {
                    radius_right: self.measuring_wheel_radius,
                    radius_left: self.measuring_wheel_radius,
                    half_track: self.measuring_half_track,
                },
                self.measuring_counts_per_rev,
            ),
        }
    }

    /// The eta parameters in use.
    pub fn eta_or_default(&self) -> [f64; 6] {
        self.eta.unwrap_or_else(|| default_eta(&self.start.pose(), &self.goal.pose()))
    }

    /// Checks every parameter; the first problem found is returned.
    pub fn validate(&self) -> Result<(), ParamError> {
        // Gains up to 1e9 (the paper's k2 is 4e3); geometry from a 1 mm to a 10 m wheel; sampling from
        // 10 kHz to one sample in 100 s; speeds up to 100 m/s and 1000 rad/s.
        for (name, value, min, max) in [
            ("k1", self.k1, 1e-9, 1e9),
            ("k2", self.k2, 1e-9, 1e9),
            ("k3", self.k3, 1e-9, 1e9),
            ("wheel_radius", self.wheel_radius, 1e-3, 10.0),
            ("wheel_radius_right", self.geometry().radius_right, 1e-3, 10.0),
            ("wheel_radius_left", self.geometry().radius_left, 1e-3, 10.0),
            ("half_track", self.half_track, 1e-3, 10.0),
            ("sample_time", self.sample_time, 1e-4, 100.0),
            ("reference_speed", self.reference_speed, 1e-4, 100.0),
            ("v_max", self.v_max, 1e-6, 100.0),
            ("w_max", self.w_max, 1e-6, 1e3),
            ("gyro_lsb_per_dps", self.gyro_scale().0, 1e-3, 1e5),
            ("gyro_output_rate", self.gyro_scale().1, 1.0, 1e5),
            ("gyrodometry_threshold", self.gyrodometry_threshold, 0.0, 1e3),
            ("standstill_time", self.standstill_time, 0.0, 1e4),
            ("ekf_encoder_noise", self.ekf_encoder_noise, 0.0, 1.0),
            ("ekf_along_slip_noise", self.ekf_along_slip_noise, 0.0, 1.0),
            ("ekf_lateral_slip_noise", self.ekf_lateral_slip_noise, 0.0, 1.0),
            ("ekf_gyro_noise_density", self.ekf_gyro_noise().noise_density, 0.0, 10.0),
            ("ekf_bias_random_walk", self.ekf_gyro_noise().bias_random_walk, 0.0, 10.0),
            ("ekf_gyro_scale_sigma", self.ekf_gyro_noise().scale_sigma, 0.0, 0.5),
            ("ekf_radius_ratio_sigma", self.ekf_radius_ratio_sigma, 0.0, 0.5),
            ("ekf_turn_scale_sigma", self.ekf_turn_scale_sigma, 0.0, 0.5),
            ("ekf_turn_scale_walk", self.ekf_turn_scale_walk, 0.0, 1.0),
            ("ekf_travel_scale_sigma", self.ekf_travel_scale_sigma, 0.0, 0.5),
            ("ekf_slip_gate", self.ekf_slip_gate, 1.0, 1e12),
            ("ekf_marker_position_sigma", self.fix_noise().position, 1e-6, 10.0),
            ("ekf_marker_angle_sigma", self.fix_noise().angle, 1e-6, 10.0),
            ("ekf_marker_gate", self.ekf_marker_gate, 1.0, 1e12),
            ("ekf_beacon_range_sigma", self.range_noise().sigma, 1e-6, 100.0),
            ("ekf_beacon_gate", self.ekf_beacon_gate, 1.0, 1e12),
            ("measuring_wheel_radius", self.measuring_wheel_radius, 1e-3, 1.0),
            ("measuring_half_track", self.measuring_half_track, 1e-2, 5.0),
            ("natural_frequency", self.natural_frequency, 1e-6, 1e3),
            ("damping_ratio", self.damping_ratio, 1e-3, 100.0),
            ("max_acceleration", self.max_acceleration, 1e-4, 100.0),
            ("max_deceleration", self.max_deceleration, 1e-4, 100.0),
            ("max_jerk", self.max_jerk, 1e-3, 1e4),
            ("max_lateral_acceleration", self.max_lateral_acceleration, 1e-4, 100.0),
            ("design_friction", self.design_friction.unwrap_or(1.0), 1e-3, 10.0),
            ("friction_margin", self.friction_margin, 1e-3, 1.0),
            ("schedule_floor_speed", self.schedule_floor_speed, 1e-4, 100.0),
        ] {
            within(name, value, min, max)?;
        }
        agv_core::param::counts_per_rev("encoder_counts_per_rev", self.encoder_counts_per_rev)?;
        agv_core::param::counts_per_rev("measuring_counts_per_rev", self.measuring_counts_per_rev)?;
        if self.command_delay_samples > 1 {
            return Err(ParamError::new(
                "command_delay_samples",
                format!("must be 0 or 1, got {}", self.command_delay_samples),
            ));
        }
        let gains = self.gains();
        for (name, value) in [("k2 (scheduled)", gains.k2), ("k3 (scheduled)", gains.k3)] {
            within(name, value, 1e-9, 1e9)?;
        }
        if self.estimator.uses_gyro() && self.standstill_time > 0.0 && self.standstill_time < self.sample_time {
            return Err(ParamError::new("standstill_time", "must be 0 or at least one sample time"));
        }
        validate_end("start", &self.start)?;
        validate_end("goal", &self.goal)?;
        if self.start.pose().distance(&self.goal.pose()) < 1e-9 {
            return Err(ParamError::new("goal", "must differ from the start position"));
        }
        self.validate_waypoints()?;
        if let Some(eta) = self.eta {
            for (i, e) in eta.iter().enumerate() {
                // eta1 and eta2 are the path speeds at the ends: > 0.
                let min = if i < 2 { 1e-9 } else { -MAX_ETA };
                within(&format!("eta[{i}]"), *e, min, MAX_ETA)?;
            }
        }
        within("initial_estimate.x", self.initial_estimate.x, -MAX_COORDINATE, MAX_COORDINATE)?;
        within("initial_estimate.y", self.initial_estimate.y, -MAX_COORDINATE, MAX_COORDINATE)?;
        within("initial_estimate.theta", self.initial_estimate.theta, -MAX_HEADING, MAX_HEADING)?;
        Ok(())
    }

    /// The waypoints of the path in use: `waypoints`, the preset's, or `[start, goal]`.
    pub fn path_waypoints(&self) -> Vec<SplineEnd> {
        match (self.waypoints.is_empty(), self.path) {
            (false, _) => self.waypoints.clone(),
            (true, Some(preset)) => preset.waypoints(),
            (true, None) => vec![self.start, self.goal],
        }
    }

    /// The end of the path in use: where the robot should stop.
    pub fn path_end(&self) -> Pose {
        self.path_waypoints().last().map_or(self.goal.pose(), SplineEnd::pose)
    }

    fn validate_waypoints(&self) -> Result<(), ParamError> {
        if self.path.is_some() && !self.waypoints.is_empty() {
            return Err(ParamError::new("path", "set either a named path or waypoints, not both"));
        }
        if self.waypoints.len() == 1 {
            return Err(ParamError::new("waypoints", "a path needs at least two waypoints, got 1"));
        }
        for (i, w) in self.waypoints.iter().enumerate() {
            validate_end(&format!("waypoints[{i}]"), w)?;
            if i > 0 && w.pose().distance(&self.waypoints[i - 1].pose()) < 1e-9 {
                return Err(ParamError::new(format!("waypoints[{i}]"), "must differ from the waypoint before it"));
            }
        }
        Ok(())
    }

    /// The EKF's model of a marker fix: its noises (the defaults where unset) and its gate.
    pub fn fix_noise(&self) -> FixNoise {
        FixNoise {
            position: self.ekf_marker_position_sigma.unwrap_or(5e-4),
            angle: self.ekf_marker_angle_sigma.unwrap_or(0.1_f64.to_radians()),
            gate: self.ekf_marker_gate,
        }
    }

    /// The EKF's model of a beacon range: its noise (the default where unset) and its gate.
    pub fn range_noise(&self) -> RangeNoise {
        RangeNoise { sigma: self.ekf_beacon_range_sigma.unwrap_or(0.01), gate: self.ekf_beacon_gate }
    }

    /// Validates and builds the reference trajectory.
    pub fn trajectory(&self) -> Result<Trajectory, ParamError> {
        self.validate()?;
        self.mission.validate()?;
        let path = if self.waypoints.is_empty() && self.path.is_none() && self.mission.laps == 1 {
            let segment = Eta3Segment::new(self.start, self.goal, self.eta_or_default())
                .map_err(|e| ParamError::new("eta", e.to_string()))?;
            Path::single(segment)
        } else {
            let name = if self.waypoints.is_empty() { "path" } else { "waypoints" };
            let route = self.mission.route(&self.path_waypoints())?;
            Path::through(&route, None).map_err(|e| ParamError::new(name, e.to_string()))?
        };
        let trajectory = if self.mission.is_plain() {
            match self.speed_profile {
                SpeedProfile::Step => Trajectory::new(path, self.reference_speed),
                SpeedProfile::Limited => {
                    let plan = SpeedPlan::new(&path, &self.profile_limits()).map_err(refusal)?;
                    Trajectory::planned(path, plan)
                }
            }
        } else {
            self.mission_trajectory(path)?
        };
        check_finite(&trajectory)?;
        Ok(trajectory)
    }

    /// The trajectory of a mission along its route `path`: a leg from each stop to the next, each on its own
    /// profile from rest to rest.
    fn mission_trajectory(&self, path: Path) -> Result<Trajectory, ParamError> {
        let mut legs = self.mission.legs(path.length() / f64::from(self.mission.laps))?;
        if let Some(last) = legs.last_mut() {
            last.to = path.length();
        }
        let plans = match self.speed_profile {
            SpeedProfile::Step => None,
            SpeedProfile::Limited => Some(
                legs.iter()
                    .map(|leg| SpeedPlan::along(&path, leg.from, leg.to, &self.profile_limits()).map_err(refusal))
                    .collect::<Result<Vec<_>, _>>()?,
            ),
        };
        Ok(Trajectory::mission(path, &legs, self.reference_speed, plans))
    }
}

/// A profile that cannot be planned, refused by the parameter that makes it so.
fn refusal(e: crate::profile::ProfileError) -> ParamError {
    ParamError::new(e.parameter(), e.to_string())
}

/// Refuses a path that is not finite everywhere: parameters each in range can still combine into a spline
/// whose length or points overflow, which would otherwise surface as NaN in the middle of a run.
fn check_finite(trajectory: &Trajectory) -> Result<(), ParamError> {
    let duration = trajectory.duration();
    let length = trajectory.path().length();
    if !(duration.is_finite() && length.is_finite() && length > 0.0) {
        return Err(ParamError::new(
            "path",
            format!("its length is {length} m and its duration {duration} s: not a usable path"),
        ));
    }
    const PROBES: usize = 64;
    for k in 0..=PROBES {
        let r = trajectory.at(duration * k as f64 / PROBES as f64);
        if !(r.pose.is_finite() && r.speed.is_finite() && r.turn_rate.is_finite()) {
            return Err(ParamError::new(
                "path",
                format!("its reference is not finite at t = {} s", duration * k as f64 / PROBES as f64),
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_and_bad_values_are_named() {
        assert!(ControllerParams::default().validate().is_ok());
        let bad = ControllerParams { wheel_radius: -0.05, ..Default::default() };
        assert_eq!(bad.validate().unwrap_err().name, "wheel_radius");
        let bad = ControllerParams { sample_time: f64::NAN, ..Default::default() };
        assert_eq!(bad.validate().unwrap_err().name, "sample_time");
        let mut bad = ControllerParams::default();
        bad.goal = bad.start;
        assert_eq!(bad.validate().unwrap_err().name, "goal");
    }

    #[test]
    fn damping_schedule_bounds_the_turn_rate_gain_below_the_floor_speed() {
        let p = ControllerParams { gain_schedule: GainSchedule::Damping, reference_speed: 0.2, ..Default::default() };
        let floor = p.floor_speed();
        assert_eq!(floor, 0.02);
        // Turn rate per metre of lateral error, k2 v_r: c / v_r above the floor, at most c / v_floor below it,
        // and continuous where they meet; c = k2 v_r^2 does not depend on v_r.
        let c = p.gains_at(0.2).k2 * 0.2 * 0.2;
        assert!((c - 3.4118).abs() < 1e-4, "{c}");
        for v_r in [1e-9, 1e-4, 0.01, 0.0199, 0.02, 0.05, 0.2] {
            let gain = p.gains_at(v_r).k2 * v_r;
            assert!(gain <= c / floor * (1.0 + 1e-12), "{v_r}: {gain}");
            if v_r >= floor {
                assert!((gain - c / v_r).abs() < 1e-9 * gain, "{v_r}: {gain}");
            }
        }
        // A cruise speed below the floor takes the floor down with it.
        let slow = ControllerParams { reference_speed: 0.01, ..p };
        assert_eq!(slow.floor_speed(), 0.01);
    }

    #[test]
    fn the_damping_schedule_tends_to_the_continuous_design_as_the_sample_time_shrinks() {
        let p = ControllerParams { gain_schedule: GainSchedule::Damping, sample_time: 1e-5, ..Default::default() };
        let (zeta, omega_n, v_r) = (p.damping_ratio, p.natural_frequency, p.reference_speed);
        let g = p.gains();
        assert!((g.k2 / (omega_n / v_r).powi(2) - 1.0).abs() < 1e-4, "{}", g.k2);
        assert!((g.k3 / (2.0 * zeta * omega_n) - 1.0).abs() < 1e-4, "{}", g.k3);
        // Overdamped and critically damped loops have real poles; their gains are finite and positive.
        for zeta in [1.0, 1.5, 10.0] {
            let g = ControllerParams { damping_ratio: zeta, ..p.clone() }.gains();
            assert!(g.k2 > 0.0 && g.k3 > 0.0 && g.k2.is_finite(), "{zeta}: {g:?}");
        }
    }
}
