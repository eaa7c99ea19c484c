//! AgvController: the paper's sampled controller (`agv_controller::SampledController`) as a Co-Simulation model.
//!
//! It samples at startTime + k Ts. At a communication point that is a sample instant, its outputs are those
//! of that sample, computed from the encoder counts set at that point (direct feedthrough); between sample
//! instants they hold the last sample's values. A doStep takes every sample instant in [t, t + h), using the
//! inputs set at t for instants after t.

use agv_controller::ekf::{BIAS, RADIUS_RATIO, SCALE, THETA, TRAVEL_SCALE, TURN_SCALE, X, Y};
use agv_controller::estimator::{Estimator, OdometrySource};
use agv_controller::profile::SpeedProfile;
use agv_controller::sampled::ControllerState;
use agv_controller::{limits::LimitFlags, limits::LimitMode};
use agv_controller::{params::GainSchedule, params::IDEAL_GYRO_SCALE};
use agv_controller::{ControlOutput, ControllerParams, SampledController};
use agv_core::counts::Measurements;
use agv_core::dead_reckoning::OdometryMethod;
use agv_core::param::ParamError;
use agv_fmi::model::{Model, ModelInfo, StepTooLong};
use agv_fmi::row::Row;
use agv_fmi::variable::{Value, VarType, Variability};
use agv_fmi::{count_parameter, option_parameter, optional_parameter, real_output, real_parameter};
use agv_fmu_floor::{floor_rows, range_or_zero, zero_as_none, FloorLayout, FLOOR_ROW_COUNT};
use std::sync::LazyLock;

/// What the EKF's gyro innovation is computed from at a sample instant: the odometry's and the gyro's
/// readings (the absolute fixes come after it).
const GYRO_FEEDTHROUGH: &[&str] = &["encoderLeft", "encoderRight", "gyroCounts", "measuringLeft", "measuringRight"];

/// Outputs computed from the sensor readings set at a sample instant.
const FEEDTHROUGH: &[&str] = &[
    "encoderLeft",
    "encoderRight",
    "gyroCounts",
    "markerCount",
    "markerId",
    "markerX",
    "markerY",
    "markerTheta",
    "markerCapturedAt",
    "beaconEpoch",
    "beaconCapturedAt",
    "beaconRange1",
    "beaconRange2",
    "beaconRange3",
    "beaconRange4",
    "beaconRange5",
    "beaconRange6",
    "beaconRange7",
    "beaconRange8",
    "measuringLeft",
    "measuringRight",
];

/// Most samples one doStep takes: a longer step is refused rather than left to run for minutes.
const MAX_SAMPLES_PER_STEP: f64 = 5e5;

/// An eta^3 shaping parameter: element `$i` of `eta`, whose default is the controller's own (|AB|, |AB|, 0...).
macro_rules! eta {
    ($name:literal, $i:literal, $description:literal) => {
        Row::parameter(
            $name,
            VarType::Real,
            "m",
            $description,
            concat!("eta[", $i, "]"),
            &|p| Value::Real(p.eta_or_default()[$i]),
            &|p, v| {
                let mut eta = p.eta_or_default();
                eta[$i] = v.real();
                p.eta = Some(eta);
                Ok(())
            },
        )
    };
}

/// An output row of element (i, j) of the EKF's covariance; setting it sets both halves of the symmetric matrix.
macro_rules! covariance {
    ($name:literal, $i:expr, $j:expr, $unit:literal, $description:literal) => {
        Row::output(
            $name,
            VarType::Real,
            Variability::Discrete,
            $unit,
            // The slip gate inflates the noise on the gyro's value: the covariance depends on all the readings.
            FEEDTHROUGH,
            $description,
            &|o| Value::Real(o.filter.covariance[$i][$j]),
            Some(&|o, v| {
                o.filter.covariance[$i][$j] = v.real();
                o.filter.covariance[$j][$i] = v.real();
            }),
        )
    };
}

/// AgvController's parameters: the controller's and the floor's markers and beacons, its map. It reads as the
/// controller's parameters.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ControllerSetup {
    /// The controller's parameters.
    pub params: ControllerParams,
    /// The marker grid and the beacons, as the map gives them.
    pub floor: FloorLayout,
}

agv_fmi::reads_as!(ControllerSetup => params: ControllerParams);

impl ControllerSetup {
    /// The controller's parameters with the floor as its map. Refuses a bad floor by its key.
    pub fn controller_params(&self) -> Result<ControllerParams, ParamError> {
        self.floor.validate().map_err(|e| e.under("floor"))?;
        Ok(ControllerParams {
            marker_map: self.floor.markers(),
            beacon_map: self.floor.beacons(),
            ..self.params.clone()
        })
    }
}

/// An Integer input row of a count held as `u32` or `i32` at a dotted path of the readings.
macro_rules! count_input {
    ($name:literal, $head:ident $(. $tail:ident)*, $description:literal) => {
        Row::input(
            $name,
            VarType::Integer,
            "",
            $description,
            &|c| Value::Integer(c.$head $(.$tail)* as i32),
            &|c, v| c.$head $(.$tail)* = v.integer() as _,
        )
    };
}

/// A Real input row at a dotted path of the readings.
macro_rules! real_input {
    ($name:literal, $unit:literal, $head:ident $(. $tail:ident)*, $description:literal) => {
        Row::input(
            $name,
            VarType::Real,
            $unit,
            $description,
            &|c| Value::Real(c.$head $(.$tail)*),
            &|c, v| c.$head $(.$tail)* = v.real(),
        )
    };
}

/// The input row of beacon `$slot`'s range (from 0): 0 for none.
macro_rules! range_input {
    ($name:literal, $slot:literal) => {
        Row::input(
            $name,
            VarType::Real,
            "m",
            concat!("The range to beacon ", $slot, " + 1 at the latest epoch, 0 for none: AgvPlant's of that name"),
            &|c| Value::Real(range_or_zero(c.beacons.ranges[$slot])),
            &|c, v| c.beacons.ranges[$slot] = zero_as_none(v.real()),
        )
    };
}

/// A row of AgvController's table.
type ControllerRow = Row<ControllerSetup, Measurements, ControlOutput>;

/// The variable table of AgvController, in value-reference order: the rows of earlier releases, the floor's
/// (its map), then the fixes'.
pub static ROWS: LazyLock<Vec<ControllerRow>> = LazyLock::new(|| [TABLE, &FLOOR[..], FIXES].concat());

/// The floor's markers and beacons, written once for both models.
static FLOOR: [ControllerRow; FLOOR_ROW_COUNT] = floor_rows!();

/// The absolute fixes and the measuring wheels: their readings and the EKF's model of them.
static FIXES: &[ControllerRow] = &[
    count_input!("markerCount", marker.count, "Marker readings so far, AgvPlant's: a new count is a new reading"),
    count_input!("markerId", marker.id, "The id of the latest marker read (on the map: markerGrid*)"),
    real_input!("markerX", "m", marker.relative.x, "The reader's x in the latest marker's frame"),
    real_input!("markerY", "m", marker.relative.y, "The reader's y in the latest marker's frame"),
    real_input!("markerTheta", "rad", marker.relative.theta, "The reader's heading in the latest marker's frame"),
    real_input!("markerCapturedAt", "s", marker.captured_at, "When the latest marker reading was taken"),
    count_input!("beaconEpoch", beacons.count, "Beacon epochs so far, AgvPlant's: a new count is a new epoch"),
    real_input!("beaconCapturedAt", "s", beacons.captured_at, "When the latest epoch's pulses were sent"),
    range_input!("beaconRange1", 0),
    range_input!("beaconRange2", 1),
    range_input!("beaconRange3", 2),
    range_input!("beaconRange4", 3),
    range_input!("beaconRange5", 4),
    range_input!("beaconRange6", 5),
    range_input!("beaconRange7", 6),
    range_input!("beaconRange8", 7),
    count_input!("measuringLeft", measuring.left, "Cumulative left measuring-wheel encoder count (wraps around)"),
    count_input!("measuringRight", measuring.right, "Cumulative right measuring-wheel encoder count (wraps around)"),
    option_parameter!(
        "odometrySource",
        odometry_source,
        OdometrySource,
        "0 or 1",
        "Encoders the odometry reads: 0 the drive wheels' (encoderLeft, encoderRight), 1 the measuring wheels' \
        (measuringLeft, measuringRight)"
    ),
    real_parameter!("measuringWheelRadius", measuring_wheel_radius, "m", "Measuring wheels' radius as calibrated"),
    real_parameter!(
        "measuringHalfTrack",
        measuring_half_track,
        "m",
        "Measuring wheels' distance from C along the axle"
    ),
    count_parameter!(
        "measuringCountsPerRev",
        measuring_counts_per_rev,
        u32,
        "> 0",
        "Measuring wheels' encoder counts per revolution"
    ),
    optional_parameter!(
        "ekfMarkerPositionSigma",
        ekf_marker_position_sigma,
        "m",
        |p| p.fix_noise().position,
        "EKF: standard deviation of each position coordinate of a marker fix (the reader's and the survey's)",
    ),
    optional_parameter!(
        "ekfMarkerAngleSigma",
        ekf_marker_angle_sigma,
        "rad",
        |p| p.fix_noise().angle,
        "EKF: standard deviation of a marker fix's heading",
    ),
    real_parameter!(
        "ekfMarkerGate",
        ekf_marker_gate,
        "",
        "EKF: NIS above which a marker fix is rejected as an outlier (11.34: chi-square(3)'s 99 % point)"
    ),
    optional_parameter!(
        "ekfBeaconRangeSigma",
        ekf_beacon_range_sigma,
        "m",
        |p| p.range_noise().sigma,
        "EKF: standard deviation of a beacon range",
    ),
    real_parameter!(
        "ekfBeaconGate",
        ekf_beacon_gate,
        "",
        "EKF: NIS above which a beacon range is rejected as an echo (6.63: chi-square(1)'s 99 % point)"
    ),
    // C's slip that the encoders do not see: after every earlier row, whose value references stay.
    real_parameter!(
        "ekfAlongSlipNoise",
        ekf_along_slip_noise,
        "m",
        "EKF: along-track slip common to both wheels, the variance of C's travel per metre travelled (m2/m)"
    ),
    real_parameter!(
        "ekfLateralSlipNoise",
        ekf_lateral_slip_noise,
        "m",
        "EKF: lateral slip, the variance of C's sideways travel per metre travelled (m2/m)"
    ),
    // The turn's and the travel's scale errors: after every earlier row, whose value references stay.
    real_parameter!(
        "ekfTurnScaleSigma",
        ekf_turn_scale_sigma,
        "",
        "EKF: prior standard deviation of the turn's scale error, the chassis' turn against the encoders' (fraction)"
    ),
    real_parameter!(
        "ekfTurnScaleWalk",
        ekf_turn_scale_walk,
        "",
        "EKF: random walk of the turn's scale error per radian the encoders turn (1/sqrt(rad))"
    ),
    real_parameter!(
        "ekfTravelScaleSigma",
        ekf_travel_scale_sigma,
        "",
        "EKF: prior standard deviation of the travel's scale error, C's travel against the encoders' (fraction)"
    ),
    real_output!(
        "turnScaleError",
        Discrete,
        "",
        FEEDTHROUGH,
        filter.turn_scale,
        "EKF: the turn's scale error as estimated (the chassis turns 1 + this times the encoders' turn)"
    ),
    covariance!("varianceTurnScale", TURN_SCALE, TURN_SCALE, "", "EKF covariance of the turn's scale error"),
    real_output!(
        "travelScaleError",
        Discrete,
        "",
        FEEDTHROUGH,
        filter.travel_scale,
        "EKF: the travel's scale error as estimated (C travels 1 + this times the encoders' mean)"
    ),
    covariance!("varianceTravelScale", TRAVEL_SCALE, TRAVEL_SCALE, "", "EKF covariance of the travel's scale error"),
];

/// The rows of earlier releases, whose value references stay.
static TABLE: &[ControllerRow] = &[
    real_parameter!("k1", k1, "1/s", "Gain k1 of the control law (eq. 10): tangential error to speed"),
    real_parameter!("k2", k2, "1/m2", "Gain k2 of the control law (eq. 10): lateral error times vr to turn rate"),
    real_parameter!("k3", k3, "1/s", "Gain k3 of the control law (eq. 10): heading error to turn rate"),
    real_parameter!("wheelRadius", wheel_radius, "m", "Nominal wheel radius r (eq. 4, 11, 12)"),
    real_parameter!(
        "halfTrack",
        half_track,
        "m",
        "Nominal half track b: distance of each drive wheel from C (eq. 4, 12)"
    ),
    real_parameter!(
        "sampleTime",
        sample_time,
        "s",
        "Sample time Ts of the controller and odometry (eq. 13); samples at startTime + k Ts"
    ),
    real_parameter!(
        "referenceSpeed",
        reference_speed,
        "m/s",
        "Speed vr of the reference point along the path (eq. \
        5): constant with speedProfile 0, the cruise speed of the limited profile with 1"
    ),
    real_parameter!("vMax", v_max, "m/s", "Limit on |v|"),
    real_parameter!("wMax", w_max, "rad/s", "Limit on |w|"),
    count_parameter!(
        "encoderCountsPerRev",
        encoder_counts_per_rev,
        u32,
        "> 0",
        "Encoder counts per wheel revolution (eq. 11, 12)"
    ),
    real_parameter!("startX", start.x, "m", "Path start A, x"),
    real_parameter!("startY", start.y, "m", "Path start A, y"),
    real_parameter!("startTheta", start.theta, "rad", "Path start A, heading"),
    real_parameter!("goalX", goal.x, "m", "Path goal B, x"),
    real_parameter!("goalY", goal.y, "m", "Path goal B, y"),
    real_parameter!("goalTheta", goal.theta, "rad", "Path goal B, heading"),
    eta!("eta1", 0, "eta^3-spline shape: path speed |p'| at A (> 0; default |AB| of the default poses)"),
    eta!("eta2", 1, "eta^3-spline shape: path speed |p'| at B (> 0; default |AB| of the default poses)"),
    eta!("eta3", 2, "eta^3-spline shape: tangential p'' at A"),
    eta!("eta4", 3, "eta^3-spline shape: tangential p'' at B"),
    eta!("eta5", 4, "eta^3-spline shape: tangential p''' at A"),
    eta!("eta6", 5, "eta^3-spline shape: tangential p''' at B"),
    real_parameter!("startCurvature", start.curvature, "1/m", "Path curvature at A"),
    real_parameter!("goalCurvature", goal.curvature, "1/m", "Path curvature at B"),
    real_parameter!("startCurvatureRate", start.curvature_rate, "1/m2", "Path curvature derivative dkappa/ds at A"),
    real_parameter!("goalCurvatureRate", goal.curvature_rate, "1/m2", "Path curvature derivative dkappa/ds at B"),
    real_parameter!("initialX", initial_estimate.x, "m", "Initial pose estimate of the odometry, x (eq. 13)"),
    real_parameter!("initialY", initial_estimate.y, "m", "Initial pose estimate of the odometry, y (eq. 13)"),
    real_parameter!(
        "initialTheta",
        initial_estimate.theta,
        "rad",
        "Initial pose estimate of the odometry, heading (eq. 13)"
    ),
    option_parameter!(
        "odometryMethod",
        odometry_method,
        OdometryMethod,
        "0, 1 or 2",
        "Odometry update: 0 Euler (eq. 13), 1 midpoint, 2 exact arc"
    ),
    option_parameter!(
        "limitMode",
        limit_mode,
        LimitMode,
        "0 or 1",
        "Limits: 0 clip v and w each, 1 scale (v, w) together (keeps w/v)"
    ),
    Row::input(
        "encoderLeft",
        VarType::Integer,
        "",
        "Cumulative encoder count of the left wheel (wraps around)",
        &|c| Value::Integer(c.encoders.left),
        &|c, v| c.encoders.left = v.integer(),
    ),
    Row::input(
        "encoderRight",
        VarType::Integer,
        "",
        "Cumulative encoder count of the right wheel (wraps around)",
        &|c| Value::Integer(c.encoders.right),
        &|c, v| c.encoders.right = v.integer(),
    ),
    real_output!(
        "wheelSpeedRightCmd",
        Discrete,
        "rad/s",
        FEEDTHROUGH,
        wheel_commands.right,
        "Right wheel speed command, (v + b w) / r (eq. 4)"
    ),
    real_output!(
        "wheelSpeedLeftCmd",
        Discrete,
        "rad/s",
        FEEDTHROUGH,
        wheel_commands.left,
        "Left wheel speed command, (v - b w) / r (eq. 4)"
    ),
    real_output!("vCmd", Discrete, "m/s", FEEDTHROUGH, speed, "Speed command v after the limits (eq. 10)"),
    real_output!("wCmd", Discrete, "rad/s", FEEDTHROUGH, turn_rate, "Turn-rate command w after the limits (eq. 10)"),
    real_output!("xEst", Discrete, "m", FEEDTHROUGH, estimate.x, "Odometry estimate x (eq. 13)"),
    real_output!("yEst", Discrete, "m", FEEDTHROUGH, estimate.y, "Odometry estimate y (eq. 13)"),
    real_output!(
        "thetaEst",
        Discrete,
        "rad",
        FEEDTHROUGH,
        estimate.theta,
        "Odometry estimate of the heading, unwrapped (eq. 13)"
    ),
    real_output!("refX", Discrete, "m", &[], reference.pose.x, "Reference point R, x (eq. 5)"),
    real_output!("refY", Discrete, "m", &[], reference.pose.y, "Reference point R, y (eq. 5)"),
    real_output!(
        "refTheta",
        Discrete,
        "rad",
        &[],
        reference.pose.theta,
        "Reference heading theta_r: the path tangent (eq. 5)"
    ),
    real_output!(
        "refV",
        Discrete,
        "m/s",
        &[],
        reference.speed,
        "Reference speed vr; 0 once the goal is reached (eq. 5)"
    ),
    real_output!(
        "refW",
        Discrete,
        "rad/s",
        &[],
        reference.turn_rate,
        "Reference turn rate wr = curvature * vr (eq. 5)"
    ),
    real_output!("e1", Discrete, "m", FEEDTHROUGH, error.tangential, "Tangential tracking error (eq. 6)"),
    real_output!("e2", Discrete, "m", FEEDTHROUGH, error.lateral, "Lateral tracking error (eq. 6)"),
    real_output!(
        "e3",
        Discrete,
        "rad",
        FEEDTHROUGH,
        error.heading,
        "Heading tracking error, wrapped to (-pi, pi] (eq. 6)"
    ),
    real_output!("lyapunov", Discrete, "m2", FEEDTHROUGH, lyapunov, "Lyapunov function V (eq. 8)"),
    Row::output(
        "limitActive",
        VarType::Boolean,
        Variability::Discrete,
        "",
        FEEDTHROUGH,
        "True when |v| > vMax or |w| > wMax before the limits",
        &|o| Value::Boolean(o.limits.any()),
        Some(&|o, v| {
            // The FMU tells only whether either limit was active.
            o.limits = LimitFlags { speed: v.boolean(), turn_rate: v.boolean() }
        }),
    ),
    Row::output(
        "finished",
        VarType::Boolean,
        Variability::Discrete,
        "",
        &[],
        "True once the reference has reached the goal",
        &|o| Value::Boolean(o.reference.finished),
        Some(&|o, v| o.reference.finished = v.boolean()),
    ),
    // Last, so that the value references of the variables before it stay those of earlier releases.
    count_parameter!(
        "commandDelaySamples",
        command_delay_samples,
        u32,
        "0 or 1",
        "Samples before a command acts: 0 \
        the paper's timing; 1 it acts from the next sample (a Jacobi master, a bus), and the controller aims it at its \
        pose predicted one sample ahead: outputs then no longer change with the counts set at that point"
    ),
    // The gyro, the estimators and the gain schedule: after the rows above, whose value references stay.
    Row::input(
        "gyroCounts",
        VarType::Integer,
        "",
        "The gyro's running sum of output words (LSB, wraps around): AgvPlant's gyroCounts",
        &|c| Value::Integer(c.gyro),
        &|c, v| c.gyro = v.integer(),
    ),
    option_parameter!(
        "estimator",
        estimator,
        Estimator,
        "0, 1 or 2",
        "Pose estimator: 0 encoders (eq. 11-13), 1 \
        gyrodometry (Borenstein and Feng 1996), 2 EKF over (x, y, theta, gyro bias and scale error, the counts' \
        quantisation)"
    ),
    optional_parameter!(
        "gyroLsbPerDps",
        gyro_lsb_per_dps,
        "",
        |p| p.gyro_lsb_per_dps.unwrap_or(IDEAL_GYRO_SCALE.0),
        "The gyro's output scale (LSB per deg/s), as AgvPlant's gyroLsbPerDps",
    ),
    optional_parameter!(
        "gyroOutputRate",
        gyro_output_rate,
        "Hz",
        |p| p.gyro_output_rate.unwrap_or(IDEAL_GYRO_SCALE.1),
        "The gyro's output data rate, as AgvPlant's gyroOutputRate",
    ),
    real_parameter!(
        "gyrodometryThreshold",
        gyrodometry_threshold,
        "rad/s",
        "Gyrodometry: the gyro's heading \
        increment replaces the encoders' over a sample in which their turn rates differ by more"
    ),
    real_parameter!(
        "standstillTime",
        standstill_time,
        "s",
        "Time the robot stands before the path when the estimator reads the gyro, measuring its bias"
    ),
    real_parameter!(
        "ekfEncoderNoise",
        ekf_encoder_noise,
        "m",
        "EKF: slip, the variance of a wheel's ground travel against its encoder's per metre travelled (m2/m)"
    ),
    optional_parameter!(
        "ekfGyroNoiseDensity",
        ekf_gyro_noise_density,
        "",
        |p| p.ekf_gyro_noise().noise_density,
        "EKF: the gyro's angle random walk (deg/s/sqrt(Hz)), as AgvPlant's gyroNoiseDensity",
    ),
    optional_parameter!(
        "ekfBiasRandomWalk",
        ekf_bias_random_walk,
        "",
        |p| p.ekf_gyro_noise().bias_random_walk,
        "EKF: the gyro bias's random walk (deg/s/sqrt(s)): AgvPlant's gyroBiasInstability / 0.6174 * sqrt(2 / \
        gyroBiasCorrelationTime)",
    ),
    option_parameter!(
        "gainSchedule",
        gain_schedule,
        GainSchedule,
        "0 or 1",
        "Gains: 0 k1, k2, k3 as given; 1 \
        damping: k2 and k3 that place the sampled loop's poles at naturalFrequency and dampingRatio"
    ),
    real_parameter!(
        "naturalFrequency",
        natural_frequency,
        "rad/s",
        "Damping schedule: natural frequency of the lateral-heading loop"
    ),
    real_parameter!("dampingRatio", damping_ratio, "", "Damping schedule: damping ratio of the lateral-heading loop"),
    real_output!(
        "gyroBias",
        Discrete,
        "rad/s",
        FEEDTHROUGH,
        filter.bias,
        "The estimator's gyro bias: from the standstill, then the EKF's"
    ),
    covariance!("varianceX", X, X, "m2", "EKF covariance of x"),
    covariance!("varianceY", Y, Y, "m2", "EKF covariance of y"),
    covariance!("varianceTheta", THETA, THETA, "rad2", "EKF covariance of theta"),
    covariance!("varianceBias", BIAS, BIAS, "rad2/s2", "EKF covariance of the gyro bias"),
    // Calibrated wheel radii (for example from agv calibrate): after the rows above, whose value references stay.
    optional_parameter!(
        "wheelRadiusRight",
        wheel_radius_right,
        "m",
        |p| p.geometry().radius_right,
        "Right wheel radius r_R as calibrated (start: wheelRadius's default; set, it overrides wheelRadius for the \
        right wheel)",
    ),
    optional_parameter!(
        "wheelRadiusLeft",
        wheel_radius_left,
        "m",
        |p| p.geometry().radius_left,
        "Left wheel radius r_L as calibrated (start: wheelRadius's default; set, it overrides wheelRadius for the \
        left wheel)",
    ),
    // The speed profile: after the rows above, whose value references stay.
    option_parameter!(
        "speedProfile",
        speed_profile,
        SpeedProfile,
        "0 or 1",
        "Speed profile along the path: 0 step \
        (the paper's: vr steps to referenceSpeed and back to 0), 1 limited in acceleration, jerk, lateral acceleration \
        and, with designFriction, the friction circle"
    ),
    real_parameter!(
        "maxAcceleration",
        max_acceleration,
        "m/s2",
        "Limited profile: largest acceleration along the path"
    ),
    real_parameter!(
        "maxDeceleration",
        max_deceleration,
        "m/s2",
        "Limited profile: largest deceleration along the path (positive)"
    ),
    real_parameter!("maxJerk", max_jerk, "m/s3", "Limited profile: largest jerk (the S-curve at start and stop)"),
    real_parameter!(
        "maxLateralAcceleration",
        max_lateral_acceleration,
        "m/s2",
        "Limited profile: largest lateral acceleration vr^2 |curvature|"
    ),
    Row::parameter(
        "designFriction",
        VarType::Real,
        "",
        "Limited profile: the floor friction coefficient the profile \
        is planned for (friction circle of radius frictionMargin designFriction g); 0: \
        none",
        "design_friction",
        &|p| Value::Real(p.design_friction.unwrap_or(0.0)),
        &|p, v| {
            p.design_friction = (v.real() != 0.0).then_some(v.real());
            Ok(())
        },
    ),
    real_parameter!(
        "frictionMargin",
        friction_margin,
        "",
        "Limited profile with designFriction: the share of the friction circle the profile may use"
    ),
    real_parameter!(
        "scheduleFloorSpeed",
        schedule_floor_speed,
        "m/s",
        "Damping schedule with the limited profile: k2 is scheduled on max(vr, min(scheduleFloorSpeed, referenceSpeed))"
    ),
    // The EKF's consistency: the pose covariance's off-diagonal elements (with the variances above, the whole
    // block a NEES needs) and the gyro innovation with its variance (a NIS).
    covariance!("covarianceXY", X, Y, "m2", "EKF covariance of x and y"),
    covariance!("covarianceXTheta", X, THETA, "m.rad", "EKF covariance of x and theta"),
    covariance!("covarianceYTheta", Y, THETA, "m.rad", "EKF covariance of y and theta"),
    real_output!(
        "gyroInnovation",
        Discrete,
        "rad",
        GYRO_FEEDTHROUGH,
        innovation.value,
        "EKF: the gyro's angle over the sample minus the predicted one (0 for the other estimators)"
    ),
    real_output!(
        "gyroInnovationVariance",
        Discrete,
        "rad2",
        GYRO_FEEDTHROUGH,
        innovation.variance,
        "EKF: the variance the filter expects of gyroInnovation; their NIS is gyroInnovation^2 / gyroInnovationVariance"
    ),
    // The EKF's gyro scale and slip gate: after the rows above, whose value references stay.
    optional_parameter!(
        "ekfGyroScaleSigma",
        ekf_gyro_scale_sigma,
        "",
        |p| p.ekf_gyro_noise().scale_sigma,
        "EKF: prior standard deviation of the gyro's scale error (fraction), as AgvPlant's |gyroScaleError|",
    ),
    real_parameter!(
        "ekfSlipGate",
        ekf_slip_gate,
        "",
        "EKF: NIS above which a sample is taken as slip and its slip noise inflated (6.63: chi-square(1)'s 99 % point)"
    ),
    real_output!(
        "gyroScaleError",
        Discrete,
        "",
        FEEDTHROUGH,
        filter.scale,
        "EKF: the gyro's scale error as estimated (the gyro reads 1 + this times the rate)"
    ),
    covariance!("varianceScale", SCALE, SCALE, "", "EKF covariance of the gyro scale error"),
    real_parameter!(
        "ekfRadiusRatioSigma",
        ekf_radius_ratio_sigma,
        "",
        "EKF: prior standard deviation of the right wheel's radius error against the left's (fraction)"
    ),
    real_output!(
        "radiusRatioError",
        Discrete,
        "",
        FEEDTHROUGH,
        filter.radius_ratio,
        "EKF: the right wheel's radius error against the left's as estimated (fraction)"
    ),
    covariance!("varianceRadiusRatio", RADIUS_RATIO, RADIUS_RATIO, "", "EKF covariance of the radius ratio error"),
    Row::output(
        "slipGated",
        VarType::Boolean,
        Variability::Discrete,
        "",
        GYRO_FEEDTHROUGH,
        "EKF: true when the sample's innovation failed the slip gate",
        &|o| Value::Boolean(o.innovation.slip_gated),
        Some(&|o, v| o.innovation.slip_gated = v.boolean()),
    ),
];

fn default_experiment() -> (f64, f64, f64) {
    let params = ControllerParams::default();
    let duration = params.trajectory().map(|t| t.duration()).unwrap_or(0.0);
    (0.0, params.path_delay() + duration + 5.0, params.sample_time)
}

/// Facts about AgvController.
pub static INFO: LazyLock<ModelInfo> = LazyLock::new(|| {
    ModelInfo::new::<ControllerModel>(
        "Lyapunov trajectory-tracking controller of a differential-drive AGV (eta^3 path, eq. 10, odometry eq. 13)",
        default_experiment,
        DOCUMENTATION,
    )
});

/// Paragraphs of the documentation page.
const DOCUMENTATION: &[&str] = &[
    "Inputs: cumulative encoder counts of both wheels and the gyro's running sum of output words; with the EKF, \
            the marker reader's and the beacon receiver's readings and the measuring wheels' counts, as AgvPlant \
            outputs them under the same names. Outputs: wheel-speed commands (eq. 4) and the controller's internals.",
    "The map: the floor's marker grid (markerGridSpacing, 0 for none, markerGridColumns, markerGridRows, \
            markerGridX, markerGridY) and beacons (beaconCount, beacon1X to beacon8Height), as AgvPlant's. A reading \
            of an id not on the map, or a negative range, is ignored, and the step returns Warning with a message.",
    "The controller samples at startTime + k sampleTime. At a communication point that is a sample instant, the \
            outputs are computed from the encoder counts set at that point (direct feedthrough): a Gauss-Seidel master \
            sees no delay, a Jacobi master one communication step. Between sample instants the outputs hold. Choose \
            the communication step equal to sampleTime (or a divisor of it) so that every sample sees fresh counts.",
    "Parameters are fixed: set them before exitInitializationMode, where they are checked.",
    "Integer codes: odometryMethod 0 Euler (eq. 13), 1 midpoint, 2 exact arc; limitMode 0 clip, 1 scale; \
            odometrySource 0 drive wheels, 1 measuring wheels. eta1 and eta2 start at |AB| of the default poses: set \
            them when you move the start or goal.",
];

/// AgvController's state: the sampled controller, the output of its last sample and where its clock starts.
pub struct ControllerModel {
    controller: SampledController,
    last: ControlOutput,
    /// Time of sample 0 (s): the experiment's start time.
    start_time: f64,
    /// Readings the EKF cannot use, to tell the importer.
    unread: UnreadFix,
}

/// The marker readings and beacon epochs that the EKF cannot use (an id not on its map, a negative range),
/// each told to the importer once, as a warning after the step that took it.
#[derive(Debug, Default)]
struct UnreadFix {
    /// The marker count last looked at.
    marker_count: u32,
    /// The beacon epoch last looked at.
    beacon_count: u32,
    /// What to tell.
    note: Option<String>,
}

impl UnreadFix {
    /// Looks at the readings `counts` once each; notes one the EKF of `params` cannot use.
    fn look(&mut self, params: &ControllerParams, counts: &Measurements) {
        if params.estimator != Estimator::Ekf {
            return;
        }
        let (marker, beacons) = (&counts.marker, &counts.beacons);
        if marker.count != self.marker_count {
            self.marker_count = marker.count;
            if marker.count != 0 && !params.marker_map.iter().any(|m| m.id == marker.id) {
                self.note = Some(format!(
                    "markerId {} (reading {}) is not on the map of {} markers (markerGrid*): the reading is ignored",
                    marker.id as i32,
                    marker.count,
                    params.marker_map.len()
                ));
            }
        }
        if beacons.count != self.beacon_count {
            self.beacon_count = beacons.count;
            if let Some(slot) = beacons.ranges.iter().position(|r| *r < 0.0) {
                self.note = Some(format!(
                    "beaconRange{} is {} m (epoch {}): a range cannot be negative, it is rejected",
                    slot + 1,
                    beacons.ranges[slot],
                    beacons.count
                ));
            } else if beacons.count != 0 && beacons.ranges.iter().skip(params.beacon_map.len()).any(|r| !r.is_nan()) {
                self.note = Some(format!(
                    "epoch {} has ranges beyond the map's {} beacons (beaconCount): they are ignored",
                    beacons.count,
                    params.beacon_map.len()
                ));
            }
        }
    }
}

impl ControllerModel {
    /// Time (s) of the next sample on the importer's clock.
    fn next_sample_time(&self) -> f64 {
        self.start_time + self.controller.next_sample_time()
    }

    /// Sample instants closer than this to `time` count as at `time` (s): a millionth of a sample, widened to
    /// a few ulps of the clock far from zero.
    fn tolerance(&self, time: f64) -> f64 {
        1e-6 * self.controller.params().sample_time + 4.0 * f64::EPSILON * time.abs()
    }
}

/// Far from t = 0 the clock's resolution must stay well below a sample, for sample instants to be told apart
/// from communication points: refuses a sample time too short for a clock that starts at `start_time` (s).
pub fn check_clock(params: &ControllerParams, start_time: f64) -> Result<(), ParamError> {
    let resolution = 4.0 * f64::EPSILON * start_time.abs();
    if resolution > 1e-2 * params.sample_time {
        return Err(ParamError::new(
            "sample_time",
            format!(
                "{} s is too short for a clock that starts at {start_time} s, where f64 resolves {resolution:e} s",
                params.sample_time
            ),
        ));
    }
    Ok(())
}

/// Why AgvController refuses a step or a saved state.
#[derive(Debug, thiserror::Error)]
pub enum ControllerModelError {
    /// The step spans too many samples.
    #[error(transparent)]
    StepTooLong(#[from] StepTooLong),
    /// The saved state does not decode.
    #[error("{0}")]
    State(#[from] bincode::Error),
}

impl Model for ControllerModel {
    const NAME: &'static str = "AgvController";
    type Params = ControllerSetup;
    type Inputs = Measurements;
    type Outputs = ControlOutput;
    type Error = ControllerModelError;

    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn rows() -> &'static [ControllerRow] {
        &ROWS
    }

    fn build(setup: ControllerSetup, start_time: f64) -> Result<Self, ParamError> {
        let params = setup.controller_params()?;
        check_clock(&params, start_time)?;
        let controller = SampledController::new(params)?;
        Ok(ControllerModel { controller, last: ControlOutput::default(), start_time, unread: UnreadFix::default() })
    }

    fn check_stop_time(&self, start_time: f64, stop_time: f64) -> Result<(), ParamError> {
        self.controller.params().check_finishes_by(start_time, stop_time, "stopTime")
    }

    fn outputs(&mut self, time: f64, counts: &Measurements) -> ControlOutput {
        if self.next_sample_time() <= time + self.tolerance(time) {
            // A sample is due now: what it gives for the counts set at this point.
            self.controller.preview(*counts).0
        } else {
            self.last
        }
    }

    fn do_step(&mut self, time: f64, step: f64, counts: &Measurements) -> Result<(), ControllerModelError> {
        let end = time + step;
        let sample_time = self.controller.params().sample_time;
        let due = end - self.next_sample_time();
        StepTooLong::check(due, sample_time, MAX_SAMPLES_PER_STEP, "samples", "sampleTime")?;
        let tolerance = self.tolerance(end);
        self.unread.look(self.controller.params(), counts);
        while self.next_sample_time() < end - tolerance {
            self.last = self.controller.sample(*counts);
        }
        Ok(())
    }

    fn warning(&mut self) -> Option<String> {
        self.unread.note.take()
    }

    fn save(&self) -> Vec<u8> {
        bincode::serialize(&(self.controller.state(), &self.last)).expect("plain data serializes")
    }

    fn load(&mut self, bytes: &[u8]) -> Result<(), ControllerModelError> {
        let (state, last): (ControllerState, ControlOutput) = bincode::deserialize(bytes)?;
        self.controller.set_state(state);
        self.last = last;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn refusal(name: &str, value: f64) -> String {
        let vr = INFO.vr(name).unwrap() as usize;
        let mut params = ControllerSetup::default();
        let agv_fmi::row::Binding::Parameter { set, key, .. } = &ROWS[vr].binding else {
            panic!("{name} is not a parameter")
        };
        set(&mut params, Value::Real(value)).unwrap();
        let e = ControllerModel::build(params, 0.0).err().unwrap_or_else(|| panic!("{key} = {value} was accepted"));
        agv_fmi::naming::refusal(&ROWS, &e.name, &e.reason)
    }

    #[test]
    fn start_values_are_the_controller_defaults() {
        let info = &*INFO;
        assert_eq!(info.variables[info.vr("k2").unwrap() as usize].start, 4000.0);
        assert_eq!(
            info.variables[info.vr("eta1").unwrap() as usize].start,
            ControllerParams::default().eta_or_default()[0]
        );
        assert_eq!(info.variables[info.vr("encoderCountsPerRev").unwrap() as usize].start, 3200.0);
    }

    #[test]
    fn invalid_parameters_are_named_as_in_the_model_description() {
        assert!(
            refusal("wheelRadius", -1.0).starts_with("wheelRadius: must be in"),
            "{}",
            refusal("wheelRadius", -1.0)
        );
        assert!(refusal("eta2", 0.0).starts_with("eta2: "));
        assert!(refusal("startCurvature", 1e308).starts_with("startCurvature: "));
        assert!(refusal("goalX", -1e308).starts_with("goalX: "));
        assert!(refusal("sampleTime", 5e-324).starts_with("sampleTime: "));
        let mut params = ControllerSetup::default();
        params.goal = params.start;
        let e = ControllerModel::build(params, 0.0).err().unwrap();
        assert!(agv_fmi::naming::refusal(&ROWS, &e.name, &e.reason).starts_with("goalX, goalY"));
        let e = ControllerModel::build(ControllerSetup::default(), 1e15).err().unwrap();
        assert!(agv_fmi::naming::refusal(&ROWS, &e.name, &e.reason).starts_with("sampleTime: "));
    }
}
