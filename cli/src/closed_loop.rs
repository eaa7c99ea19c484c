//! The native closed loop: the sampled controller and a plant, exchanging counts and setpoints every Ts.

use crate::scenario::{Coupling, PlantKind, Scenario};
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
    if !row.truth.is_finite() || !c.estimate.is_finite() || !(c.wheel_commands.right.is_finite() && c.wheel_commands.left.is_finite()) {
        return Some(format!("non-finite state at t = {t} s"));
    }
    if row.detail.is_some_and(|d| d.wheels.iter().any(|w| !(w.speed.is_finite() && w.current.is_finite()))) {
        return Some(format!("non-finite wheel state at t = {t} s"));
    }
    let off = row.truth.distance(&c.reference.pose);
    (off > RUNAWAY_DISTANCE).then(|| format!("ran away: {off:.1} m from the reference at t = {t} s"))
}

/// Runs `scenario` to its stop time.
pub fn run(scenario: &Scenario) -> Result<Run, ParamError> {
    let scenario = scenario.resolved()?;
    let mut controller = SampledController::new(scenario.controller.clone())?;
    let mut plant: Box<dyn Plant> = match scenario.plant {
        PlantKind::Ideal => Box::new(IdealPlant::new(scenario.ideal_plant.clone())?),
        PlantKind::Physics => Box::new(PhysicsPlant::new(scenario.physics_plant.clone()).map_err(|e| ParamError::new(format!("physics_plant.{}", e.name), e.reason))?),
    };
    let duration = controller.trajectory().duration();
    let stop = scenario.stop_time.unwrap_or(duration + 5.0);
    let ts = scenario.controller.sample_time;
    // Samples at k Ts for k Ts <= stop (with a little slack for rounding of stop / Ts).
    let samples = (stop / ts + 1e-9).floor() as u64 + 1;
    let mut rows = Vec::with_capacity(samples as usize);
    // The counts the controller's inputs held before this point's exchange (its start values at first).
    let mut held_counts = agv_controller::odometry::EncoderCounts::default();
    for _ in 0..samples {
        let truth = plant.pose();
        let counts = plant.encoder_counts();
        // Jacobi: the plant reads the controller's outputs before the new counts are set.
        let stale = controller.preview(held_counts).0;
        let control = controller.sample(counts);
        held_counts = counts;
        let row = Row { control, truth, detail: plant.ground_truth() };
        rows.push(row);
        if let Some(why) = divergence(&row) {
            return Ok(Run { path_length: controller.trajectory().path().length(), duration, scenario, rows, diverged: Some(why) });
        }
        let commands = match scenario.coupling {
            Coupling::GaussSeidel => control.wheel_commands,
            Coupling::Jacobi => stale.wheel_commands,
        };
        plant.step(ts, commands);
    }
    Ok(Run { path_length: controller.trajectory().path().length(), duration, scenario, rows, diverged: None })
}
