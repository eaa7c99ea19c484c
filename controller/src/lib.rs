//! The trajectory-tracking controller of a differential-drive AGV, after the paper
//! "Designed of nonlinear controller for Automated Guided Vehicle" (`shared/paper`).
//!
//! Units are SI throughout: metres, seconds, radians. Equation numbers refer to the paper.
//!
//! - [`spline`]: the eta^3-spline path segment (Piazzi et al., IEEE T-RO 23(5), 2007) and [`path`] of several.
//! - [`presets`]: named paths for test matrices (the paper's, UMBmark both ways, lane change, figure eight).
//! - [`trajectory`]: the reference point moving along the path (eq. 5), at constant speed or on a
//!   [`profile`] limited in acceleration, jerk, lateral acceleration and friction.
//! - [`tracking`]: tracking errors in the robot frame (eq. 6) and the Lyapunov function (eq. 8).
//! - [`law`]: the control law (eq. 10) and [`limits`] on v and w.
//! - [`kinematics`]: wheel speeds from (v, w) (eq. 4) and back (eq. 11, 12).
//! - [`odometry`]: pose from encoder counts (eq. 13, with midpoint and exact-arc options).
//! - [`sampled`]: all of the above run once per sample time Ts, allocation-free.
//!
//! The crate knows nothing of plants, FMI, files or the command line.

pub mod ekf;
pub mod estimator;
pub mod fixes;
pub mod law;
pub mod limits;
pub mod mission;
pub mod odometry;
pub mod params;
pub mod path;
pub mod presets;
pub mod profile;
pub mod quadrature;
pub mod sampled;
pub mod spline;
pub mod tracking;
pub mod trajectory;

pub use params::ControllerParams;
pub use sampled::{ControlOutput, SampledController};
