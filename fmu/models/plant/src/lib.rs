//! AgvPlant: the physics plant (`agv_plant::PhysicsPlant`) as a Co-Simulation model. Inputs: wheel-speed
//! setpoints (held over each step, as the slave controllers hold the main CPU's). Outputs: encoder counts, the
//! gyro's, the marker reader's and the beacon receiver's readings, the measuring wheels' counts and the ground
//! truth. No output depends directly on an input: the setpoints act through the speed loops.

use agv_core::kinematics::WheelSpeeds;
use agv_core::marker::{BeaconReading, MarkerReading};
use agv_core::ParamError;
use agv_fmi::model::{Model, ModelInfo, StepTooLong};
use agv_fmi::row::Row;
use agv_fmi::variable::{Value, VarType, Variability};
use agv_fmi::{count_parameter, option_parameter, optional_parameter, real_output, real_parameter};
use agv_fmu_floor::{floor_rows, range_or_zero, zero_as_none, FloorLayout, FLOOR_ROW_COUNT};
use agv_plant::physics::params::{FrictionZone, TireModel, ZoneShape};
use agv_plant::physics::{GroundTruth, StateError};
use agv_plant::{PhysicsParams, PhysicsPlant, Plant};
use std::sync::LazyLock;

/// An output of one drive wheel: field `$field` of `wheels.$wheel` (`right` or `left`).
macro_rules! wheel_output {
    ($name:literal, $wheel:ident, $field:ident, $unit:literal, $description:literal) => {
        Row::output(
            $name,
            VarType::Real,
            Variability::Continuous,
            $unit,
            &[],
            $description,
            &|t| Value::Real(t.wheels.$wheel.$field),
            Some(&|t, v| t.wheels.$wheel.$field = v.real()),
        )
    };
}

/// A parameter of the one circular friction zone the FMU offers (`zones[0]`); `zoneRadius` 0 means none.
macro_rules! zone {
    ($name:literal, $key:literal, $unit:literal, $description:literal, $get:expr, $set:expr) => {
        Row::parameter(
            $name,
            VarType::Real,
            $unit,
            $description,
            $key,
            &|p| {
                let get: fn(&FrictionZone) -> f64 = $get;
                Value::Real(get(p.zones.first().unwrap_or(&NO_ZONE)))
            },
            &|p, v| {
                let set: fn(&mut FrictionZone, f64) = $set;
                if p.zones.is_empty() {
                    p.zones.push(NO_ZONE);
                }
                set(&mut p.zones[0], v.real());
                Ok(())
            },
        )
    };
}

/// The zone's start values: a wet patch of radius 0, so none.
const NO_ZONE: FrictionZone =
    FrictionZone { shape: ZoneShape::Circle { x: 0.7, y: 0.7, radius: 0.0 }, mu_adhesion: 0.2, mu_slide: 0.15 };

/// Centre and radius of a circular zone (NaN for a polygon, which the FMU does not make).
fn circle(zone: &FrictionZone) -> (f64, f64, f64) {
    match zone.shape {
        ZoneShape::Circle { x, y, radius } => (x, y, radius),
        ZoneShape::Polygon { .. } => (f64::NAN, f64::NAN, f64::NAN),
    }
}

/// Centre and radius of a circular zone, to set.
fn circle_mut(zone: &mut FrictionZone) -> (&mut f64, &mut f64, &mut f64) {
    if !matches!(zone.shape, ZoneShape::Circle { .. }) {
        zone.shape = NO_ZONE.shape.clone();
    }
    match &mut zone.shape {
        ZoneShape::Circle { x, y, radius } => (x, y, radius),
        ZoneShape::Polygon { .. } => unreachable!("made a circle above"),
    }
}

/// A parameter of the gyro's model (`gyro.$field`): its value as the plant resolves it, set as an override.
macro_rules! gyro {
    ($name:literal, $field:ident, $unit:literal, $description:literal) => {
        optional_parameter!($name, gyro.$field, $unit, |p| p.gyro.model().$field, $description)
    };
}

/// AgvPlant's parameters: the physics plant's, the floor's markers and beacons, and the markers' survey
/// error. It reads as the physics plant's parameters.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PlantSetup {
    /// The physics plant's parameters.
    pub physics: PhysicsParams,
    /// The marker grid and the beacons, as the map gives them.
    pub floor: FloorLayout,
    /// Standard deviation of each position coordinate of a marker's true place against the map's (m). Default 0.
    pub survey_position_error: f64,
    /// Standard deviation of a marker's true heading against the map's (rad). Default 0.
    pub survey_angle_error: f64,
}

agv_fmi::reads_as!(PlantSetup => physics: PhysicsParams);

impl PlantSetup {
    /// The physics plant's parameters with the floor's markers (moved by the survey's error, drawn from the
    /// reader's seed, as a scenario's are) and beacons. Refuses a bad floor or survey by its key.
    pub fn physics_params(&self) -> Result<PhysicsParams, ParamError> {
        self.floor.validate().map_err(|e| e.under("floor"))?;
        agv_core::param::within("survey_position_error", self.survey_position_error, 0.0, 1.0)?;
        agv_core::param::within("survey_angle_error", self.survey_angle_error, 0.0, 1.0)?;
        let mut params = without_empty_zone(self.physics.clone());
        let (position, angle, seed) = (self.survey_position_error, self.survey_angle_error, params.marker_reader.seed);
        params.markers = agv_plant::marker_reader::surveyed(&self.floor.markers(), position, angle, seed);
        params.beacons = self.floor.beacons();
        Ok(params)
    }
}

/// What AgvPlant shows at a communication point: the ground truth (which it reads as) and the readings of the
/// marker reader and the beacon receiver.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PlantOutputs {
    /// The ground truth, with the encoders', the gyro's and the measuring wheels' counts.
    pub truth: GroundTruth,
    /// The marker reader's latest reading.
    pub marker: MarkerReading,
    /// The beacon receiver's latest ranges.
    pub beacons: BeaconReading,
}

agv_fmi::reads_as!(PlantOutputs => truth: GroundTruth);

/// A Boolean parameter row of the field at a dotted path.
macro_rules! flag_parameter {
    ($name:literal, $head:ident $(. $tail:ident)*, $description:literal) => {
        Row::parameter(
            $name,
            VarType::Boolean,
            "",
            $description,
            concat!(stringify!($head) $(, ".", stringify!($tail))*),
            &|p| Value::Boolean(p.$head $(.$tail)*),
            &|p, v| {
                p.$head $(.$tail)* = v.boolean();
                Ok(())
            },
        )
    };
}

/// A discrete output row of an Integer count held as `u32` or `i32` at a dotted path of the outputs.
macro_rules! count_output {
    ($name:literal, $head:ident $(. $tail:ident)*, $description:literal) => {
        Row::output(
            $name,
            VarType::Integer,
            Variability::Discrete,
            "",
            &[],
            $description,
            &|o| Value::Integer(o.$head $(.$tail)* as i32),
            Some(&|o, v| o.$head $(.$tail)* = v.integer() as _),
        )
    };
}

/// The output row of beacon `$slot`'s range (from 0): 0 where the epoch has none.
macro_rules! range_output {
    ($name:literal, $slot:literal) => {
        Row::output(
            $name,
            VarType::Real,
            Variability::Discrete,
            "m",
            &[],
            concat!(
                "The beacon receiver's range to beacon ",
                $slot,
                " + 1 at its latest epoch; 0 where none came (a dropout, out of range, no such beacon)"
            ),
            &|o| Value::Real(range_or_zero(o.beacons.ranges[$slot])),
            Some(&|o, v| o.beacons.ranges[$slot] = zero_as_none(v.real())),
        )
    };
}

/// A row of AgvPlant's table.
type PlantRow = Row<PlantSetup, WheelSpeeds, PlantOutputs>;

/// The variable table of AgvPlant, in value-reference order: the rows of earlier releases, the floor's, then
/// the readers'.
pub static ROWS: LazyLock<Vec<PlantRow>> = LazyLock::new(|| [TABLE, &FLOOR[..], SENSORS, STEPPING].concat());

/// The floor's markers and beacons, written once for both models.
static FLOOR: [PlantRow; FLOOR_ROW_COUNT] = floor_rows!();

/// The marker reader, the beacon receiver and the measuring wheels: their parameters and outputs.
static SENSORS: &[PlantRow] = &[
    real_parameter!(
        "markerSurveyPositionError",
        survey_position_error,
        "m",
        "Floor markers: standard deviation of each position coordinate of a marker's true place against the grid's \
        (drawn from markerReaderSeed)"
    ),
    real_parameter!(
        "markerSurveyAngleError",
        survey_angle_error,
        "rad",
        "Floor markers: standard deviation of a marker's true heading against the grid's"
    ),
    flag_parameter!(
        "markerReaderEnabled",
        marker_reader.enabled,
        "The robot carries a downward marker reader (camera or transponder antenna) at C"
    ),
    real_parameter!(
        "markerReaderWindow",
        marker_reader.window,
        "m",
        "Marker reader: side of the square window in which a marker's centre is read"
    ),
    real_parameter!(
        "markerReaderPositionNoise",
        marker_reader.position_noise,
        "m",
        "Marker reader: standard deviation of each position coordinate read"
    ),
    real_parameter!(
        "markerReaderAngleNoise",
        marker_reader.angle_noise,
        "rad",
        "Marker reader: standard deviation of the angle read"
    ),
    real_parameter!(
        "markerReaderLatency",
        marker_reader.latency,
        "s",
        "Marker reader: time from a frame to its reading"
    ),
    real_parameter!(
        "markerReaderMissProbability",
        marker_reader.miss_probability,
        "",
        "Marker reader: probability that a pass over a marker gives no reading"
    ),
    real_parameter!("markerReaderFrameRate", marker_reader.frame_rate, "Hz", "Marker reader: frames a second"),
    count_parameter!(
        "markerReaderSeed",
        marker_reader.seed,
        u64,
        ">= 0",
        "Marker reader: seed of its noise, its misses and the survey's error"
    ),
    flag_parameter!(
        "beaconReceiverEnabled",
        beacon_receiver.enabled,
        "The robot carries an ultrasonic receiver ranging the beacons (Kim et al., the paper's reference [1])"
    ),
    real_parameter!("beaconReceiverRate", beacon_receiver.rate, "Hz", "Beacon receiver: epochs a second"),
    real_parameter!(
        "beaconReceiverNoise",
        beacon_receiver.noise,
        "m",
        "Beacon receiver: standard deviation of a range"
    ),
    real_parameter!(
        "beaconReceiverMaxRange",
        beacon_receiver.max_range,
        "m",
        "Beacon receiver: farthest range measured"
    ),
    real_parameter!(
        "beaconReceiverDropoutProbability",
        beacon_receiver.dropout_probability,
        "",
        "Beacon receiver: probability that a range is lost"
    ),
    real_parameter!(
        "beaconReceiverOutlierProbability",
        beacon_receiver.outlier_probability,
        "",
        "Beacon receiver: probability that a range comes by an echo (multipath)"
    ),
    real_parameter!(
        "beaconReceiverOutlierExtra",
        beacon_receiver.outlier_extra,
        "m",
        "Beacon receiver: longest extra path of an echo"
    ),
    real_parameter!(
        "beaconReceiverLatency",
        beacon_receiver.latency,
        "s",
        "Beacon receiver: time from an epoch to its ranges"
    ),
    count_parameter!(
        "beaconReceiverSeed",
        beacon_receiver.seed,
        u64,
        ">= 0",
        "Beacon receiver: seed of its noise, dropouts and echoes"
    ),
    flag_parameter!(
        "measuringWheelsEnabled",
        measuring_wheels.enabled,
        "The robot carries two spring-loaded, free-rolling measuring wheels with their own encoders"
    ),
    real_parameter!("measuringWheelRadius", measuring_wheels.radius, "m", "Measuring wheels: radius"),
    real_parameter!(
        "measuringHalfTrack",
        measuring_wheels.half_track,
        "m",
        "Measuring wheels: distance of each from C along the axle"
    ),
    count_parameter!(
        "measuringCountsPerRev",
        measuring_wheels.counts_per_rev,
        u32,
        "> 0",
        "Measuring wheels: encoder counts per wheel revolution (x4 decoding)"
    ),
    real_parameter!(
        "measuringPreload",
        measuring_wheels.preload,
        "N",
        "Measuring wheels: the spring's preload on each"
    ),
    real_parameter!(
        "measuringInertia",
        measuring_wheels.inertia,
        "kg.m2",
        "Measuring wheels: each wheel's spin inertia"
    ),
    real_parameter!(
        "measuringBearingTorque",
        measuring_wheels.bearing_torque,
        "N.m",
        "Measuring wheels: each wheel's bearing drag torque"
    ),
    count_output!(
        "markerCount",
        marker.count,
        "Marker readings so far: each new reading counts one up (0 before the first)"
    ),
    count_output!("markerId", marker.id, "The id of the latest marker read"),
    real_output!("markerX", Discrete, "m", &[], marker.relative.x, "The reader's x in the latest marker's frame"),
    real_output!("markerY", Discrete, "m", &[], marker.relative.y, "The reader's y in the latest marker's frame"),
    real_output!(
        "markerTheta",
        Discrete,
        "rad",
        &[],
        marker.relative.theta,
        "The reader's heading in the latest marker's frame"
    ),
    real_output!(
        "markerCapturedAt",
        Discrete,
        "s",
        &[],
        marker.captured_at,
        "When the latest marker reading was taken (it arrives markerReaderLatency later)"
    ),
    count_output!(
        "beaconEpoch",
        beacons.count,
        "Beacon epochs so far: each new epoch counts one up (0 before the first)"
    ),
    real_output!(
        "beaconCapturedAt",
        Discrete,
        "s",
        &[],
        beacons.captured_at,
        "When the latest epoch's pulses were sent"
    ),
    range_output!("beaconRange1", 0),
    range_output!("beaconRange2", 1),
    range_output!("beaconRange3", 2),
    range_output!("beaconRange4", 3),
    range_output!("beaconRange5", 4),
    range_output!("beaconRange6", 5),
    range_output!("beaconRange7", 6),
    range_output!("beaconRange8", 7),
    count_output!("measuringLeft", measuring.left, "Cumulative left measuring-wheel encoder count (wraps around)"),
    count_output!("measuringRight", measuring.right, "Cumulative right measuring-wheel encoder count (wraps around)"),
    Row::output(
        "markerValid",
        VarType::Boolean,
        Variability::Discrete,
        "",
        &[],
        "The reader's code-valid bit: true while the marker of the latest reading is in the window (from the \
        reading's arrival), false for a missed pass and between markers, where the latest reading is held",
        &|o| Value::Boolean(o.marker_valid),
        None,
    ),
];

/// How the physics step is cut where a tyre's grip breaks (agv 0.7.0; 0.8.0: and where it comes back): after the
/// rows above, whose value references stay.
static STEPPING: &[PlantRow] = &[count_parameter!(
    "peakSubsteps",
    peak_substeps,
    u32,
    "1 to 64",
    "Sub-steps of a physics step in which a wheel's or the castor's grip breaks, is about to or has just come \
    back, under the regularised tyre law (1: none; the brush law is never sub-stepped)"
)];

/// The rows of earlier releases, whose value references stay.
static TABLE: &[PlantRow] = &[
    real_parameter!("physicsStep", physics_step, "s", "Physics step; halving it changes a 10 s turn by < 0.05 mm"),
    real_parameter!(
        "wheelRadiusRight",
        wheel_radius_right,
        "m",
        "True right wheel radius (differ from the controller's for a calibration error)"
    ),
    real_parameter!("wheelRadiusLeft", wheel_radius_left, "m", "True left wheel radius"),
    real_parameter!("halfTrack", half_track, "m", "True half track b"),
    real_parameter!(
        "gearRatio",
        drive.gear_ratio,
        "",
        "Gear ratio N (motor turns per wheel turn); the encoder gives \
        encoderCountsPerRev / gearRatio counts a motor turn"
    ),
    real_parameter!(
        "gearEfficiency",
        drive.gear_efficiency,
        "",
        "Gearbox efficiency, motor driving (back-driven the loss is N / efficiency)"
    ),
    real_parameter!(
        "frictionCoefficient",
        tire.mu_adhesion,
        "",
        "Tire adhesion (peak) friction coefficient on the floor"
    ),
    real_parameter!("slidingFrictionCoefficient", tire.mu_slide, "", "Tire sliding friction coefficient"),
    real_parameter!(
        "loadSensitivity",
        tire.load_sensitivity,
        "",
        "Friction load sensitivity c: mu = mu0 (1 - c (Fz / Fz0 - 1))"
    ),
    real_parameter!("chassisMass", body.mass, "kg", "Chassis mass without payload"),
    real_parameter!("chassisInertia", body.inertia, "kg.m2", "Chassis yaw inertia about its centre of mass"),
    real_parameter!("comX", body.com_x, "m", "Chassis centre of mass ahead of the axle"),
    real_parameter!("comY", body.com_y, "m", "Chassis centre of mass left of the axle centre"),
    real_parameter!("payloadMass", body.payload_mass, "kg", "Payload mass"),
    real_parameter!("payloadX", body.payload_x, "m", "Payload centre of mass ahead of the axle"),
    real_parameter!("payloadY", body.payload_y, "m", "Payload centre of mass left of the axle centre"),
    real_parameter!("motorResistance", drive.resistance, "Ohm", "Armature resistance R"),
    real_parameter!("motorInductance", drive.inductance, "H", "Armature inductance L"),
    real_parameter!(
        "torqueConstant",
        drive.torque_constant,
        "N.m/A",
        "Motor torque constant Kt = back-EMF constant Ke"
    ),
    real_parameter!("rotorInertia", drive.rotor_inertia, "kg.m2", "Motor rotor inertia"),
    real_parameter!("motorCoulombFriction", drive.coulomb_friction, "N.m", "Motor shaft Coulomb friction"),
    real_parameter!("speedLoopPeriod", speed_loop.period, "s", "Period of the wheel-speed PI loops"),
    real_parameter!("speedLoopKp", speed_loop.kp, "V/(rad/s)", "Wheel-speed PI proportional gain"),
    real_parameter!("speedLoopTi", speed_loop.integral_time, "s", "Wheel-speed PI integral time"),
    real_parameter!("supplyVoltage", speed_loop.supply_voltage, "V", "Motor supply voltage: the PI output limit"),
    real_parameter!("castorX", castor.swivel_x, "m", "Castor swivel axis ahead of the axle"),
    real_parameter!("castorTrail", castor.trail, "m", "Castor trail"),
    real_parameter!("castorSwivelFriction", castor.swivel_friction, "N.m", "Castor swivel Coulomb friction"),
    real_parameter!(
        "castorInitialAngle",
        castor.initial_angle,
        "rad",
        "Castor swivel angle at t = 0 (0 trailing, pi reversed)"
    ),
    real_parameter!("initialX", initial_pose.x, "m", "Pose of C at t = 0, x"),
    real_parameter!("initialY", initial_pose.y, "m", "Pose of C at t = 0, y"),
    real_parameter!("initialTheta", initial_pose.theta, "rad", "Pose of C at t = 0, heading"),
    zone!(
        "zoneX",
        "zones[0].x",
        "m",
        "Centre x of a circular zone of other friction (a wet patch)",
        |z| circle(z).0,
        |z, v| *circle_mut(z).0 = v
    ),
    zone!("zoneY", "zones[0].y", "m", "Centre y of the zone", |z| circle(z).1, |z, v| *circle_mut(z).1 = v),
    zone!(
        "zoneRadius",
        "zones[0].radius",
        "m",
        "Radius of the zone; 0: no zone",
        |z| circle(z).2,
        |z, v| *circle_mut(z).2 = v
    ),
    zone!(
        "zoneFrictionCoefficient",
        "zones[0].mu_adhesion",
        "",
        "Adhesion coefficient inside the zone",
        |z| z.mu_adhesion,
        |z, v| z.mu_adhesion = v
    ),
    zone!(
        "zoneSlidingFrictionCoefficient",
        "zones[0].mu_slide",
        "",
        "Sliding coefficient inside the zone",
        |z| z.mu_slide,
        |z, v| z.mu_slide = v
    ),
    real_parameter!("gearBacklash", drive.backlash, "rad", "Gearbox backlash at the wheel, full width (0: rigid)"),
    real_parameter!(
        "comHeight",
        body.com_height,
        "m",
        "Height of the centre of mass, for load transfer under acceleration (0: static loads)"
    ),
    count_parameter!(
        "encoderCountsPerRev",
        encoder_counts_per_rev,
        u32,
        "> 0",
        "Encoder counts per wheel revolution \
        (x4 quadrature decoding on the motor shaft: a whole number of counts per motor turn), the controller's \
        encoderCountsPerRev in the same unit"
    ),
    Row::input(
        "wheelSpeedRightCmd",
        VarType::Real,
        "rad/s",
        "Right wheel-speed setpoint, held (eq. 4 from the controller)",
        &|w| Value::Real(w.right),
        &|w, v| w.right = v.real(),
    ),
    Row::input(
        "wheelSpeedLeftCmd",
        VarType::Real,
        "rad/s",
        "Left wheel-speed setpoint, held",
        &|w| Value::Real(w.left),
        &|w, v| w.left = v.real(),
    ),
    Row::output(
        "encoderLeft",
        VarType::Integer,
        Variability::Discrete,
        "",
        &[],
        "Cumulative left encoder count on the motor shaft (wraps around)",
        &|t| Value::Integer(t.encoders.left),
        Some(&|t, v| t.encoders.left = v.integer()),
    ),
    Row::output(
        "encoderRight",
        VarType::Integer,
        Variability::Discrete,
        "",
        &[],
        "Cumulative right encoder count on the motor shaft (wraps around)",
        &|t| Value::Integer(t.encoders.right),
        Some(&|t, v| t.encoders.right = v.integer()),
    ),
    real_output!("x", Continuous, "m", &[], pose.x, "True x of C"),
    real_output!("y", Continuous, "m", &[], pose.y, "True y of C"),
    real_output!("theta", Continuous, "rad", &[], pose.theta, "True heading, unwrapped"),
    real_output!("forwardSpeed", Continuous, "m/s", &[], forward_speed, "Velocity of C along the heading"),
    real_output!(
        "lateralSpeed",
        Continuous,
        "m/s",
        &[],
        lateral_speed,
        "Velocity of C across the heading (0 without slip, eq. 1)"
    ),
    real_output!("turnRate", Continuous, "rad/s", &[], turn_rate, "Yaw rate"),
    wheel_output!("wheelSpeedRight", right, speed, "rad/s", "Right wheel speed"),
    wheel_output!("wheelSpeedLeft", left, speed, "rad/s", "Left wheel speed"),
    wheel_output!("slipRight", right, slip_velocity, "m/s", "Right longitudinal slip velocity v_x - r w"),
    wheel_output!("slipLeft", left, slip_velocity, "m/s", "Left longitudinal slip velocity v_x - r w"),
    wheel_output!("slipRatioRight", right, slip_ratio, "", "Right longitudinal slip ratio"),
    wheel_output!("slipRatioLeft", left, slip_ratio, "", "Left longitudinal slip ratio"),
    wheel_output!("slipAngleRight", right, slip_angle, "rad", "Right lateral slip angle"),
    wheel_output!("slipAngleLeft", left, slip_angle, "rad", "Left lateral slip angle"),
    wheel_output!("currentRight", right, current, "A", "Right motor current"),
    wheel_output!("currentLeft", left, current, "A", "Left motor current"),
    wheel_output!("voltageRight", right, voltage, "V", "Right motor voltage"),
    wheel_output!("voltageLeft", left, voltage, "V", "Left motor voltage"),
    real_output!(
        "castorAngle",
        Continuous,
        "rad",
        &[],
        castor_angle,
        "Castor swivel angle relative to the chassis (0 trailing)"
    ),
    // The gyro: after the rows above, whose value references stay. Start values: the ideal grade (see the docs
    // for the MPU-6050 and ADIS16448 grades' values).
    gyro!(
        "gyroNoiseDensity",
        noise_density,
        "",
        "Gyro white rate-noise density, the angle random walk (deg/s/sqrt(Hz))"
    ),
    gyro!("gyroTurnOnBias", turn_on_bias, "", "Gyro bias at power-up (deg/s)"),
    gyro!(
        "gyroBiasInstability",
        bias_instability,
        "",
        "Gyro in-run bias stability, the Allan curve's floor (deg/s): \
        the wandering bias is first-order Gauss-Markov of standard deviation this / 0.6174"
    ),
    gyro!("gyroBiasCorrelationTime", bias_correlation_time, "s", "Correlation time of the gyro's wandering bias"),
    gyro!("gyroScaleError", scale_error, "", "Gyro scale-factor error (fraction)"),
    gyro!("gyroRange", range, "", "Gyro full-scale range (deg/s): rates beyond it saturate"),
    gyro!("gyroLsbPerDps", lsb_per_dps, "", "Gyro output scale (LSB per deg/s): the controller's gyroLsbPerDps"),
    gyro!("gyroOutputRate", output_rate, "Hz", "Gyro output data rate: the controller's gyroOutputRate"),
    count_parameter!("gyroSeed", gyro.seed, u64, ">= 0", "Seed of the gyro's noise generator (>= 0)"),
    Row::output(
        "gyroCounts",
        VarType::Integer,
        Variability::Discrete,
        "",
        &[],
        "The gyro's running sum of output words (LSB, wraps around): turned angle in deg = difference / (gyroLsbPerDps \
        gyroOutputRate)",
        &|t| Value::Integer(t.gyro),
        Some(&|t, v| t.gyro = v.integer()),
    ),
    // The drive firmware's ramp and the tyre law: after the rows above, whose value references stay.
    real_parameter!(
        "setpointRamp",
        drive.setpoint_ramp,
        "rad/s2",
        "Drive firmware: the PI setpoint moves toward the commanded wheel speed by at most this rate (0: no ramp)"
    ),
    option_parameter!(
        "tireModel",
        tire.model,
        TireModel,
        "0 or 1",
        "Tyre force law: 0 regularised slip-velocity law \
        (friction-scaled stiffness), 1 brush tyre with relaxation length (stiffness independent of friction)"
    ),
    real_parameter!(
        "brushLongitudinalStiffness",
        tire.brush.longitudinal_stiffness,
        "",
        "Brush tyre: longitudinal slip stiffness per newton of load (N per unit slip per N)"
    ),
    real_parameter!(
        "brushCorneringStiffness",
        tire.brush.cornering_stiffness,
        "1/rad",
        "Brush tyre: cornering stiffness per newton of load (N per rad per N)"
    ),
    real_parameter!(
        "brushRelaxationLength",
        tire.brush.relaxation_length,
        "m",
        "Brush tyre: relaxation length of the slip"
    ),
];

fn default_experiment() -> (f64, f64, f64) {
    (0.0, 10.0, 0.1)
}

/// Facts about AgvPlant.
pub static INFO: LazyLock<ModelInfo> = LazyLock::new(|| {
    ModelInfo::new::<PlantModel>(
        "Differential-drive AGV on rapier2d: tire slip, castor, DC motors, gearboxes, speed loops, encoders",
        default_experiment,
        DOCUMENTATION,
    )
});

/// Paragraphs of the documentation page.
const DOCUMENTATION: &[&str] = &[
    "Inputs: wheel-speed setpoints (rad/s), held over each step as the paper's slave controllers hold them. \
            Outputs: cumulative encoder counts on the motor shafts, the yaw-rate gyro's running sum of output words, \
            the marker reader's and the beacon receiver's latest readings, the measuring wheels' counts, and the \
            ground truth the controller cannot see.",
    "The floor: a rectangular grid of markers (markerGridSpacing, 0 for none, markerGridColumns, markerGridRows, \
            markerGridX, markerGridY; ids row by row from 1, all heading along +x) and up to eight beacons \
            (beaconCount, beacon1X to beacon8Height). Give AgvController the same values: they are its map. Each \
            new marker reading counts markerCount up, each new epoch beaconEpoch; a beacon range of 0 is none.",
    "The gyro's parameters start at the ideal grade (no error but quantisation: 1000 LSB per deg/s at 1 kHz). An \
            MPU-6050-class part: gyroNoiseDensity 0.005, gyroTurnOnBias 1, gyroBiasInstability 0.002, \
            gyroBiasCorrelationTime 30, gyroScaleError 0.01, gyroRange 250, gyroLsbPerDps 131, gyroOutputRate 1000; an \
            ADIS16448-class part: 0.011, 0.2, 0.0040278, 40, 0.002, 1000, 25, 819.2. Give the controller the same \
            gyroLsbPerDps and gyroOutputRate.",
    "Each doStep is divided into equal physics steps of at most physicsStep. Outputs do not depend directly on \
            the inputs.",
    "With constant setpoints (for example --start-values wheelSpeedRightCmd 2 wheelSpeedLeftCmd 1) the robot \
            drives a circle.",
];

/// `params` as the FMU builds its plant: a zone of radius 0 is no zone.
pub fn without_empty_zone(mut params: PhysicsParams) -> PhysicsParams {
    if params.zones.first().is_some_and(|z| circle(z).2 == 0.0) {
        params.zones.clear();
    }
    params
}

/// What `plant` shows now.
pub fn outputs_of(plant: &PhysicsPlant) -> PlantOutputs {
    PlantOutputs { truth: *plant.truth(), marker: plant.marker_reading(), beacons: plant.beacon_reading() }
}

/// The physics plant.
pub struct PlantModel {
    plant: PhysicsPlant,
}

/// Most physics steps one doStep takes: a longer step is refused rather than left to run for minutes.
const MAX_PHYSICS_STEPS_PER_STEP: f64 = 2e5;

/// Refuses a communication step of `step` (s) that spans more than [`MAX_PHYSICS_STEPS_PER_STEP`] physics steps
/// of `physics_step` (s), the parameter called `name`.
pub fn check_physics_steps(step: f64, physics_step: f64, name: &'static str) -> Result<(), StepTooLong> {
    StepTooLong::check(step, physics_step, MAX_PHYSICS_STEPS_PER_STEP, "physics steps", name)
}

/// Why AgvPlant refuses a step or a saved state.
#[derive(Debug, thiserror::Error)]
pub enum PlantModelError {
    /// The step spans too many physics steps.
    #[error(transparent)]
    StepTooLong(#[from] StepTooLong),
    /// The saved state does not decode.
    #[error(transparent)]
    State(#[from] StateError),
}

impl Model for PlantModel {
    const NAME: &'static str = "AgvPlant";
    type Params = PlantSetup;
    type Inputs = WheelSpeeds;
    type Outputs = PlantOutputs;
    type Error = PlantModelError;

    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn rows() -> &'static [PlantRow] {
        &ROWS
    }

    fn build(setup: PlantSetup, _start_time: f64) -> Result<Self, ParamError> {
        Ok(PlantModel { plant: PhysicsPlant::new(setup.physics_params()?)? })
    }

    fn outputs(&mut self, _time: f64, _setpoints: &WheelSpeeds) -> PlantOutputs {
        outputs_of(&self.plant)
    }

    fn do_step(&mut self, _time: f64, step: f64, setpoints: &WheelSpeeds) -> Result<(), PlantModelError> {
        check_physics_steps(step, self.plant.params().physics_step, "physicsStep")?;
        self.plant.step(step, *setpoints);
        Ok(())
    }

    fn save(&self) -> Vec<u8> {
        self.plant.save()
    }

    fn load(&mut self, bytes: &[u8]) -> Result<(), PlantModelError> {
        self.plant = PhysicsPlant::load(bytes)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn refusal(name: &str, value: f64) -> String {
        refusal_of(name, Value::Real(value))
    }

    fn refusal_of(name: &str, value: Value) -> String {
        let row = &ROWS[INFO.vr(name).unwrap() as usize];
        let agv_fmi::row::Binding::Parameter { set, .. } = &row.binding else { panic!("{name} is not a parameter") };
        let mut params = PlantSetup::default();
        set(&mut params, value).unwrap();
        let e = PlantModel::build(params, 0.0).err().unwrap_or_else(|| panic!("{name} = {value:?} was accepted"));
        agv_fmi::naming::refusal(&ROWS, &e.name, &e.reason)
    }

    #[test]
    fn the_documented_gyro_grades_are_the_plant_s() {
        use agv_plant::gyro::GyroGrade;
        let text = DOCUMENTATION.iter().find(|p| p.contains("An MPU-6050-class part:")).unwrap();
        let numbers = |after: &str, until: &str| -> Vec<f64> {
            let start = text.find(after).unwrap() + after.len();
            let part = &text[start..start + text[start..].find(until).unwrap()];
            part.split(',').map(|p| p.split_whitespace().last().unwrap().parse().unwrap()).collect()
        };
        for (grade, documented) in [
            (GyroGrade::Mpu6050, numbers("An MPU-6050-class part:", ";")),
            (GyroGrade::Adis16448, numbers("an ADIS16448-class part:", ". Give")),
        ] {
            let m = grade.model();
            let model = [
                m.noise_density,
                m.turn_on_bias,
                m.bias_instability,
                m.bias_correlation_time,
                m.scale_error,
                m.range,
                m.lsb_per_dps,
                m.output_rate,
            ];
            for (d, v) in documented.iter().zip(model) {
                assert!((d / v - 1.0).abs() < 1e-4, "{grade:?}: documented {d}, model {v}");
            }
            assert_eq!(documented.len(), model.len());
        }
    }

    #[test]
    fn start_values_are_the_plant_defaults() {
        let info = &*INFO;
        let start = |n: &str| info.variables[info.vr(n).unwrap() as usize].start;
        let d = PhysicsParams::default();
        assert_eq!(start("chassisInertia"), d.body.inertia);
        assert_eq!(start("slidingFrictionCoefficient"), d.tire.mu_slide);
        assert_eq!(start("zoneRadius"), 0.0);
        // The controller's counts per wheel revolution are the plant's.
        assert_eq!(d.counts_per_wheel_rev(), agv_controller::ControllerParams::default().encoder_counts_per_rev as f64);
        // The start values build the default plant, without a zone.
        let mut params = PlantSetup::default();
        for row in ROWS.iter() {
            if let agv_fmi::row::Binding::Parameter { set, get, .. } = &row.binding {
                set(&mut params, get(&PlantSetup::default())).unwrap();
            }
        }
        let plant = PlantModel::build(params, 0.0).ok().unwrap();
        // The gyro's values arrive as overrides equal to the ideal grade's: the same gyro.
        let mut built = plant.plant.params().clone();
        assert_eq!(built.gyro.model(), PhysicsParams::default().gyro.model());
        built.gyro = PhysicsParams::default().gyro;
        assert_eq!(built, PhysicsParams::default());
    }

    #[test]
    fn invalid_parameters_are_named_as_in_the_model_description() {
        assert!(refusal("wheelRadiusLeft", -0.05).starts_with("wheelRadiusLeft: must be in"));
        assert!(refusal("chassisMass", 1e308).starts_with("chassisMass: "));
        assert!(refusal("physicsStep", 5e-324).starts_with("physicsStep: "));
        for substeps in [0, 65] {
            let refused = refusal_of("peakSubsteps", Value::Integer(substeps));
            assert!(refused.starts_with("peakSubsteps: must be in [1, 64]"), "{refused}");
        }
        assert!(refusal("zoneRadius", -1.0).starts_with("zoneRadius: "));
        let slide = refusal("slidingFrictionCoefficient", 0.9);
        assert!(slide.starts_with("slidingFrictionCoefficient: must be <= frictionCoefficient (0.8)"), "{slide}");
        let mut params = PlantSetup::default();
        params.body.payload_mass = 80.0;
        params.body.payload_x = 1.0;
        let e = PlantModel::build(params, 0.0).err().unwrap();
        let tip = agv_fmi::naming::refusal(&ROWS, &e.name, &e.reason);
        assert!(tip.contains("payloadMass") && tip.contains("tip"), "{tip}");
    }
}
