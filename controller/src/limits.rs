//! Limits on the commanded speed |v| <= v_max and turn rate |w| <= w_max.

use serde::{Deserialize, Serialize};

/// How (v, w) is brought within the limits.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LimitMode {
    /// Clip v and w each to its limit (default; as the paper's separate v_max and w_max suggest). Changes the
    /// commanded curvature w / v when one of them clips.
    #[default]
    Clip,
    /// Scale (v, w) by one factor so that both fit: keeps the curvature, slows the robot down.
    Scale,
}

impl LimitMode {
    /// Integer code used by the FMU parameter `limitMode`: 0 clip, 1 scale.
    pub fn code(self) -> i32 {
        match self {
            LimitMode::Clip => 0,
            LimitMode::Scale => 1,
        }
    }

    /// The mode of an integer code, if it is one.
    pub fn from_code(code: i32) -> Option<Self> {
        match code {
            0 => Some(LimitMode::Clip),
            1 => Some(LimitMode::Scale),
            _ => None,
        }
    }
}

/// Which limit was active on a sample.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct LimitFlags {
    /// |v| was above v_max.
    pub speed: bool,
    /// |w| was above w_max.
    pub turn_rate: bool,
}

impl LimitFlags {
    /// Either limit active.
    pub fn any(&self) -> bool {
        self.speed || self.turn_rate
    }
}

/// Brings (v, w) within |v| <= v_max (m/s), |w| <= w_max (rad/s).
pub fn apply(mode: LimitMode, v: f64, w: f64, v_max: f64, w_max: f64) -> (f64, f64, LimitFlags) {
    let flags = LimitFlags { speed: v.abs() > v_max, turn_rate: w.abs() > w_max };
    match mode {
        LimitMode::Clip => (v.clamp(-v_max, v_max), w.clamp(-w_max, w_max), flags),
        LimitMode::Scale => {
            let factor = (v.abs() / v_max).max(w.abs() / w_max).max(1.0);
            (v / factor, w / factor, flags)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clip_and_scale() {
        let (v, w, f) = apply(LimitMode::Clip, 0.3, -0.5, 0.2, 0.785);
        assert_eq!((v, w), (0.2, -0.5));
        assert!(f.speed && !f.turn_rate);
        let (v, w, f) = apply(LimitMode::Scale, 0.1, 1.57, 0.2, 0.785);
        assert!((v - 0.05).abs() < 1e-15 && (w - 0.785).abs() < 1e-15);
        assert!((w / v - 15.7).abs() < 1e-12 && f.turn_rate);
        let (v, w, f) = apply(LimitMode::Scale, 0.1, 0.1, 0.2, 0.785);
        assert_eq!((v, w), (0.1, 0.1));
        assert!(!f.any());
    }
}
