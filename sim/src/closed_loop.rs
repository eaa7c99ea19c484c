//! The closed loop, written once: a controller and a plant exchanging sensor readings (encoder counts, the
//! gyro's sum) and wheel-speed setpoints
//! at the controller's sample instants, Gauss-Seidel or Jacobi, the plant holding its setpoints in between.
//! `agv simulate`, the matrix's engines and the AgvSystem FMU all step this one loop.

use crate::sample::Sample;
use crate::scenario::Coupling;
use agv_controller::{ControlOutput, SampledController};
use agv_core::counts::Measurements;
use agv_core::kinematics::WheelSpeeds;
use agv_core::Pose;
use agv_plant::physics::GroundTruth;
use agv_plant::{PhysicsPlant, Plant};

/// A controller or plant call that failed (an FMU that answered an error): the loop cannot go on.
#[derive(Debug, thiserror::Error)]
pub enum StepError {
    /// The controller's sample failed.
    #[error("{0}")]
    Controller(Box<dyn std::error::Error + Send + Sync>),
    /// The plant's step or its observation failed.
    #[error("{0}")]
    Plant(Box<dyn std::error::Error + Send + Sync>),
}

/// What the closed loop needs of a controller: its output at the current sample instant for some sensor
/// readings, and taking that sample. The native [`SampledController`] is one; a controller FMU is another.
pub trait LoopController {
    /// What the sample due now would output for `measured`, without taking it.
    fn preview(&mut self, measured: Measurements) -> Result<ControlOutput, StepError>;
    /// Takes the sample due now with `measured` and advances to the next sample instant.
    fn sample(&mut self, measured: Measurements) -> Result<ControlOutput, StepError>;
}

impl LoopController for SampledController {
    fn preview(&mut self, measured: Measurements) -> Result<ControlOutput, StepError> {
        Ok(SampledController::preview(self, measured).0)
    }
    fn sample(&mut self, measured: Measurements) -> Result<ControlOutput, StepError> {
        Ok(SampledController::sample(self, measured))
    }
}

/// What a plant shows at a communication point: its true pose, its sensors' readings and (for the physics
/// plant) the ground truth.
pub type Observation = (Pose, Measurements, Option<GroundTruth>);

/// What the closed loop needs of a plant at a communication point. The native plants never fail a step; a plant
/// FMU can.
pub trait LoopPlant {
    /// True pose, sensor readings and (for the physics plant) the ground truth now.
    fn observe(&mut self) -> Result<Observation, StepError>;
    /// Advances by `dt` (s) with the wheel-speed setpoints `commands` (rad/s) held.
    fn advance(&mut self, dt: f64, commands: WheelSpeeds) -> Result<(), StepError>;
}

/// A native plant as the loop's plant.
fn observe_native(plant: &dyn Plant) -> Observation {
    (plant.pose(), plant.measurements(), plant.ground_truth())
}

impl LoopPlant for Box<dyn Plant> {
    fn observe(&mut self) -> Result<Observation, StepError> {
        Ok(observe_native(self.as_ref()))
    }
    fn advance(&mut self, dt: f64, commands: WheelSpeeds) -> Result<(), StepError> {
        self.step(dt, commands);
        Ok(())
    }
}

impl LoopPlant for PhysicsPlant {
    fn observe(&mut self) -> Result<Observation, StepError> {
        Ok(observe_native(self))
    }
    fn advance(&mut self, dt: f64, commands: WheelSpeeds) -> Result<(), StepError> {
        self.step(dt, commands);
        Ok(())
    }
}

/// The loop's state between communication points: the parts, and what each holds of the other.
pub struct ClosedLoop<C, P> {
    controller: C,
    plant: P,
    coupling: Coupling,
    /// The readings the controller's inputs held before this point's exchange (its start values at first).
    held: Measurements,
    /// The setpoints the plant holds until the next exchange (rad/s).
    commands: WheelSpeeds,
}

impl<C: LoopController, P: LoopPlant> ClosedLoop<C, P> {
    /// The loop of `controller` and `plant`, before its first exchange.
    pub fn new(controller: C, plant: P, coupling: Coupling) -> Self {
        ClosedLoop { controller, plant, coupling, held: Measurements::default(), commands: WheelSpeeds::default() }
    }

    /// The exchange at a sample instant. Gauss-Seidel: the plant's readings reach the controller, whose
    /// commands reach the plant at once. Jacobi: the plant takes the commands the controller computes from the
    /// readings it held before (one step of delay), as a master that reads both sides' outputs before setting either's
    /// inputs. The row is the sample as logged.
    pub fn exchange(&mut self) -> Result<Sample, StepError> {
        let (truth, measured, detail) = self.plant.observe()?;
        let stale = match self.coupling {
            Coupling::Jacobi => Some(self.controller.preview(self.held)?),
            Coupling::GaussSeidel => None,
        };
        let control = self.controller.sample(measured)?;
        self.held = measured;
        self.commands = stale.map_or(control.wheel_commands, |s| s.wheel_commands);
        Ok(Sample { control, truth, detail, measured })
    }

    /// Advances the plant by `dt` (s) with the setpoints of the last exchange held.
    pub fn hold(&mut self, dt: f64) -> Result<(), StepError> {
        self.plant.advance(dt, self.commands)
    }

    /// Resumes a saved Gauss-Seidel loop: the plant holds `commands` (rad/s) until the next exchange. (A Jacobi
    /// loop would need the readings its controller held too.)
    pub fn hold_commands(&mut self, commands: WheelSpeeds) {
        self.commands = commands;
    }

    /// The controller.
    pub fn controller(&self) -> &C {
        &self.controller
    }

    /// The controller, to change.
    pub fn controller_mut(&mut self) -> &mut C {
        &mut self.controller
    }

    /// The plant.
    pub fn plant(&self) -> &P {
        &self.plant
    }

    /// The plant, to change.
    pub fn plant_mut(&mut self) -> &mut P {
        &mut self.plant
    }
}

impl<P: LoopPlant> ClosedLoop<SampledController, P> {
    /// Advances from `now` to `end` (s), the controller's sample k falling at `start_time + k Ts`: every sample
    /// due on the way is an exchange, its row handed to `on_sample`, the plant held between samples. An instant
    /// within `tolerance` (s) of a sample counts as the sample's, so that a master's rounded step times keep the
    /// samples where they are.
    pub fn advance_to(
        &mut self,
        (start_time, now, end): (f64, f64, f64),
        tolerance: f64,
        on_sample: &mut dyn FnMut(&Sample),
    ) -> Result<(), StepError> {
        let mut now = now;
        while now < end - tolerance {
            if start_time + self.controller.next_sample_time() <= now + tolerance {
                on_sample(&self.exchange()?);
            }
            let next = (start_time + self.controller.next_sample_time()).min(end);
            self.hold(next - now)?;
            now = next;
        }
        Ok(())
    }
}
