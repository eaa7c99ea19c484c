//! The physics plant: a differential-drive AGV on rapier2d (top-down plane), with tire slip, a castor on a
//! swivel joint, DC motors with gearboxes, wheel-speed PI loops and quantised encoders on the motor shafts.
//!
//! Per physics step (default 1 ms): the PI loops (at their own period) set the motor voltages; the motor
//! currents advance exactly; the tire forces follow from the slip velocities, linearly implicit in the slip so
//! that the stiff slip mode (tau ~ 0.6 ms) stays stable; the wheel spins advance; rapier integrates the chassis
//! and the castor body, joined by a revolute joint whose velocity motor with bounded torque is the swivel's
//! Coulomb friction.

mod contact;
pub mod drive;
pub mod floor;
pub mod loads;
pub mod params;
mod plant;
pub mod tire;
mod truth;

pub use loads::NormalLoads;
pub use plant::{PhysicsPlant, StateError};
pub use truth::{GroundTruth, WheelTruth};
