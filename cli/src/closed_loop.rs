//! The native closed loop: the sampled controller and a plant, exchanging counts and setpoints every Ts.

use crate::scenario::{Coupling, PlantKind, Scenario};
use agv_controller::kinematics::WheelSpeeds;
use agv_controller::odometry::EncoderCounts;
use agv_controller::trajectory::Trajectory;
use agv_controller::{ControlOutput, ParamError, Pose, SampledController};
use agv_plant::physics::GroundTruth;
use agv_plant::{IdealPlant, PhysicsPlant, Plant};

/// One logged controller sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Row {
    /// What the controller computed.
    pub control: ControlOutput,
    /// The plant's true pose at the sample instant.
    pub truth: Pose,
    /// The physics plant's ground truth at the sample instant.
    pub detail: Option<GroundTruth>,
}

/// A finished run.
#[derive(Clone, Debug)]
pub struct Run {
    /// The scenario as run (initial pose applied).
    pub scenario: Scenario,
    /// Path length (m).
    pub path_length: f64,
    /// Time (s) the reference takes to the goal.
    pub duration: f64,
    /// One row per sample, t = 0, Ts, 2 Ts, ... up to the stop time, or up to the sample that diverged.
    pub rows: Vec<Row>,
    /// Why the run stopped early: a non-finite state, or the robot more than [`RUNAWAY_DISTANCE`] from the
    /// reference. `None`: it ran to its stop time.
    pub diverged: Option<String>,
}

/// Distance (m) between the true pose and the reference beyond which a run has run away.
pub const RUNAWAY_DISTANCE: f64 = 10.0;

/// Why `row` ends the run, if it does.
fn divergence(row: &Row) -> Option<String> {
    let c = &row.control;
    let t = c.time;
    if !row.truth.is_finite()
        || !c.estimate.is_finite()
        || !(c.wheel_commands.right.is_finite() && c.wheel_commands.left.is_finite())
    {
        return Some(format!("non-finite state at t = {t} s"));
    }
    if row.detail.is_some_and(|d| d.wheels.iter().any(|w| !(w.speed.is_finite() && w.current.is_finite()))) {
        return Some(format!("non-finite wheel state at t = {t} s"));
    }
    let off = row.truth.distance(&c.reference.pose);
    (off > RUNAWAY_DISTANCE).then(|| format!("ran away: {off:.1} m from the reference at t = {t} s"))
}

/// What the closed loop needs of a controller: its output at the current sample instant for some counts, and
/// taking that sample. The native [`SampledController`] is one; a controller FMU is another.
pub trait LoopController {
    /// What the sample due now would output for `counts`, without taking it.
    fn preview(&mut self, counts: EncoderCounts) -> Result<ControlOutput, String>;
    /// Takes the sample due now with `counts` and advances to the next sample instant.
    fn sample(&mut self, counts: EncoderCounts) -> Result<ControlOutput, String>;
}

impl LoopController for SampledController {
    fn preview(&mut self, counts: EncoderCounts) -> Result<ControlOutput, String> {
        Ok(SampledController::preview(self, counts).0)
    }
    fn sample(&mut self, counts: EncoderCounts) -> Result<ControlOutput, String> {
        Ok(SampledController::sample(self, counts))
    }
}

/// What the closed loop needs of a plant at a communication point. The native plants never fail a step; a plant
/// FMU can.
pub trait LoopPlant {
    /// True pose, encoder counts and (for the physics plant) the ground truth now.
    fn observe(&mut self) -> Result<(Pose, EncoderCounts, Option<GroundTruth>), String>;
    /// Advances by `dt` (s) with the wheel-speed setpoints `commands` held.
    fn advance(&mut self, dt: f64, commands: WheelSpeeds) -> Result<(), String>;
}

impl LoopPlant for Box<dyn Plant> {
    fn observe(&mut self) -> Result<(Pose, EncoderCounts, Option<GroundTruth>), String> {
        Ok((self.pose(), self.encoder_counts(), self.ground_truth()))
    }
    fn advance(&mut self, dt: f64, commands: WheelSpeeds) -> Result<(), String> {
        self.step(dt, commands);
        Ok(())
    }
}

/// Runs `scenario` to its stop time, natively.
pub fn run(scenario: &Scenario) -> Result<Run, ParamError> {
    let scenario = scenario.resolved()?;
    let mut controller = SampledController::new(scenario.controller.clone())?;
    let mut plant: Box<dyn Plant> = match scenario.plant {
        PlantKind::Ideal => Box::new(IdealPlant::new(scenario.ideal_plant.clone())?),
        PlantKind::Physics => Box::new(
            PhysicsPlant::new(scenario.physics_plant.clone())
                .map_err(|e| ParamError::new(format!("physics_plant.{}", e.name), e.reason))?,
        ),
    };
    let trajectory = controller.trajectory().clone();
    Ok(run_loop(scenario, &trajectory, &mut controller, &mut plant))
}

/// The closed loop of a resolved `scenario` (reference `trajectory`) with any controller and plant: the
/// exchange of counts and setpoints every Ts, Gauss-Seidel or Jacobi, until the stop time or a divergence. An
/// error of the controller or the plant (an FMU call that failed) ends it as diverged, with its message.
pub fn run_loop(
    scenario: Scenario,
    trajectory: &Trajectory,
    controller: &mut dyn LoopController,
    plant: &mut dyn LoopPlant,
) -> Run {
    let duration = trajectory.duration();
    let path_length = trajectory.path().length();
    let stop = scenario.stop_time.unwrap_or(duration + 5.0);
    let ts = scenario.controller.sample_time;
    // Samples at k Ts for k Ts <= stop (with a little slack for rounding of stop / Ts).
    let samples = (stop / ts + 1e-9).floor() as u64 + 1;
    let mut rows = Vec::with_capacity(samples as usize);
    // The counts the controller's inputs held before this point's exchange (its start values at first).
    let mut held_counts = EncoderCounts::default();
    let mut exchange = |rows: &mut Vec<Row>| -> Result<Option<String>, String> {
        let (truth, counts, detail) = plant.observe()?;
        // Jacobi: the plant reads the controller's outputs before the new counts are set.
        let stale = match scenario.coupling {
            Coupling::Jacobi => Some(controller.preview(held_counts)?),
            Coupling::GaussSeidel => None,
        };
        let control = controller.sample(counts)?;
        held_counts = counts;
        let row = Row { control, truth, detail };
        rows.push(row);
        if let Some(why) = divergence(&row) {
            return Ok(Some(why));
        }
        plant.advance(ts, stale.map_or(control.wheel_commands, |s| s.wheel_commands))?;
        Ok(None)
    };
    let mut diverged = None;
    for _ in 0..samples {
        match exchange(&mut rows) {
            Ok(None) => {}
            Ok(Some(why)) => {
                diverged = Some(why);
                break;
            }
            Err(failure) => {
                diverged = Some(format!("an FMU call failed: {failure}"));
                break;
            }
        }
    }
    Run { path_length, duration, scenario, rows, diverged }
}
