//! The vocabulary that the AGV's controller and its plants share, and nothing else: neither knows the other,
//! both know this. Units are SI throughout: metres, seconds, radians; equation numbers refer to the paper
//! (`shared/paper`).
//!
//! - [`pose`]: a planar pose; [`angle`]: wrapping and sinc.
//! - [`wheels`]: one value per drive wheel (right, left); [`counts`]: encoder counts.
//! - [`kinematics`]: wheel speeds from (v, w) (eq. 4) and back (eq. 11, 12).
//! - [`dead_reckoning`]: a pose advanced by an arc (eq. 13, midpoint, exact arc).
//! - [`marker`]: floor markers and the marker reader's readings.
//! - [`param`]: parameter refusals and range checks.

pub mod angle;
pub mod counts;
pub mod dead_reckoning;
pub mod kinematics;
pub mod marker;
pub mod param;
pub mod pose;
pub mod wheels;

pub use param::ParamError;
pub use pose::Pose;
