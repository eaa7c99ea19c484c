//! `agv calibrate`: Borenstein and Feng's UMBmark (the bidirectional square test), the correction of the
//! controller's wheel radii and half track it gives, the gyro's scale factor from the same runs, and the files
//! of a calibration.

pub mod error;
pub mod files;
pub mod gyro_scale;
pub mod plot;
pub mod umbmark;

pub use error::CalibrateError;
