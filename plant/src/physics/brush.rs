//! The brush tyre (Pacejka, *Tire and Vehicle Dynamics*, 3rd ed., 2012, sec. 3.2, the simple brush model with a
//! parabolic pressure distribution) with a first-order relaxation length (sec. 7.2) for the transient and for
//! standstill.
//!
//! Steady state: the theoretical slip sigma (slip velocity over travel speed) deflects the bristles; the force
//! rises from the slip stiffness C (N per unit slip; here C = c N, with the stiffness coefficient c of the tyre)
//! as F = mu N (3 t - 3 t^2 + t^3), t = |C sigma| / (3 mu N), and stays at mu N from t = 1 (full sliding). With
//! anisotropic stiffnesses C_x, C_y the combined slip enters as the vector (C_x sigma_x, C_y sigma_y), the force
//! points along it and saturates on the friction circle. Its slope at zero slip is C whatever the floor's mu:
//! a slippery floor is not a soft one.
//!
//! Transient: the contact's deflection u (m) follows du/dt = s - |V| u / L (s the slip velocity, V the rolling
//! speed |r w| at which fresh tread enters the contact, L the relaxation length) and sigma = u / L; at steady
//! state u / L = s / |V|, at standstill u integrates s, so the tyre holds a force below mu N as a spring of
//! C / L without creeping.

use serde::{Deserialize, Serialize};

/// The brush tyre's parameters. Defaults: a 102 mm polyurethane (about 95 Shore A) AGV drive wheel, 30 mm wide,
/// 10 mm tread, under about 67 N, all estimates derived as below (no published force-slip data for such wheels).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BrushTire {
    /// Longitudinal slip stiffness per unit load, C_x / N (1 per unit slip): 3.2. Brush theory, C = 2 c_p a^2
    /// (Pacejka eq. 3.8 ff.): tread stiffness per unit length c_p = G w / h = 3e7 N/m^2 (shear modulus G = 10 MPa,
    /// estimate for 95 Shore A polyurethane; w = 30 mm; h = 10 mm); half contact length a = 1.9 mm from Hertz's
    /// line contact (Johnson, *Contact Mechanics*, 1985, eq. 4.45: a = sqrt(4 P R / (pi E*)), P = 67 N / 30 mm,
    /// R = 51 mm, E* = 40 MPa), so C = 217 N, C / N = 3.2 (estimate).
    pub longitudinal_stiffness: f64,
    /// Cornering stiffness per unit load, C_y / N (1 per rad): 3.2, equal to the longitudinal one in the
    /// isotropic brush (estimate).
    pub cornering_stiffness: f64,
    /// Relaxation length L (m): 1.9 mm, the half contact length a, as brush theory without carcass compliance
    /// gives it (Pacejka sec. 7.2; estimate).
    pub relaxation_length: f64,
}

impl Default for BrushTire {
    fn default() -> Self {
        BrushTire { longitudinal_stiffness: 3.2, cornering_stiffness: 3.2, relaxation_length: 1.9e-3 }
    }
}

/// The steady-state brush force magnitude (N) at the normalised slip t = |C sigma| / (3 mu N).
fn magnitude(t: f64, mu_load: f64) -> f64 {
    if t >= 1.0 {
        mu_load
    } else {
        mu_load * t * (3.0 - 3.0 * t + t * t)
    }
}

impl BrushTire {
    /// The steady-state force (N, opposing the slip) at theoretical slip (sigma_x, sigma_y), friction mu and
    /// normal load `load` (N).
    pub fn force(&self, (sx, sy): (f64, f64), mu: f64, load: f64) -> (f64, f64) {
        let (cx, cy) = (self.longitudinal_stiffness * load * sx, self.cornering_stiffness * load * sy);
        let norm = cx.hypot(cy);
        if norm == 0.0 || load <= 0.0 {
            return (0.0, 0.0);
        }
        let f = magnitude(norm / (3.0 * mu * load), mu * load);
        (-f * cx / norm, -f * cy / norm)
    }

    /// The secant stiffnesses (N per unit slip) of each direction at theoretical slip sigma: F_i = -k_i sigma_i;
    /// C_i at zero slip.
    pub fn secant(&self, (sx, sy): (f64, f64), mu: f64, load: f64) -> (f64, f64) {
        if load <= 0.0 {
            return (0.0, 0.0);
        }
        let (kx, ky) = (self.longitudinal_stiffness * load, self.cornering_stiffness * load);
        let norm = (kx * sx).hypot(ky * sy);
        let t = norm / (3.0 * mu * load);
        // F / |C sigma| -> 1 as the slip vanishes.
        let ratio = if t < 1e-12 { 1.0 } else { magnitude(t, mu * load) / norm };
        (kx * ratio, ky * ratio)
    }
}

/// One contact's tread deflection (m) along its two directions, the brush tyre's state.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Tread {
    /// Along the wheel (m).
    pub along: f64,
    /// Across the wheel (m).
    pub across: f64,
}

/// What one direction of a brush contact gives the implicit solve over a step of `dt` (s): the stiffness
/// (N per m/s) on the slip velocity at the end of the step, and the force (N) the deflection already holds.
/// Backward Euler on du/dt = s - |V| u / L with the force -k u / L linearised at the step's start (`secant`, N
/// per unit slip): F = -k / L (u + dt s) / (1 + dt |V| / L).
pub fn implicit(secant: f64, relaxation_length: f64, deflection: f64, speed: f64, dt: f64) -> (f64, f64) {
    let decay = 1.0 + dt * speed.abs() / relaxation_length;
    let per_length = secant / relaxation_length;
    (per_length * dt / decay, per_length * deflection / decay)
}

/// The deflection (m) that holds force `force` (N) at secant stiffness `secant` (N per unit slip).
pub fn deflection_for(force: f64, secant: f64, relaxation_length: f64) -> f64 {
    if secant > 0.0 {
        -force * relaxation_length / secant
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The brush's force by integrating the bristles over a parabolic contact pressure: each bristle at x in
    /// [-a, a] is deflected c_p |sigma| (a - x) since it entered at the leading edge, and holds at most
    /// mu q(x), q = 3 N / (4 a) (1 - (x / a)^2) (Pacejka sec. 3.2.1); midpoint rule.
    fn integrated(c_p: f64, a: f64, sigma: f64, mu: f64, load: f64) -> f64 {
        let n = 200_000;
        let h = 2.0 * a / n as f64;
        (0..n)
            .map(|i| {
                let x = -a + (i as f64 + 0.5) * h;
                let q = 3.0 * load / (4.0 * a) * (1.0 - (x / a).powi(2));
                (c_p * sigma * (a - x)).min(mu * q) * h
            })
            .sum()
    }

    #[test]
    fn the_closed_form_is_the_bristles_integrated_over_the_contact() {
        let (c_p, a, mu, load) = (3e7, 1.9e-3, 0.6, 67.0);
        let c = 2.0 * c_p * a * a;
        let tire = BrushTire { longitudinal_stiffness: c / load, cornering_stiffness: c / load, ..Default::default() };
        for sigma in [1e-4, 1e-3, 0.01, 0.03, 0.06, 0.1, 0.5] {
            let (fx, _) = tire.force((sigma, 0.0), mu, load);
            let expected = integrated(c_p, a, sigma, mu, load);
            assert!((-fx - expected).abs() < 1e-4 * mu * load, "sigma {sigma}: {} vs {expected}", -fx);
        }
        // Full sliding at sigma = 3 mu N / C, mu N beyond.
        let (fx, _) = tire.force((2.0 * 3.0 * mu * load / c, 0.0), mu, load);
        assert_eq!(-fx, mu * load);
    }

    #[test]
    fn the_slope_at_zero_slip_does_not_depend_on_mu_and_combined_slip_stays_on_the_circle() {
        let tire = BrushTire::default();
        let load = 67.0;
        for mu in [0.1, 0.8] {
            let (kx, ky) = tire.secant((0.0, 0.0), mu, load);
            assert_eq!((kx, ky), (3.2 * load, 3.2 * load));
            let (fx, _) = tire.force((1e-6, 0.0), mu, load);
            assert!((-fx / 1e-6 / (3.2 * load) - 1.0).abs() < 1e-4, "mu {mu}");
            let (fx, fy) = tire.force((0.6, 0.8), mu, load);
            assert!((fx.hypot(fy) - mu * load).abs() < 1e-9, "saturated on mu N");
            assert!((fy / fx - 4.0 / 3.0).abs() < 1e-12, "along the slip vector for equal stiffnesses");
        }
        // The secant gives back the force.
        let s = (0.01, -0.02);
        let (kx, ky) = tire.secant(s, 0.5, load);
        let (fx, fy) = tire.force(s, 0.5, load);
        assert!((fx + kx * s.0).abs() < 1e-9 && (fy + ky * s.1).abs() < 1e-9);
    }
}
