//! AgvController: the paper's sampled controller (`agv_controller::SampledController`) as a Co-Simulation model.
//!
//! It samples at k Ts on its own clock. At a communication point that is a sample instant, its outputs are those
//! of that sample, computed from the encoder counts set at that point (direct feedthrough); between sample
//! instants they hold the last sample's values. A doStep takes every sample instant in [t, t + h), using the
//! inputs set at t for instants after t.

use crate::model::{Model, ModelInfo};
use crate::variable::{Value, VarType, Values, Variability, Variable};
use agv_controller::limits::LimitMode;
use agv_controller::odometry::{EncoderCounts, OdometryMethod};
use agv_controller::params::ParamError;
use agv_controller::sampled::ControllerState;
use agv_controller::spline::SplineEnd;
use agv_controller::{ControlOutput, ControllerParams, Pose, SampledController};
use std::f64::consts::PI;

/// Value references, the index of each variable in [`VARIABLES`].
#[allow(missing_docs)]
pub mod vr {
    pub const K1: u32 = 0;
    pub const K2: u32 = 1;
    pub const K3: u32 = 2;
    pub const WHEEL_RADIUS: u32 = 3;
    pub const HALF_TRACK: u32 = 4;
    pub const SAMPLE_TIME: u32 = 5;
    pub const REFERENCE_SPEED: u32 = 6;
    pub const V_MAX: u32 = 7;
    pub const W_MAX: u32 = 8;
    pub const ENCODER_COUNTS_PER_REV: u32 = 9;
    pub const START_X: u32 = 10;
    pub const START_Y: u32 = 11;
    pub const START_THETA: u32 = 12;
    pub const GOAL_X: u32 = 13;
    pub const GOAL_Y: u32 = 14;
    pub const GOAL_THETA: u32 = 15;
    pub const ETA1: u32 = 16;
    pub const START_CURVATURE: u32 = 22;
    pub const GOAL_CURVATURE: u32 = 23;
    pub const START_CURVATURE_RATE: u32 = 24;
    pub const GOAL_CURVATURE_RATE: u32 = 25;
    pub const INITIAL_X: u32 = 26;
    pub const INITIAL_Y: u32 = 27;
    pub const INITIAL_THETA: u32 = 28;
    pub const ODOMETRY_METHOD: u32 = 29;
    pub const LIMIT_MODE: u32 = 30;
    pub const ENCODER_LEFT: u32 = 31;
    pub const ENCODER_RIGHT: u32 = 32;
    /// First output; outputs run to the end of the table in the order of [`super::write_outputs`].
    pub const FIRST_OUTPUT: u32 = 33;
}

const FEEDTHROUGH: &[u32] = &[vr::ENCODER_LEFT, vr::ENCODER_RIGHT];
/// |AB| of the paper's path, the default eta1 and eta2.
const PAPER_CHORD: f64 = 1.979_898_987_322_333;

const fn out(name: &'static str, unit: &'static str, depends_on: &'static [u32], description: &'static str) -> Variable {
    Variable::output(name, VarType::Real, Variability::Discrete, unit, depends_on, description)
}

/// The variable table of AgvController.
pub static VARIABLES: &[Variable] = &[
    Variable::parameter("k1", 9.0, "1/s", "Gain k1 of the control law (eq. 10): tangential error to speed"),
    Variable::parameter("k2", 4000.0, "1/m2", "Gain k2 of the control law (eq. 10): lateral error times vr to turn rate"),
    Variable::parameter("k3", 1.0, "1/s", "Gain k3 of the control law (eq. 10): heading error to turn rate"),
    Variable::parameter("wheelRadius", 0.051, "m", "Nominal wheel radius r (eq. 4, 11, 12)"),
    Variable::parameter("halfTrack", 0.12, "m", "Nominal half track b: distance of each drive wheel from C (eq. 4, 12)"),
    Variable::parameter("sampleTime", 0.1, "s", "Sample time Ts of the controller and odometry (eq. 13)"),
    Variable::parameter("referenceSpeed", 0.05, "m/s", "Constant speed vr of the reference point along the path (eq. 5)"),
    Variable::parameter("vMax", 0.2, "m/s", "Limit on |v|"),
    Variable::parameter("wMax", 0.785, "rad/s", "Limit on |w|"),
    Variable::integer_parameter("encoderCountsPerRev", 3200, "Encoder counts per wheel revolution (eq. 11, 12)"),
    Variable::parameter("startX", 0.0, "m", "Path start A, x"),
    Variable::parameter("startY", 0.0, "m", "Path start A, y"),
    Variable::parameter("startTheta", 0.0, "rad", "Path start A, heading"),
    Variable::parameter("goalX", 1.4, "m", "Path goal B, x"),
    Variable::parameter("goalY", 1.4, "m", "Path goal B, y"),
    Variable::parameter("goalTheta", PI / 12.0, "rad", "Path goal B, heading"),
    Variable::parameter("eta1", PAPER_CHORD, "m", "eta^3-spline shape: path speed |p'| at A (> 0; default |AB| of the default poses)"),
    Variable::parameter("eta2", PAPER_CHORD, "m", "eta^3-spline shape: path speed |p'| at B (> 0; default |AB| of the default poses)"),
    Variable::parameter("eta3", 0.0, "m", "eta^3-spline shape: tangential p'' at A"),
    Variable::parameter("eta4", 0.0, "m", "eta^3-spline shape: tangential p'' at B"),
    Variable::parameter("eta5", 0.0, "m", "eta^3-spline shape: tangential p''' at A"),
    Variable::parameter("eta6", 0.0, "m", "eta^3-spline shape: tangential p''' at B"),
    Variable::parameter("startCurvature", 0.0, "1/m", "Path curvature at A"),
    Variable::parameter("goalCurvature", 0.0, "1/m", "Path curvature at B"),
    Variable::parameter("startCurvatureRate", 0.0, "1/m2", "Path curvature derivative dkappa/ds at A"),
    Variable::parameter("goalCurvatureRate", 0.0, "1/m2", "Path curvature derivative dkappa/ds at B"),
    Variable::parameter("initialX", 0.0, "m", "Initial pose estimate of the odometry, x (eq. 13)"),
    Variable::parameter("initialY", 0.0, "m", "Initial pose estimate of the odometry, y (eq. 13)"),
    Variable::parameter("initialTheta", 0.0, "rad", "Initial pose estimate of the odometry, heading (eq. 13)"),
    Variable::integer_parameter("odometryMethod", 0, "Odometry update: 0 Euler (eq. 13), 1 midpoint, 2 exact arc"),
    Variable::integer_parameter("limitMode", 0, "Limits: 0 clip v and w each, 1 scale (v, w) together (keeps w/v)"),
    Variable::input("encoderLeft", VarType::Integer, 0.0, "", "Cumulative encoder count of the left wheel (wraps around)"),
    Variable::input("encoderRight", VarType::Integer, 0.0, "", "Cumulative encoder count of the right wheel (wraps around)"),
    out("wheelSpeedRightCmd", "rad/s", FEEDTHROUGH, "Right wheel speed command, (v + b w) / r (eq. 4)"),
    out("wheelSpeedLeftCmd", "rad/s", FEEDTHROUGH, "Left wheel speed command, (v - b w) / r (eq. 4)"),
    out("vCmd", "m/s", FEEDTHROUGH, "Speed command v after the limits (eq. 10)"),
    out("wCmd", "rad/s", FEEDTHROUGH, "Turn-rate command w after the limits (eq. 10)"),
    out("xEst", "m", FEEDTHROUGH, "Odometry estimate x (eq. 13)"),
    out("yEst", "m", FEEDTHROUGH, "Odometry estimate y (eq. 13)"),
    out("thetaEst", "rad", FEEDTHROUGH, "Odometry estimate of the heading, unwrapped (eq. 13)"),
    out("refX", "m", &[], "Reference point R, x (eq. 5)"),
    out("refY", "m", &[], "Reference point R, y (eq. 5)"),
    out("refTheta", "rad", &[], "Reference heading theta_r: the path tangent (eq. 5)"),
    out("refV", "m/s", &[], "Reference speed vr; 0 once the goal is reached (eq. 5)"),
    out("refW", "rad/s", &[], "Reference turn rate wr = curvature * vr (eq. 5)"),
    out("e1", "m", FEEDTHROUGH, "Tangential tracking error (eq. 6)"),
    out("e2", "m", FEEDTHROUGH, "Lateral tracking error (eq. 6)"),
    out("e3", "rad", FEEDTHROUGH, "Heading tracking error, wrapped to (-pi, pi] (eq. 6)"),
    out("lyapunov", "m2", FEEDTHROUGH, "Lyapunov function V (eq. 8)"),
    Variable::output("limitActive", VarType::Boolean, Variability::Discrete, "", FEEDTHROUGH, "True when |v| > vMax or |w| > wMax before the limits"),
    Variable::output("finished", VarType::Boolean, Variability::Discrete, "", &[], "True once the reference has reached the goal"),
];

fn default_experiment() -> (f64, f64, f64) {
    let params = ControllerParams::default();
    let duration = params.trajectory().map(|t| t.duration()).unwrap_or(0.0);
    (0.0, duration + 5.0, params.sample_time)
}

/// Facts about AgvController.
pub static INFO: ModelInfo = ModelInfo {
    name: "AgvController",
    description: "Lyapunov trajectory-tracking controller of a differential-drive AGV (eta^3 path, eq. 10, odometry eq. 13)",
    variables: VARIABLES,
    default_experiment,
    documentation: &[
        "Inputs: cumulative encoder counts of both wheels. Outputs: wheel-speed commands (eq. 4) and the controller's internals.",
        "The controller samples at multiples of sampleTime on its own clock. At a communication point that is a sample instant, the outputs are computed from the encoder counts set at that point (direct feedthrough): a Gauss-Seidel master sees no delay, a Jacobi master one communication step. Between sample instants the outputs hold. Choose the communication step equal to sampleTime (or a divisor of it) so that every sample sees fresh counts.",
        "Parameters are fixed: set them before exitInitializationMode, where they are checked.",
    ],
};

/// AgvController's state: the sampled controller and the output of its last sample.
pub struct ControllerModel {
    controller: SampledController,
    last: ControlOutput,
}

/// Maps a parameter name of the controller library to its FMI variable name.
fn fmi_name(error: &ParamError) -> String {
    let name = match error.name.as_str() {
        "wheel_radius" => "wheelRadius",
        "half_track" => "halfTrack",
        "sample_time" => "sampleTime",
        "reference_speed" => "referenceSpeed",
        "v_max" => "vMax",
        "w_max" => "wMax",
        "encoder_counts_per_rev" => "encoderCountsPerRev",
        "goal" => "goalX, goalY",
        "eta" => "eta1..eta6",
        "initial_estimate.x" => "initialX",
        "initial_estimate.y" => "initialY",
        "initial_estimate.theta" => "initialTheta",
        other => other,
    };
    let name = match name.split_once('.') {
        Some((end, field)) => {
            let field = match field {
                "curvature_rate" => "CurvatureRate".to_string(),
                f => f[..1].to_uppercase() + &f[1..],
            };
            format!("{end}{field}")
        }
        None => name.to_string(),
    };
    format!("{name}: {}", error.reason)
}

fn params(v: &Values) -> Result<ControllerParams, String> {
    let counts = v.integer(vr::ENCODER_COUNTS_PER_REV);
    if counts <= 0 {
        return Err(format!("encoderCountsPerRev: must be > 0, got {counts}"));
    }
    let odometry = v.integer(vr::ODOMETRY_METHOD);
    let odometry_method = OdometryMethod::from_code(odometry).ok_or(format!("odometryMethod: must be 0, 1 or 2, got {odometry}"))?;
    let limit = v.integer(vr::LIMIT_MODE);
    let limit_mode = LimitMode::from_code(limit).ok_or(format!("limitMode: must be 0 or 1, got {limit}"))?;
    let end = |x, y, theta, curvature, rate| SplineEnd { x: v.real(x), y: v.real(y), theta: v.real(theta), curvature: v.real(curvature), curvature_rate: v.real(rate) };
    let params = ControllerParams {
        k1: v.real(vr::K1),
        k2: v.real(vr::K2),
        k3: v.real(vr::K3),
        wheel_radius: v.real(vr::WHEEL_RADIUS),
        half_track: v.real(vr::HALF_TRACK),
        sample_time: v.real(vr::SAMPLE_TIME),
        reference_speed: v.real(vr::REFERENCE_SPEED),
        v_max: v.real(vr::V_MAX),
        w_max: v.real(vr::W_MAX),
        encoder_counts_per_rev: counts as u32,
        start: end(vr::START_X, vr::START_Y, vr::START_THETA, vr::START_CURVATURE, vr::START_CURVATURE_RATE),
        goal: end(vr::GOAL_X, vr::GOAL_Y, vr::GOAL_THETA, vr::GOAL_CURVATURE, vr::GOAL_CURVATURE_RATE),
        eta: Some(std::array::from_fn(|i| v.real(vr::ETA1 + i as u32))),
        // The FMU's path is the one segment from start to goal.
        path: None,
        waypoints: Vec::new(),
        initial_estimate: Pose::new(v.real(vr::INITIAL_X), v.real(vr::INITIAL_Y), v.real(vr::INITIAL_THETA)),
        odometry_method,
        limit_mode,
    };
    params.validate().map_err(|e| fmi_name(&e))?;
    Ok(params)
}

/// Writes an output in table order, from [`vr::FIRST_OUTPUT`].
fn write_outputs(o: &ControlOutput, values: &mut Values) {
    let reals = [
        o.wheel_commands.right,
        o.wheel_commands.left,
        o.speed,
        o.turn_rate,
        o.estimate.x,
        o.estimate.y,
        o.estimate.theta,
        o.reference.pose.x,
        o.reference.pose.y,
        o.reference.pose.theta,
        o.reference.speed,
        o.reference.turn_rate,
        o.error.tangential,
        o.error.lateral,
        o.error.heading,
        o.lyapunov,
    ];
    for (i, r) in reals.iter().enumerate() {
        values.set(vr::FIRST_OUTPUT + i as u32, Value::Real(*r));
    }
    let next = vr::FIRST_OUTPUT + reals.len() as u32;
    values.set(next, Value::Boolean(o.limits.any()));
    values.set(next + 1, Value::Boolean(o.reference.finished));
}

impl ControllerModel {
    /// Sample instants closer than this to a time count as at that time (s).
    fn tolerance(&self) -> f64 {
        1e-6 * self.controller.params().sample_time
    }

    fn counts(values: &Values) -> EncoderCounts {
        EncoderCounts { left: values.integer(vr::ENCODER_LEFT), right: values.integer(vr::ENCODER_RIGHT) }
    }
}

impl Model for ControllerModel {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn build(values: &Values) -> Result<Self, String> {
        let controller = SampledController::new(params(values)?).map_err(|e| fmi_name(&e))?;
        Ok(ControllerModel { controller, last: ControlOutput::default() })
    }

    fn update_outputs(&mut self, time: f64, values: &mut Values) {
        let output = if self.controller.next_sample_time() <= time + self.tolerance() {
            // A sample is due now: what it gives for the counts set at this point.
            self.controller.preview(Self::counts(values)).0
        } else {
            self.last
        };
        write_outputs(&output, values);
    }

    fn do_step(&mut self, time: f64, step: f64, values: &Values) -> Result<(), String> {
        let end = time + step;
        let counts = Self::counts(values);
        while self.controller.next_sample_time() < end - self.tolerance() {
            self.last = self.controller.sample(counts);
        }
        Ok(())
    }

    fn save(&self) -> Vec<u8> {
        bincode::serialize(&(self.controller.state(), &self.last)).expect("plain data serializes")
    }

    fn load(&mut self, bytes: &[u8]) -> Result<(), String> {
        let (state, last): (ControllerState, ControlOutput) = bincode::deserialize(bytes).map_err(|e| e.to_string())?;
        self.controller.set_state(state);
        self.last = last;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn value_references_match_the_table() {
        let by_name = |n: &str| INFO.vr(n).unwrap();
        assert_eq!(by_name("encoderCountsPerRev"), vr::ENCODER_COUNTS_PER_REV);
        assert_eq!(by_name("eta1"), vr::ETA1);
        assert_eq!(by_name("startCurvatureRate"), vr::START_CURVATURE_RATE);
        assert_eq!(by_name("initialTheta"), vr::INITIAL_THETA);
        assert_eq!(by_name("limitMode"), vr::LIMIT_MODE);
        assert_eq!(by_name("encoderRight"), vr::ENCODER_RIGHT);
        assert_eq!(by_name("wheelSpeedRightCmd"), vr::FIRST_OUTPUT);
        assert_eq!(by_name("finished") as usize, VARIABLES.len() - 1);
        let defaults = ControllerParams::default();
        assert_eq!(PAPER_CHORD, defaults.eta_or_default()[0]);
    }

    #[test]
    fn invalid_parameters_are_named_as_in_the_model_description() {
        let mut values = Values::start(VARIABLES);
        values.set(vr::WHEEL_RADIUS, Value::Real(-1.0));
        let message = ControllerModel::build(&values).err().unwrap();
        assert!(message.starts_with("wheelRadius: must be > 0"), "{message}");
        let mut values = Values::start(VARIABLES);
        values.set(vr::GOAL_X, Value::Real(0.0));
        values.set(vr::GOAL_Y, Value::Real(0.0));
        assert!(ControllerModel::build(&values).err().unwrap().starts_with("goalX, goalY"));
        let mut values = Values::start(VARIABLES);
        values.set(vr::ETA1 + 1, Value::Real(0.0));
        assert!(ControllerModel::build(&values).err().unwrap().starts_with("eta2"));
        let mut values = Values::start(VARIABLES);
        values.set(vr::INITIAL_THETA, Value::Real(f64::INFINITY));
        assert!(ControllerModel::build(&values).err().unwrap().starts_with("initialTheta"));
    }
}
