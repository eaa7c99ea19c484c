//! `agv calibrate`: Borenstein and Feng's UMBmark (the bidirectional square test), the correction of the
//! controller's wheel radii and half track it gives, and the files of a calibration.

pub mod error;
pub mod files;
pub mod plot;
pub mod umbmark;

pub use error::CalibrateError;
