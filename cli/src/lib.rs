//! The library behind the `agv` program: scenarios, the native closed loop and its outputs, and the
//! slip-robustness matrix.

pub mod closed_loop;
#[cfg(feature = "fmu-engine")]
pub mod fmu_engine;
pub mod matrix;
pub mod output;
pub mod plot;
pub mod scenario;
pub mod summary;

pub use closed_loop::{run, Row, Run};
pub use scenario::Scenario;
pub use summary::Summary;
