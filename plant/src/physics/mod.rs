//! The physics plant: a differential-drive AGV on rapier2d (top-down plane), with tire slip, a castor that
//! swivels on a pin with Coulomb friction, DC motors with gearboxes, wheel-speed PI loops and quantised encoders
//! on the motor shafts.
//!
//! Per physics step (default 1 ms): the PI loops (at their own period) set the motor voltages; the motor
//! currents advance exactly; the tire forces and the pin's friction follow from the slip velocities, linearly
//! implicit in the slip so that the stiff slip modes (wheels ~ 0.24 ms, the castor's swivel ~ 0.06 ms) stay
//! stable and consistent; the wheel spins and the castor's swivel advance; rapier integrates the chassis.

pub mod brush;
pub mod castor;
mod contact;
pub mod drive;
pub mod floor;
pub mod loads;
pub mod measuring;
pub mod params;
mod plant;
pub mod tire;
mod truth;

pub use loads::NormalLoads;
pub use plant::{PhysicsPlant, StateError};
pub use truth::{GroundTruth, WheelTruth};
