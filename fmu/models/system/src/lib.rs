//! AgvSystem: the closed loop in one FMU, the controller and the physics plant coupled Gauss-Seidel inside, as
//! `agv simulate` runs them. Every parameter and output of both parts appears under their part's prefix
//! (`controller.k2`, `plant.frictionCoefficient`, `plant.x`): its table is the parts' tables, not a copy. Its
//! own outputs are the true tracking errors and the odometry drift, which need both parts.

use agv_controller::sampled::ControllerState;
use agv_controller::tracking::TrackingError;
use agv_controller::{ControlOutput, ControllerParams, SampledController};
use agv_core::param::ParamError;
use agv_fmi::model::{Model, ModelInfo, StepTooLong};
use agv_fmi::row::{Binding, Get, Put, Row};
use agv_fmi::variable::{Value, VarType, Variability};
use agv_fmu_controller_model::{check_clock, ControllerModel, ControllerSetup, ROWS as CONTROLLER_ROWS};
use agv_fmu_plant_model::{check_physics_steps, outputs_of, PlantOutputs, PlantSetup, ROWS as PLANT_ROWS};
use agv_plant::physics::StateError;
use agv_plant::{PhysicsPlant, Plant};
use agv_sim::{metrics, ClosedLoop, Coupling, Sample, StepError};
use serde::{Deserialize, Serialize};
use std::sync::LazyLock;

/// The parameters of both parts.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SystemParams {
    /// The controller's, with its map.
    pub controller: ControllerSetup,
    /// The physics plant's, with its floor.
    pub plant: PlantSetup,
}

/// What the closed loop shows at a communication point.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SystemOutputs {
    /// The controller's sample at this instant.
    pub control: ControlOutput,
    /// The plant's ground truth and readings now.
    pub plant: PlantOutputs,
    /// Tracking error (eq. 6) of the true pose against the reference.
    pub true_error: TrackingError,
    /// Distance between the true pose and the odometry estimate (m).
    pub drift: f64,
    /// True heading minus estimated heading, wrapped (rad).
    pub heading_drift: f64,
}

/// A row of AgvSystem's table.
type SystemRow = Row<SystemParams, (), SystemOutputs>;

/// A static string for a name made at run time (the table is made once).
fn leak(text: String) -> &'static str {
    Box::leak(text.into_boxed_str())
}

/// A function object made once for the table.
fn once<T: ?Sized>(value: Box<T>) -> &'static T {
    Box::leak(value)
}

/// The rows of one part, under `prefix` (FMI name) and `key_prefix` (scenario key), reading and writing the
/// part's field of the system's parameters and outputs. Inputs are coupled inside, so they are not rows.
fn part<P: 'static, I: 'static, O: 'static>(
    rows: &'static [Row<P, I, O>],
    prefix: &str,
    key_prefix: &str,
    params: fn(&SystemParams) -> &P,
    params_mut: fn(&mut SystemParams) -> &mut P,
    outputs: fn(&SystemOutputs) -> &O,
    outputs_mut: fn(&mut SystemOutputs) -> &mut O,
) -> Vec<SystemRow> {
    rows.iter()
        .filter_map(|row| {
            let name = leak(format!("{prefix}.{}", row.name));
            let binding = match &row.binding {
                Binding::Parameter { key, get, set } => {
                    let (get, set) = (*get, *set);
                    Binding::Parameter {
                        key: leak(format!("{key_prefix}.{key}")),
                        get: once(Box::new(move |s: &SystemParams| get(params(s)))),
                        set: once(Box::new(move |s: &mut SystemParams, v| set(params_mut(s), v))),
                    }
                }
                Binding::Input { .. } => return None,
                Binding::Output { get, set, .. } => {
                    let (get, set) = (*get, *set);
                    let get: Get<SystemOutputs> = once(Box::new(move |o: &SystemOutputs| get(outputs(o))));
                    let set: Option<Put<SystemOutputs>> = set.map(|set| -> Put<SystemOutputs> {
                        once(Box::new(move |o: &mut SystemOutputs, v| set(outputs_mut(o), v)))
                    });
                    Binding::Output { get, set, depends_on: &[] }
                }
            };
            Some(Row {
                name,
                ty: row.ty,
                variability: row.variability,
                unit: row.unit,
                description: row.description,
                binding,
            })
        })
        .collect()
}

/// The parts' table lengths (AgvController's rows, AgvPlant's) at each release that grew them. AgvSystem's table
/// is the first release's rows of both parts, the loop's own outputs, then each later release's new rows: so its
/// value references are only ever appended as its parts grow, as theirs are. Rows past the last entry go at the
/// end, the controller's before the plant's; record the lengths here when a part has grown, before the other
/// does (`cargo xtask fmu --bless` refuses a description that moves a variable).
const RELEASES: &[(usize, usize)] = &[(149, 152), (149, 153)];

/// The rows `controller` of AgvController's table and `plant` of AgvPlant's, as AgvSystem's.
fn parts(controller: std::ops::Range<usize>, plant: std::ops::Range<usize>) -> Vec<SystemRow> {
    // A part's rows, prefixed and keyed as named, bound to the field `$params` of the parameters and `$outputs`
    // of the outputs.
    macro_rules! part {
        ($rows:expr, $prefix:literal, $key:literal, $params:ident, $outputs:ident) => {
            part($rows, $prefix, $key, |s| &s.$params, |s| &mut s.$params, |o| &o.$outputs, |o| &mut o.$outputs)
        };
    }
    let mut rows = part!(&CONTROLLER_ROWS[controller], "controller", "controller", controller, control);
    rows.extend(part!(&PLANT_ROWS[plant], "plant", "physics_plant", plant, plant));
    rows
}

/// The table: the parts' rows of the first release, the loop's own outputs, then the parts' rows of each
/// later release ([`RELEASES`]).
static ROWS: LazyLock<Vec<SystemRow>> = LazyLock::new(|| {
    let (controller, plant) = RELEASES[0];
    let mut rows = parts(0..controller, 0..plant);
    rows.extend(own_outputs());
    let ends = RELEASES.iter().copied().chain([(CONTROLLER_ROWS.len(), PLANT_ROWS.len())]);
    for ((c0, p0), (c1, p1)) in RELEASES.iter().copied().zip(ends.skip(1)) {
        rows.extend(parts(c0..c1, p0..p1));
    }
    rows
});

/// The loop's own outputs: the true tracking errors and the odometry drift.
fn own_outputs() -> Vec<SystemRow> {
    let own = |name, unit, description, get: Get<SystemOutputs>| {
        Row::output(name, VarType::Real, Variability::Discrete, unit, &[], description, get, None)
    };
    vec![
        own("e1True", "m", "Tangential error of the true pose against the reference (eq. 6 with the truth)", &|o| {
            Value::Real(o.true_error.tangential)
        }),
        own("e2True", "m", "Lateral error of the true pose against the reference (eq. 6 with the truth)", &|o| {
            Value::Real(o.true_error.lateral)
        }),
        own(
            "e3True",
            "rad",
            "Heading error of the true pose against the reference, wrapped (eq. 6 with the truth)",
            &|o| Value::Real(o.true_error.heading),
        ),
        own("drift", "m", "Odometry drift: distance between the true pose and the estimate", &|o| Value::Real(o.drift)),
        own("headingDrift", "rad", "Odometry heading drift: true minus estimated heading, wrapped", &|o| {
            Value::Real(o.heading_drift)
        }),
    ]
}

fn default_experiment() -> (f64, f64, f64) {
    let (start, stop, _) = (ControllerModel::info().default_experiment)();
    (start, stop, ControllerParams::default().sample_time)
}

/// Facts about AgvSystem.
pub static INFO: LazyLock<ModelInfo> = LazyLock::new(|| {
    ModelInfo::new::<SystemModel>(
        "The paper's closed loop in one FMU: the Lyapunov controller and the physics AGV coupled Gauss-Seidel",
        default_experiment,
        DOCUMENTATION,
    )
});

/// Paragraphs of the documentation page.
const DOCUMENTATION: &[&str] = &[
    "AgvController and AgvPlant coupled inside one FMU, exchanging encoder counts and wheel-speed commands at every \
        sample instant (Gauss-Seidel), as agv simulate does: its rows at the sample instants equal the native loop's \
        to the bit.",
    "Every parameter of both parts is here under its part's name (controller.k2, plant.frictionCoefficient); the \
        outputs are both parts' (controller.xEst, plant.x, plant.slipRatioRight...) and the loop's own: the true \
        tracking errors and the odometry drift.",
    "Each doStep takes the controller's samples in it and advances the plant between them. It has no inputs.",
];

/// The closed loop: `agv_sim`'s, Gauss-Seidel, over the native controller and the physics plant.
pub struct SystemModel {
    closed: ClosedLoop<SampledController, PhysicsPlant>,
    /// The last sample's output (the plant holds its commands).
    last: ControlOutput,
    /// Time of sample 0 (s).
    start_time: f64,
}

impl SystemModel {
    fn next_sample_time(&self) -> f64 {
        self.start_time + self.closed.controller().next_sample_time()
    }

    fn tolerance(&self, time: f64) -> f64 {
        1e-6 * self.closed.controller().params().sample_time + 4.0 * f64::EPSILON * time.abs()
    }
}

/// Why AgvSystem refuses a step or a saved state.
#[derive(Debug, thiserror::Error)]
pub enum SystemModelError {
    /// The step spans too many physics steps.
    #[error(transparent)]
    StepTooLong(#[from] StepTooLong),
    /// The closed loop could not go on (the native parts never fail a step).
    #[error(transparent)]
    Loop(#[from] StepError),
    /// The saved state does not decode.
    #[error("{0}")]
    State(#[from] bincode::Error),
    /// The saved plant state does not decode.
    #[error(transparent)]
    PlantState(#[from] StateError),
}

impl Model for SystemModel {
    const NAME: &'static str = "AgvSystem";
    type Params = SystemParams;
    type Inputs = ();
    type Outputs = SystemOutputs;
    type Error = SystemModelError;

    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn rows() -> &'static [SystemRow] {
        &ROWS
    }

    fn build(params: SystemParams, start_time: f64) -> Result<Self, ParamError> {
        let controller_params = params.controller.controller_params().map_err(|e| e.under("controller"))?;
        check_clock(&controller_params, start_time).map_err(|e| e.under("controller"))?;
        let controller = SampledController::new(controller_params).map_err(|e| e.under("controller"))?;
        let plant_params = params.plant.physics_params().map_err(|e| e.under("physics_plant"))?;
        let plant = PhysicsPlant::new(plant_params).map_err(|e| e.under("physics_plant"))?;
        let closed = ClosedLoop::new(controller, plant, Coupling::GaussSeidel);
        Ok(SystemModel { closed, last: ControlOutput::default(), start_time })
    }

    fn check_stop_time(&self, start_time: f64, stop_time: f64) -> Result<(), ParamError> {
        self.closed.controller().params().check_finishes_by(start_time, stop_time, "stopTime")
    }

    fn outputs(&mut self, time: f64, _: &()) -> SystemOutputs {
        let (controller, plant) = (self.closed.controller(), self.closed.plant());
        let due = self.next_sample_time() <= time + self.tolerance(time);
        let measured = plant.measurements();
        let control = if due { controller.preview(measured).0 } else { self.last };
        let shown = outputs_of(plant);
        let truth = &shown.truth;
        SystemOutputs {
            control,
            true_error: metrics::true_error(&truth.pose, &control.reference.pose),
            drift: metrics::position_drift(&truth.pose, &control.estimate),
            heading_drift: metrics::heading_drift(&truth.pose, &control.estimate),
            plant: shown,
        }
    }

    fn do_step(&mut self, time: f64, step: f64, _: &()) -> Result<(), SystemModelError> {
        let end = time + step;
        check_physics_steps(step, self.closed.plant().params().physics_step, "plant.physicsStep")?;
        let tolerance = self.tolerance(end);
        let last = &mut self.last;
        let mut on_sample = |sample: &Sample| *last = sample.control;
        // The native plant and controller never fail a step.
        Ok(self.closed.advance_to((self.start_time, time, end), tolerance, &mut on_sample)?)
    }

    fn save(&self) -> Vec<u8> {
        let saved = SavedLoop {
            controller: self.closed.controller().state().clone(),
            last: self.last,
            plant: self.closed.plant().save(),
        };
        bincode::serialize(&saved).expect("plain data serializes")
    }

    fn load(&mut self, bytes: &[u8]) -> Result<(), SystemModelError> {
        let saved: SavedLoop = bincode::deserialize(bytes)?;
        self.closed.controller_mut().set_state(saved.controller);
        self.last = saved.last;
        *self.closed.plant_mut() = PhysicsPlant::load(&saved.plant)?;
        self.closed.hold_commands(saved.last.wheel_commands);
        Ok(())
    }
}

/// The loop's changing state.
#[derive(Serialize, Deserialize)]
struct SavedLoop {
    controller: ControllerState,
    last: ControlOutput,
    plant: Vec<u8>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_is_both_parts_under_their_names() {
        let info = &*INFO;
        let named = |n: &str| info.vr(n).is_some();
        assert!(
            named("controller.k2")
                && named("plant.frictionCoefficient")
                && named("plant.x")
                && named("controller.xEst")
                && named("drift")
        );
        assert!(!named("controller.encoderLeft") && !named("plant.wheelSpeedRightCmd"));
        assert_eq!(info.variables[info.vr("controller.k2").unwrap() as usize].start, 4000.0);
        let e = SystemModel::build(
            SystemParams {
                plant: PlantSetup {
                    physics: agv_plant::PhysicsParams { physics_step: 5e-324, ..Default::default() },
                    ..Default::default()
                },
                ..Default::default()
            },
            0.0,
        )
        .err()
        .unwrap();
        assert!(agv_fmi::naming::refusal(&ROWS, &e.name, &e.reason).starts_with("plant.physicsStep: must be in"));
    }
}
