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

/// The slip speeds (m/s) of full adhesion and of the start of sliding at rolling speed `rolling` (m/s, |r w|).
fn thresholds(tire: &Tire, rolling: f64) -> (f64, f64) {
    let v_adh = tire.v_adhesion_min.max(tire.adhesion_ratio * rolling);
    (v_adh, tire.v_slide_min.max(tire.slide_ratio * rolling).max(1.5 * v_adh))
}

/// The friction coefficient at slip speed `slip` (m/s), rolling speed `rolling` (m/s, |r w|).
/// C1: rises as mu_a x (2 - x) to mu_a at v_adh (slope 2 mu_a / v_adh at 0, zero at v_adh), falls by a
/// smoothstep to mu_s at v_slide, then stays at mu_s.
pub fn friction_coefficient(tire: &Tire, grip: Grip, slip: f64, rolling: f64) -> f64 {
    let (v_adh, v_slide) = thresholds(tire, rolling);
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

/// How many physics steps ahead and back [`near_peak`] looks: a slip below the peak counts when, moving as it moved
/// over the last step, it would reach the peak within this many steps, or did that many steps ago. A hard stop's
/// skid (40 kg, 0.2 m/s, mu 0.5) comes out 0.018 mm short at 1 ms against 1/64 ms (`plant/examples/stop_study.rs`),
/// as with every step from a quarter of the adhesion slip sub-stepped (0.020 mm, agv 0.6.0), which costs 1.45x on
/// the default matrix's floors of mu 0.1 and 0.15, against 1.09x. In the default matrix's oscillating cell (40 kg,
/// 0.2 m/s, mu 0.3) the median goal distance at 1 ms is +3.5 % [-3.6, +12.4] off 1/16 ms's over 1000 replicates,
/// against +4.5 % [-3.5, +15.8] with 0.6.0's rule and +11.2 % [+1.9, +21.2] looking ahead only (agv 0.7.0;
/// book/src/physics/verification.md).
pub const NEAR_PEAK_LOOKAHEAD: f64 = 3.0;

/// True when a contact's grip is breaking, or about to, or has just come back: its slip speed `slip` (m/s, the
/// magnitude) at rolling speed `rolling` (m/s) lies past the peak, from the adhesion slip v_adh to the start of
/// sliding, or below the peak and moving by `change` (m/s a physics step, either sign) so fast that it passes v_adh
/// within [`NEAR_PEAK_LOOKAHEAD`] steps either way. Past the peak the coefficient falls from mu_a to mu_s, so there
/// the slip is unstable: it runs away at about r^2 |dF/ds| / J (about 600 1/s at its steepest for a 60 kg cell at
/// mu 0.3 / 0.225: the 1 ms step's order), and when it starts to run away decides how far the wheel spins. On the
/// way back from a spin the slip falls through the law's stiff rising branch (a time constant of about 0.24 ms),
/// and when it regains the grip decides how much of the spin is lost: looking ahead only, a whole step there put the
/// oscillating cell's median 11 % off. The plant sub-steps a step that starts in either
/// (`PhysicsParams::peak_substeps`). A slip that sits below the peak (a wheel driving on a slippery floor) is
/// stable, and its steps are not cut.
pub fn near_peak(tire: &Tire, slip: f64, change: f64, rolling: f64) -> bool {
    let (v_adh, v_slide) = thresholds(tire, rolling);
    slip <= v_slide && slip + NEAR_PEAK_LOOKAHEAD * change.abs() >= v_adh
}

/// The secant stiffness k = mu(|s|) Fz / |s| (N per m/s) of the force F = -k s, finite at |s| = 0.
pub fn secant_stiffness(tire: &Tire, grip: Grip, slip: f64, rolling: f64, normal_load: f64) -> f64 {
    let (v_adh, _) = thresholds(tire, rolling);
    if slip < 1e-9 * v_adh {
        2.0 * grip.mu_adhesion * normal_load / v_adh
    } else {
        friction_coefficient(tire, grip, slip, rolling) * normal_load / slip
    }
}

/// The slope d mu / d slip (per m/s) of [`friction_coefficient`] at slip speed `slip` (m/s), the rolling speed
/// held.
pub fn friction_slope(tire: &Tire, grip: Grip, slip: f64, rolling: f64) -> f64 {
    let (v_adh, v_slide) = thresholds(tire, rolling);
    if slip < v_adh {
        grip.mu_adhesion * (2.0 - 2.0 * slip / v_adh) / v_adh
    } else if slip < v_slide {
        let x = (slip - v_adh) / (v_slide - v_adh);
        (grip.mu_slide - grip.mu_adhesion) * 6.0 * x * (1.0 - x) / (v_slide - v_adh)
    } else {
        0.0
    }
}

/// The least stiffness of [`linearised`], as a share of the secant: past the law's peak the tangent is 0 or
/// negative, and an explicit force there lets a wheel's slip (its own mode, tau ~ 0.24 ms) run through zero in
/// one step when it grips again. The floor slows a Newton iteration past the peak, but not where it ends: the
/// plant iterates until the law's force holds at the step's end slip (`PhysicsPlant`'s `solve_regularised`).
pub const SECANT_FLOOR: f64 = 0.5;

/// The force law linearised about the slip `slip` (m/s, body frame: along, across the wheel) for a linearly
/// implicit step: per direction a stiffness k >= 0 (N per m/s) and a preload p (N) with F = -k s - p, equal to
/// the law's force at `slip` and with its tangent there (the diagonal of the law's Jacobian), but never below
/// [`SECANT_FLOOR`] times the secant.
///
/// Why the tangent, not the secant k = mu Fz / |s|: with the secant the step's slip is a fixed-point iteration
/// s <- F / k(s) that converges at the rate x / (2 - x), x = |s| / v_adh, so in a hard start or stop
/// (x ~ 0.9) the slip lagged the force for tens of steps, and the drift depended on the physics step. The
/// tangent is a Newton step. The plant repeats it about the slip each solve ends with until the step converges.
pub fn linearised(tire: &Tire, grip: Grip, slip: (f64, f64), rolling: f64, normal_load: f64) -> [(f64, f64); 2] {
    let magnitude = slip.0.hypot(slip.1);
    let secant = secant_stiffness(tire, grip, magnitude, rolling, normal_load);
    let (v_adh, _) = thresholds(tire, rolling);
    if magnitude < 1e-9 * v_adh {
        return [(secant, 0.0), (secant, 0.0)];
    }
    let tangent = friction_slope(tire, grip, magnitude, rolling) * normal_load;
    let (ux, uy) = (slip.0 / magnitude, slip.1 / magnitude);
    let floor = SECANT_FLOOR * secant;
    let along = (tangent * ux * ux + secant * uy * uy).max(floor);
    let across = (tangent * uy * uy + secant * ux * ux).max(floor);
    [(along, (secant - along) * slip.0), (across, (secant - across) * slip.1)]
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

    #[test]
    fn a_slip_is_near_the_peak_past_it_or_moving_through_it_either_way() {
        let tire = Tire::default();
        let (v_adh, v_slide) = thresholds(&tire, 0.0);
        let near = |slip: f64, change: f64| near_peak(&tire, slip * v_adh, change * v_adh, 0.0);
        // Past the peak, up to the slide, whatever it does; sliding, or sitting below the peak, not.
        assert!(near(1.0, 0.0) && near(0.5 * (1.0 + v_slide / v_adh), -0.5));
        assert!(!near(1.01 * v_slide / v_adh, 0.0));
        assert!(!near(0.8, 0.0) && !near(0.99, 0.0));
        // Below it, moving by so much a step that it passes v_adh within the lookahead's steps, up (about to break)
        // or down (just come back from a spin); slower, not.
        let fast = 0.21 / NEAR_PEAK_LOOKAHEAD;
        assert!(near(0.8, fast) && near(0.8, -fast));
        assert!(!near(0.8, 0.19 / NEAR_PEAK_LOOKAHEAD) && !near(0.8, -0.19 / NEAR_PEAK_LOOKAHEAD));
    }

    #[test]
    fn the_linearisation_has_the_law_s_force_and_its_tangent() {
        let tire = Tire::default();
        let grip = Grip { mu_adhesion: tire.mu_adhesion, mu_slide: tire.mu_slide };
        let (load, rolling) = (66.7, 0.05);
        let force = |s: (f64, f64)| {
            let m = s.0.hypot(s.1);
            let f = friction_coefficient(&tire, grip, m, rolling) * load;
            (-f * s.0 / m, -f * s.1 / m)
        };
        // Along a purely longitudinal slip in the rising part: the force, and the tangent by a central difference.
        for x in [0.05, 0.3, 0.6, 0.9] {
            let s = (x * tire.v_adhesion_min, 0.0);
            let [(k, p), _] = linearised(&tire, grip, s, rolling, load);
            assert!((-k * s.0 - p - force(s).0).abs() < 1e-9, "force at x = {x}");
            let h = 1e-9;
            let slope = -(force((s.0 + h, 0.0)).0 - force((s.0 - h, 0.0)).0) / (2.0 * h);
            let expected = slope.max(SECANT_FLOOR * secant_stiffness(&tire, grip, s.0, rolling, load));
            assert!((k - expected).abs() < 1e-5 * expected, "x = {x}: {k} against {expected}");
        }
        // Across the slip the law is its secant; past the peak the stiffness stays at its floor, positive.
        let s = (0.0, 0.5 * tire.v_adhesion_min);
        let [_, (k, p)] = linearised(&tire, grip, s, rolling, load);
        assert!((-k * s.1 - p - force(s).1).abs() < 1e-9);
        let s = (0.02, 0.0);
        let [(k, p), _] = linearised(&tire, grip, s, rolling, load);
        assert!(friction_slope(&tire, grip, 0.02, rolling) < 0.0 && k > 0.0);
        assert!((-k * s.0 - p - force(s).0).abs() < 1e-9);
    }
}
