//! AgvPlant: the physics plant (`agv_plant::PhysicsPlant`) as a Co-Simulation model. Inputs: wheel-speed
//! setpoints (held over each step, as the slave controllers hold the main CPU's). Outputs: encoder counts and
//! the ground truth. No output depends directly on an input: the setpoints act through the speed loops.

use crate::model::{Model, ModelInfo};
use crate::variable::{Value, VarType, Values, Variability, Variable};
use agv_controller::kinematics::WheelSpeeds;
use agv_controller::Pose;
use agv_plant::physics::params::{FrictionZone, ZoneShape};
use agv_plant::{PhysicsParams, PhysicsPlant, Plant};

const fn p(name: &'static str, start: f64, unit: &'static str, description: &'static str) -> Variable {
    Variable::parameter(name, start, unit, description)
}

const fn out(name: &'static str, unit: &'static str, description: &'static str) -> Variable {
    Variable::output(name, VarType::Real, Variability::Continuous, unit, &[], description)
}

/// Parameters: FMI name, the scenario file's name (for messages), and how each sets the plant's parameters.
type Setter = fn(&mut PhysicsParams, f64);

/// The real parameters in table order, with their scenario names and setters.
static REAL_PARAMETERS: &[(Variable, &str, Setter)] = &[
    (p("physicsStep", 1e-3, "s", "Physics step; halving it changes a 10 s turn by < 0.05 mm"), "physics_step", |q, v| q.physics_step = v),
    (p("wheelRadiusRight", 0.051, "m", "True right wheel radius (differ from the controller's for a calibration error)"), "wheel_radius_right", |q, v| q.wheel_radius_right = v),
    (p("wheelRadiusLeft", 0.051, "m", "True left wheel radius"), "wheel_radius_left", |q, v| q.wheel_radius_left = v),
    (p("halfTrack", 0.12, "m", "True half track b"), "half_track", |q, v| q.half_track = v),
    (p("gearRatio", 50.0, "", "Gear ratio N (motor turns per wheel turn); encoderCountsPerRev of the controller = gearRatio * encoderCountsPerMotorRev"), "drive.gear_ratio", |q, v| q.drive.gear_ratio = v),
    (p("gearEfficiency", 0.84, "", "Gearbox efficiency, motor driving (back-driven the loss is N / efficiency)"), "drive.gear_efficiency", |q, v| q.drive.gear_efficiency = v),
    (p("frictionCoefficient", 0.8, "", "Tire adhesion (peak) friction coefficient on the floor"), "tire.mu_adhesion", |q, v| q.tire.mu_adhesion = v),
    (p("slidingFrictionCoefficient", 0.6, "", "Tire sliding friction coefficient"), "tire.mu_slide", |q, v| q.tire.mu_slide = v),
    (p("loadSensitivity", 0.15, "", "Friction load sensitivity c: mu = mu0 (1 - c (Fz / Fz0 - 1))"), "tire.load_sensitivity", |q, v| q.tire.load_sensitivity = v),
    (p("chassisMass", 20.0, "kg", "Chassis mass without payload"), "body.mass", |q, v| q.body.mass = v),
    (p("chassisInertia", 20.0 * (0.4 * 0.4 + 0.3 * 0.3) / 12.0, "kg.m2", "Chassis yaw inertia about its centre of mass"), "body.inertia", |q, v| q.body.inertia = v),
    (p("comX", 0.08, "m", "Chassis centre of mass ahead of the axle"), "body.com_x", |q, v| q.body.com_x = v),
    (p("comY", 0.0, "m", "Chassis centre of mass left of the axle centre"), "body.com_y", |q, v| q.body.com_y = v),
    (p("payloadMass", 0.0, "kg", "Payload mass"), "body.payload_mass", |q, v| q.body.payload_mass = v),
    (p("payloadX", 0.08, "m", "Payload centre of mass ahead of the axle"), "body.payload_x", |q, v| q.body.payload_x = v),
    (p("payloadY", 0.0, "m", "Payload centre of mass left of the axle centre"), "body.payload_y", |q, v| q.body.payload_y = v),
    (p("motorResistance", 2.18, "Ohm", "Armature resistance R"), "drive.resistance", |q, v| q.drive.resistance = v),
    (p("motorInductance", 1e-3, "H", "Armature inductance L"), "drive.inductance", |q, v| q.drive.inductance = v),
    (p("torqueConstant", 0.011, "N.m/A", "Motor torque constant Kt = back-EMF constant Ke"), "drive.torque_constant", |q, v| q.drive.torque_constant = v),
    (p("rotorInertia", 2.5e-6, "kg.m2", "Motor rotor inertia"), "drive.rotor_inertia", |q, v| q.drive.rotor_inertia = v),
    (p("motorCoulombFriction", 5e-4, "N.m", "Motor shaft Coulomb friction"), "drive.coulomb_friction", |q, v| q.drive.coulomb_friction = v),
    (p("speedLoopPeriod", 1e-3, "s", "Period of the wheel-speed PI loops"), "speed_loop.period", |q, v| q.speed_loop.period = v),
    (p("speedLoopKp", 20.0, "V/(rad/s)", "Wheel-speed PI proportional gain"), "speed_loop.kp", |q, v| q.speed_loop.kp = v),
    (p("speedLoopTi", 0.286, "s", "Wheel-speed PI integral time"), "speed_loop.integral_time", |q, v| q.speed_loop.integral_time = v),
    (p("supplyVoltage", 12.0, "V", "Motor supply voltage: the PI output limit"), "speed_loop.supply_voltage", |q, v| q.speed_loop.supply_voltage = v),
    (p("castorX", 0.25, "m", "Castor swivel axis ahead of the axle"), "castor.swivel_x", |q, v| q.castor.swivel_x = v),
    (p("castorTrail", 0.03, "m", "Castor trail"), "castor.trail", |q, v| q.castor.trail = v),
    (p("castorSwivelFriction", 0.03, "N.m", "Castor swivel Coulomb friction"), "castor.swivel_friction", |q, v| q.castor.swivel_friction = v),
    (p("castorInitialAngle", 0.0, "rad", "Castor swivel angle at t = 0 (0 trailing, pi reversed)"), "castor.initial_angle", |q, v| q.castor.initial_angle = v),
    (p("initialX", 0.0, "m", "Pose of C at t = 0, x"), "initial_pose.x", |q, v| q.initial_pose.x = v),
    (p("initialY", 0.0, "m", "Pose of C at t = 0, y"), "initial_pose.y", |q, v| q.initial_pose.y = v),
    (p("initialTheta", 0.0, "rad", "Pose of C at t = 0, heading"), "initial_pose.theta", |q, v| q.initial_pose.theta = v),
    (p("zoneX", 0.7, "m", "Centre x of a circular zone of other friction (a wet patch)"), "zones[0].x", |_, _| {}),
    (p("zoneY", 0.7, "m", "Centre y of the zone"), "zones[0].y", |_, _| {}),
    (p("zoneRadius", 0.0, "m", "Radius of the zone; 0: no zone"), "zones[0].radius", |_, _| {}),
    (p("zoneFrictionCoefficient", 0.2, "", "Adhesion coefficient inside the zone"), "zones[0].mu_adhesion", |_, _| {}),
    (p("zoneSlidingFrictionCoefficient", 0.15, "", "Sliding coefficient inside the zone"), "zones[0].mu_slide", |_, _| {}),
    (p("gearBacklash", 0.0, "rad", "Gearbox backlash at the wheel, full width (0: rigid)"), "drive.backlash", |q, v| q.drive.backlash = v),
    (p("comHeight", 0.0, "m", "Height of the centre of mass, for load transfer under acceleration (0: static loads)"), "body.com_height", |q, v| q.body.com_height = v),
];

/// Value references of the variables that are not in [`REAL_PARAMETERS`].
#[allow(missing_docs)]
pub mod vr {
    pub const ZONE_X: u32 = 32;
    pub const ENCODER_COUNTS_PER_MOTOR_REV: u32 = 39;
    pub const WHEEL_SPEED_RIGHT_CMD: u32 = 40;
    pub const WHEEL_SPEED_LEFT_CMD: u32 = 41;
    pub const ENCODER_LEFT: u32 = 42;
    pub const ENCODER_RIGHT: u32 = 43;
    pub const FIRST_REAL_OUTPUT: u32 = 44;
}

/// The whole table, assembled once.
fn variables() -> &'static [Variable] {
    static TABLE: std::sync::OnceLock<Vec<Variable>> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| {
        let mut t: Vec<Variable> = REAL_PARAMETERS.iter().map(|(v, _, _)| *v).collect();
        t.push(Variable::integer_parameter("encoderCountsPerMotorRev", 64, "Encoder counts per motor revolution (x4 quadrature decoding)"));
        t.push(Variable::input("wheelSpeedRightCmd", VarType::Real, 0.0, "rad/s", "Right wheel-speed setpoint, held (eq. 4 from the controller)"));
        t.push(Variable::input("wheelSpeedLeftCmd", VarType::Real, 0.0, "rad/s", "Left wheel-speed setpoint, held"));
        t.push(Variable::output("encoderLeft", VarType::Integer, Variability::Discrete, "", &[], "Cumulative left encoder count on the motor shaft (wraps around)"));
        t.push(Variable::output("encoderRight", VarType::Integer, Variability::Discrete, "", &[], "Cumulative right encoder count on the motor shaft (wraps around)"));
        t.extend([
            out("x", "m", "True x of C"),
            out("y", "m", "True y of C"),
            out("theta", "rad", "True heading, unwrapped"),
            out("forwardSpeed", "m/s", "Velocity of C along the heading"),
            out("lateralSpeed", "m/s", "Velocity of C across the heading (0 without slip, eq. 1)"),
            out("turnRate", "rad/s", "Yaw rate"),
            out("wheelSpeedRight", "rad/s", "Right wheel speed"),
            out("wheelSpeedLeft", "rad/s", "Left wheel speed"),
            out("slipRight", "m/s", "Right longitudinal slip velocity v_x - r w"),
            out("slipLeft", "m/s", "Left longitudinal slip velocity v_x - r w"),
            out("slipRatioRight", "", "Right longitudinal slip ratio"),
            out("slipRatioLeft", "", "Left longitudinal slip ratio"),
            out("slipAngleRight", "rad", "Right lateral slip angle"),
            out("slipAngleLeft", "rad", "Left lateral slip angle"),
            out("currentRight", "A", "Right motor current"),
            out("currentLeft", "A", "Left motor current"),
            out("voltageRight", "V", "Right motor voltage"),
            out("voltageLeft", "V", "Left motor voltage"),
            out("castorAngle", "rad", "Castor swivel angle relative to the chassis (0 trailing)"),
        ]);
        t
    })
}

fn default_experiment() -> (f64, f64, f64) {
    (0.0, 10.0, 0.1)
}

/// Facts about AgvPlant.
pub static INFO: std::sync::LazyLock<ModelInfo> = std::sync::LazyLock::new(|| ModelInfo {
    name: "AgvPlant",
    description: "Differential-drive AGV on rapier2d: tire slip, castor, DC motors, gearboxes, speed loops, encoders",
    variables: variables(),
    default_experiment,
    documentation: &[
        "Inputs: wheel-speed setpoints (rad/s), held over each step as the paper's slave controllers hold them. Outputs: cumulative encoder counts on the motor shafts and the ground truth the controller cannot see.",
        "Each doStep is divided into equal physics steps of at most physicsStep. Outputs do not depend directly on the inputs.",
        "With constant setpoints (for example --start-values wheelSpeedRightCmd 2 wheelSpeedLeftCmd 1) the robot drives a circle.",
    ],
});

/// The physics plant.
pub struct PlantModel {
    plant: PhysicsPlant,
}

fn params(v: &Values) -> Result<PhysicsParams, String> {
    let mut q = PhysicsParams::default();
    for (i, (_, _, set)) in REAL_PARAMETERS.iter().enumerate() {
        set(&mut q, v.real(i as u32));
    }
    let counts = v.integer(vr::ENCODER_COUNTS_PER_MOTOR_REV);
    if counts <= 0 {
        return Err(format!("encoderCountsPerMotorRev: must be > 0, got {counts}"));
    }
    q.encoder_counts_per_motor_rev = counts as u32;
    let zone = |k: u32| v.real(vr::ZONE_X + k);
    if zone(2) > 0.0 {
        q.zones.push(FrictionZone { shape: ZoneShape::Circle { x: zone(0), y: zone(1), radius: zone(2) }, mu_adhesion: zone(3), mu_slide: zone(4) });
    } else if zone(2) < 0.0 {
        return Err(format!("zoneRadius: must be >= 0, got {}", zone(2)));
    }
    Ok(q)
}

/// The FMI name of a parameter the plant refused.
fn fmi_name(rust: &str) -> String {
    REAL_PARAMETERS
        .iter()
        .find(|(_, name, _)| *name == rust)
        .map(|(v, _, _)| v.name.to_string())
        .unwrap_or_else(|| if rust == "body" { "payloadMass, payloadX, payloadY, comX, comY".into() } else { rust.to_string() })
}

/// `text` with the plant's parameter names replaced by the FMU's variable names.
fn fmi_names_in(text: &str) -> String {
    REAL_PARAMETERS.iter().fold(text.to_string(), |t, (v, name, _)| t.replace(name, v.name))
}

impl Model for PlantModel {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn build(values: &Values) -> Result<Self, String> {
        let q = params(values)?;
        let plant = PhysicsPlant::new(q).map_err(|e| format!("{}: {}", fmi_name(&e.name), fmi_names_in(&e.reason)))?;
        Ok(PlantModel { plant })
    }

    fn update_outputs(&mut self, _time: f64, values: &mut Values) {
        let t = self.plant.truth();
        values.set(vr::ENCODER_LEFT, Value::Integer(t.encoders.left));
        values.set(vr::ENCODER_RIGHT, Value::Integer(t.encoders.right));
        let [r, l] = &t.wheels;
        let reals = [
            t.pose.x, t.pose.y, t.pose.theta, t.forward_speed, t.lateral_speed, t.turn_rate, r.speed, l.speed, r.slip_velocity, l.slip_velocity,
            r.slip_ratio, l.slip_ratio, r.slip_angle, l.slip_angle, r.current, l.current, r.voltage, l.voltage, t.castor_angle,
        ];
        for (i, value) in reals.iter().enumerate() {
            values.set(vr::FIRST_REAL_OUTPUT + i as u32, Value::Real(*value));
        }
    }

    fn do_step(&mut self, _time: f64, step: f64, values: &Values) -> Result<(), String> {
        let setpoints = WheelSpeeds { right: values.real(vr::WHEEL_SPEED_RIGHT_CMD), left: values.real(vr::WHEEL_SPEED_LEFT_CMD) };
        self.plant.step(step, setpoints);
        let pose: Pose = self.plant.pose();
        if !pose.is_finite() {
            return Err("the plant's state became non-finite".into());
        }
        Ok(())
    }

    fn save(&self) -> Vec<u8> {
        self.plant.save()
    }

    fn load(&mut self, bytes: &[u8]) -> Result<(), String> {
        self.plant = PhysicsPlant::load(bytes)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn value_references_match_the_table() {
        assert_eq!(INFO.vr("zoneX"), Some(vr::ZONE_X));
        assert_eq!(INFO.vr("encoderCountsPerMotorRev"), Some(vr::ENCODER_COUNTS_PER_MOTOR_REV));
        assert_eq!(INFO.vr("wheelSpeedLeftCmd"), Some(vr::WHEEL_SPEED_LEFT_CMD));
        assert_eq!(INFO.vr("encoderRight"), Some(vr::ENCODER_RIGHT));
        assert_eq!(INFO.vr("x"), Some(vr::FIRST_REAL_OUTPUT));
        assert_eq!(INFO.vr("castorAngle").unwrap() as usize, INFO.variables.len() - 1);
        // Defaults agree with the plant's own and with the controller's counts per wheel revolution.
        let q = params(&Values::start(INFO.variables)).unwrap();
        let mut d = PhysicsParams::default();
        d.body.payload_inertia = q.body.payload_inertia;
        assert_eq!(q, d);
        assert_eq!(q.counts_per_wheel_rev(), agv_controller::ControllerParams::default().encoder_counts_per_rev as f64);
    }

    #[test]
    fn invalid_parameters_are_named_as_in_the_model_description() {
        let mut values = Values::start(INFO.variables);
        values.set(INFO.vr("wheelRadiusLeft").unwrap(), Value::Real(-0.05));
        assert!(PlantModel::build(&values).err().unwrap().starts_with("wheelRadiusLeft: must be > 0"));
        let mut values = Values::start(INFO.variables);
        values.set(INFO.vr("payloadMass").unwrap(), Value::Real(80.0));
        values.set(INFO.vr("payloadX").unwrap(), Value::Real(1.0));
        assert!(PlantModel::build(&values).err().unwrap().contains("tip"));
    }
}
