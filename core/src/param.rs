//! Parameter refusals and the range checks every model's parameters go through: a value outside the range in
//! which it makes physical and numerical sense is refused by name, rather than turning a run into NaN or a hang.

use std::fmt;

/// A parameter that was refused, and why.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError {
    /// The parameter's name, as in the scenario file.
    pub name: String,
    /// What is wrong with it.
    pub reason: String,
}

impl ParamError {
    /// An error about parameter `name`.
    pub fn new(name: impl Into<String>, reason: impl Into<String>) -> Self {
        ParamError { name: name.into(), reason: reason.into() }
    }

    /// The same refusal named under `prefix` (`physics_plant` turns `physics_step` into
    /// `physics_plant.physics_step`), for a part's parameters inside a larger whole.
    pub fn under(self, prefix: &str) -> Self {
        ParamError { name: format!("{prefix}.{}", self.name), reason: self.reason }
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "parameter `{}`: {}", self.name, self.reason)
    }
}

impl std::error::Error for ParamError {}

/// Refuses NaN and infinities.
pub fn finite(name: &str, value: f64) -> Result<(), ParamError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(ParamError::new(name, format!("must be a finite number, got {value}")))
    }
}

/// Refuses values that are not finite and > 0.
pub fn positive(name: &str, value: f64) -> Result<(), ParamError> {
    finite(name, value)?;
    if value > 0.0 {
        Ok(())
    } else {
        Err(ParamError::new(name, format!("must be > 0, got {value}")))
    }
}

/// Refuses values outside `[min, max]` (and NaN): the ranges in which a parameter makes physical and numerical
/// sense, so that an extreme value is refused by name rather than turning the run into NaN or a hang.
pub fn within(name: &str, value: f64, min: f64, max: f64) -> Result<(), ParamError> {
    finite(name, value)?;
    if (min..=max).contains(&value) {
        Ok(())
    } else {
        Err(ParamError::new(name, format!("must be in [{min}, {max}], got {value}")))
    }
}

/// [`within`] for each (name, value, min, max) of `ranges`, each refusal named under `section`.
pub fn all_within(section: &str, ranges: &[(&str, f64, f64, f64)]) -> Result<(), ParamError> {
    for (name, value, min, max) in ranges {
        within(name, *value, *min, *max).map_err(|e| e.under(section))?;
    }
    Ok(())
}

/// Most encoder counts per revolution of any encoder: 2^24.
pub const MAX_COUNTS_PER_REV: u32 = 1 << 24;

/// Refuses counts per revolution outside [1, [`MAX_COUNTS_PER_REV`]].
pub fn counts_per_rev(name: &str, value: u32) -> Result<(), ParamError> {
    if (1..=MAX_COUNTS_PER_REV).contains(&value) {
        Ok(())
    } else {
        Err(ParamError::new(name, format!("must be in [1, {MAX_COUNTS_PER_REV}], got {value}")))
    }
}

/// Largest |coordinate| of a pose or waypoint (m): a 1000 km floor, well inside f64 precision at the
/// millimetre.
pub const MAX_COORDINATE: f64 = 1e6;
/// Largest |heading| (rad), unwrapped.
pub const MAX_HEADING: f64 = 1e6;
/// Largest |curvature| of a path end (1/m): a 1 mm radius.
pub const MAX_CURVATURE: f64 = 1e3;
/// Largest |curvature derivative| of a path end (1/m^2).
pub const MAX_CURVATURE_RATE: f64 = 1e6;
/// Largest |eta| of the eta^3 spline (m).
pub const MAX_ETA: f64 = 1e7;
