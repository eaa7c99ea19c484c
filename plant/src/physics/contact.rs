//! The tire forces of one physics step, solved together: backward Euler on the linearised slip-velocity law
//! of all contact directions at once, coupled through the chassis (3 DOF) and each contact's own degree of
//! freedom (a drive wheel's spin, the castor's swivel).
//!
//! Each direction j has a force F_j = -k_j s_j(t + dt), k_j the secant stiffness at the current slip. The slip
//! at the end of the step is s_j = s0_j + dt sum_i G_ji F_i, with s0 the slip without these forces and G the
//! mobility (slip acceleration per unit force). So (I + dt K G) F = -K s0. At steady state this is F = -k s
//! whatever dt; an explicit force diverges once k dt / m_eff > 2 (tau ~ 0.6 ms here, plant-physics notes).

use rapier2d_f64::prelude::nalgebra::{Matrix6, Vector6};

/// Force directions solved together: right wheel x, y, left wheel x, y, castor along, across its wheel.
pub const DIRECTIONS: usize = 6;

/// One contact direction.
#[derive(Clone, Copy, Debug, Default)]
pub struct Direction {
    /// Contact point relative to the chassis's centre of mass, body frame (m).
    pub lever: (f64, f64),
    /// Unit direction, body frame.
    pub unit: (f64, f64),
    /// Secant stiffness k (N per m/s).
    pub stiffness: f64,
    /// Slip velocity at the end of the step without the tire forces (m/s).
    pub free_slip: f64,
    /// Mobility of the contact's own degree of freedom along this direction (1/kg): r^2 / J of a wheel's spin,
    /// trail^2 / I of the castor's swivel, 0 where there is none.
    pub own_mobility: f64,
}

/// The chassis's mass (kg) and yaw inertia about its centre of mass (kg m^2).
#[derive(Clone, Copy, Debug)]
pub struct Chassis {
    /// Mass.
    pub mass: f64,
    /// Yaw inertia.
    pub inertia: f64,
}

impl Chassis {
    /// Velocity change along `a` per unit impulse along `b` (1/kg), through the rigid chassis.
    fn mobility(&self, a: &Direction, b: &Direction) -> f64 {
        let moment = |d: &Direction| d.lever.0 * d.unit.1 - d.lever.1 * d.unit.0;
        (a.unit.0 * b.unit.0 + a.unit.1 * b.unit.1) / self.mass + moment(a) * moment(b) / self.inertia
    }
}

/// The forces (N) along each direction over a step of `dt` (s).
pub fn solve(directions: &[Direction; DIRECTIONS], chassis: Chassis, dt: f64) -> [f64; DIRECTIONS] {
    let mut system = Matrix6::<f64>::identity();
    for (row, a) in directions.iter().enumerate() {
        for (col, b) in directions.iter().enumerate() {
            let own = if row == col { a.own_mobility } else { 0.0 };
            system[(row, col)] += dt * a.stiffness * (chassis.mobility(a, b) + own);
        }
    }
    let rhs = Vector6::from_fn(|row, _| -directions[row].stiffness * directions[row].free_slip);
    // I + dt K G is K-weighted positive definite, so LU succeeds; fall back to the explicit force if not.
    let solution = system.lu().solve(&rhs).unwrap_or(rhs);
    std::array::from_fn(|i| solution[i])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steady_state_force_is_k_times_slip_whatever_the_step() {
        // One stiff contact pushing the chassis against a constant external force: at steady state the slip
        // must be F / k, for any dt. Emulate steady state: the free slip equals the slip it ends with.
        let chassis = Chassis { mass: 20.0, inertia: 0.4 };
        for dt in [1e-4, 1e-3, 1e-2] {
            let slip = 1e-3;
            let mut d = [Direction { lever: (0.1, 0.2), unit: (1.0, 0.0), ..Default::default() }; DIRECTIONS];
            for (i, x) in d.iter_mut().enumerate() {
                x.stiffness = if i == 0 { 1e4 } else { 0.0 };
            }
            // With force F the slip rises by dt G F; a steady state needs free_slip = slip - dt G F.
            let g = chassis.mobility(&d[0], &d[0]);
            let force = -1e4 * slip;
            d[0].free_slip = slip - dt * g * force;
            let f = solve(&d, chassis, dt);
            assert!((f[0] - force).abs() < 1e-9, "dt {dt}: {} vs {force}", f[0]);
        }
    }
}
