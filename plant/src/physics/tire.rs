//! Tire force from slip velocity, after Modelica PlanarMechanics' SlipBasedWheelJoint: finite and smooth at
//! standstill (no division by the rolling speed), combined slip and the friction circle by construction.

use super::params::Tire;

/// Friction coefficients where the wheel stands (the floor's, or a zone's).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grip {
    /// Adhesion (peak) coefficient.
    pub mu_adhesion: f64,
    /// Sliding coefficient.
    pub mu_slide: f64,
}

/// The friction coefficient at slip speed `slip` (m/s), rolling speed `rolling` (m/s, |r w|).
/// C1: rises as mu_a x (2 - x) to mu_a at v_adh (slope 2 mu_a / v_adh at 0, zero at v_adh), falls by a
/// smoothstep to mu_s at v_slide, then stays at mu_s.
pub fn friction_coefficient(tire: &Tire, grip: Grip, slip: f64, rolling: f64) -> f64 {
    let v_adh = tire.v_adhesion_min.max(tire.adhesion_ratio * rolling);
    let v_slide = tire.v_slide_min.max(tire.slide_ratio * rolling).max(1.5 * v_adh);
    if slip < v_adh {
        let x = slip / v_adh;
        grip.mu_adhesion * x * (2.0 - x)
    } else if slip < v_slide {
        let x = (slip - v_adh) / (v_slide - v_adh);
        grip.mu_adhesion + (grip.mu_slide - grip.mu_adhesion) * x * x * (3.0 - 2.0 * x)
    } else {
        grip.mu_slide
    }
}

/// The secant stiffness k = mu(|s|) Fz / |s| (N per m/s) of the force F = -k s, finite at |s| = 0.
pub fn secant_stiffness(tire: &Tire, grip: Grip, slip: f64, rolling: f64, normal_load: f64) -> f64 {
    let v_adh = tire.v_adhesion_min.max(tire.adhesion_ratio * rolling);
    if slip < 1e-9 * v_adh {
        2.0 * grip.mu_adhesion * normal_load / v_adh
    } else {
        friction_coefficient(tire, grip, slip, rolling) * normal_load / slip
    }
}

/// The grip under `load` (N): friction falls as the load rises (tire load sensitivity, degressive as in
/// Pacejka's load-dependent peak friction), mu = mu_0 (1 - c (Fz / Fz0 - 1)), never below 30 % of mu_0.
pub fn load_adjusted(tire: &Tire, grip: Grip, load: f64) -> Grip {
    let factor = (1.0 - tire.load_sensitivity * (load / tire.nominal_load - 1.0)).max(0.3);
    Grip { mu_adhesion: grip.mu_adhesion * factor, mu_slide: grip.mu_slide * factor }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn friction_curve_is_continuous_and_bounded() {
        let tire = Tire::default();
        let grip = Grip { mu_adhesion: tire.mu_adhesion, mu_slide: tire.mu_slide };
        let mut previous = 0.0;
        for i in 1..2000 {
            let s = i as f64 * 1e-4;
            let mu = friction_coefficient(&tire, grip, s, 0.05);
            assert!((mu - previous).abs() < 0.02, "jump at {s}");
            assert!(mu <= tire.mu_adhesion + 1e-12 && mu >= 0.0);
            previous = mu;
        }
        assert_eq!(friction_coefficient(&tire, grip, 1.0, 0.05), tire.mu_slide);
        assert!((friction_coefficient(&tire, grip, tire.v_adhesion_min, 0.0) - tire.mu_adhesion).abs() < 1e-15);
        let k0 = secant_stiffness(&tire, grip, 0.0, 0.0, 100.0);
        let k1 = secant_stiffness(&tire, grip, 1e-7, 0.0, 100.0);
        assert!((k0 - k1).abs() / k0 < 1e-4, "{k0} vs {k1}");
    }
}
