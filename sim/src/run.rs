//! A whole run: the loop stepped sample by sample from t = 0 to the stop time, one logged row per sample.

use crate::closed_loop::{ClosedLoop, LoopController, LoopPlant};
use crate::error::SimError;
use crate::sample::Sample;
use crate::scenario::{PlantKind, Scenario};
use agv_controller::trajectory::Trajectory;
use agv_controller::SampledController;
use agv_plant::{IdealPlant, PhysicsPlant, Plant};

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
    pub rows: Vec<Sample>,
    /// Why the run stopped early: a non-finite state, or the robot more than [`RUNAWAY_DISTANCE`] from the
    /// reference. `None`: it ran to its stop time.
    pub diverged: Option<String>,
    /// Why a watcher stopped the run before its stop time because its outcome was decided (see [`run_watched`]);
    /// `None`: it was not stopped.
    pub stopped: Option<String>,
}

/// Watches each row of a run as it is logged: `Some(why)` stops the run there.
pub type Watch<'a> = &'a mut dyn FnMut(&Sample) -> Option<String>;

/// Distance (m) between the true pose and the reference beyond which a run has run away.
pub const RUNAWAY_DISTANCE: f64 = 10.0;

/// Why `row` ends the run, if it does.
fn divergence(row: &Sample) -> Option<String> {
    let c = &row.control;
    let t = c.time;
    let commands_finite = c.wheel_commands.right.is_finite() && c.wheel_commands.left.is_finite();
    if !row.truth.is_finite() || !c.estimate.is_finite() || !commands_finite {
        return Some(format!("non-finite state at t = {t} s"));
    }
    if row.detail.is_some_and(|d| d.wheels.iter().any(|w| !(w.speed.is_finite() && w.current.is_finite()))) {
        return Some(format!("non-finite wheel state at t = {t} s"));
    }
    let off = row.truth.distance(&c.reference.pose);
    (off > RUNAWAY_DISTANCE).then(|| format!("ran away: {off:.1} m from the reference at t = {t} s"))
}

/// The native plant of a resolved scenario.
fn native_plant(scenario: &Scenario) -> Result<Box<dyn Plant>, SimError> {
    Ok(match scenario.plant {
        PlantKind::Ideal => {
            Box::new(IdealPlant::new(scenario.ideal_plant.clone()).map_err(|e| e.under("ideal_plant"))?)
        }
        PlantKind::Physics => {
            Box::new(PhysicsPlant::new(scenario.physics_plant.clone()).map_err(|e| e.under("physics_plant"))?)
        }
    })
}

/// Runs `scenario` to its stop time, natively.
pub fn run(scenario: &Scenario) -> Result<Run, SimError> {
    run_watched(scenario, &mut |_| None)
}

/// Runs `scenario` natively until its stop time or until `watch` stops it.
pub fn run_watched(scenario: &Scenario, watch: Watch) -> Result<Run, SimError> {
    let scenario = scenario.resolved()?;
    let controller = SampledController::new(scenario.controller.clone())?;
    let trajectory = controller.trajectory().clone();
    let plant = native_plant(&scenario)?;
    Ok(run_loop_watched(scenario, &trajectory, controller, plant, watch))
}

/// The run of a resolved `scenario` (reference `trajectory`) with any controller and plant: the loop's exchange
/// every Ts, until the stop time or a divergence. An error of the controller or the plant (an FMU call that
/// failed) ends it as diverged, with its message.
pub fn run_loop(
    scenario: Scenario,
    trajectory: &Trajectory,
    controller: impl LoopController,
    plant: impl LoopPlant,
) -> Run {
    run_loop_watched(scenario, trajectory, controller, plant, &mut |_| None)
}

/// [`run_loop`], with `watch` seeing each row: the run ends at the row it stops, marked `stopped`.
pub fn run_loop_watched(
    scenario: Scenario,
    trajectory: &Trajectory,
    controller: impl LoopController,
    plant: impl LoopPlant,
    watch: Watch,
) -> Run {
    let duration = trajectory.duration();
    let path_length = trajectory.path().length();
    // The path starts after the controller's standstill (none for the encoders).
    let stop = scenario.stop_time.unwrap_or(scenario.controller.path_delay() + duration + 5.0);
    let ts = scenario.controller.sample_time;
    // Samples at k Ts for k Ts <= stop (with a little slack for rounding of stop / Ts).
    let samples = (stop / ts + 1e-9).floor() as u64 + 1;
    let mut rows = Vec::with_capacity(samples as usize);
    let mut closed = ClosedLoop::new(controller, plant, scenario.coupling);
    let (mut diverged, mut stopped) = (None, None);
    for _ in 0..samples {
        let row = match closed.exchange() {
            Ok(row) => row,
            Err(failure) => {
                diverged = Some(format!("an FMU call failed: {failure}"));
                break;
            }
        };
        rows.push(row);
        if let Some(why) = divergence(&row) {
            diverged = Some(why);
            break;
        }
        if let Some(why) = watch(&row) {
            stopped = Some(why);
            break;
        }
        if let Err(failure) = closed.hold(ts) {
            diverged = Some(format!("an FMU call failed: {failure}"));
            break;
        }
    }
    Run { path_length, duration, scenario, rows, diverged, stopped }
}
