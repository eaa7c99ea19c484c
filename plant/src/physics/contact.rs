//! The tire forces and the castor's swivel friction of one physics step, solved together: backward Euler on the
//! linearised slip-velocity law of all contact directions at once, coupled through the chassis (3 DOF), each
//! drive wheel's spin and the castor's swivel (its own rotational degree of freedom, about a pin whose Coulomb
//! friction sticks or slides).
//!
//! Each direction j has a force F_j = -k_j s_j(t + dt) - p_j, the tyre law linearised about the current slip
//! (`tire::linearised`: its tangent stiffness k_j and the preload p_j that keeps its force there; the plant
//! solves again about each solve's end slip until the law holds there, Newton's method on the step). The slip
//! at the end of the step is s_j = s0_j + dt sum_i A_ji F_i (+ dt A_jT T), with s0 the slip without these forces,
//! A = J M^-1 J^T the mobility (slip acceleration per unit force) and T the swivel friction torque on the castor
//! (-T on the chassis). So (I + dt K A) F = -K s0 - p. At steady state this is the law's force whatever dt; an
//! explicit force diverges once k dt / m_eff > 2 (tau ~ 0.6 ms for a wheel, 0.06 ms for the castor's swivel here,
//! plant-physics notes). The pin sticks when the torque that keeps the swivel rate at zero is within the friction
//! limit; else it slides with the limit torque, the sign of the sticking one (one friction degree of freedom
//! coupled positive definitely: the sliding solution's torque has that sign).

use rapier2d_f64::prelude::nalgebra::{Matrix6, SMatrix, SVector, Vector6};

/// Force directions solved together: right wheel x, y, left wheel x, y, castor along, across its wheel.
pub const DIRECTIONS: usize = 6;

/// One contact direction.
#[derive(Clone, Copy, Debug, Default)]
pub struct Direction {
    /// Point where the force acts on the chassis, relative to its centre of mass, body frame (m): the wheel's
    /// contact point, or the castor's swivel pin (the castor has no mass of its own in translation).
    pub lever: (f64, f64),
    /// Unit direction, body frame.
    pub unit: (f64, f64),
    /// Secant stiffness k (N per m/s).
    pub stiffness: f64,
    /// Slip velocity at the end of the step without the tire forces (m/s).
    pub free_slip: f64,
    /// Mobility of a drive wheel's spin along this direction (1/kg): r^2 / J, 0 where there is none.
    pub own_mobility: f64,
    /// Force (N) the contact holds whatever its slip this step: the brush tyre's tread deflection; the force is
    /// F = -k s - preload. 0 for the regularised law.
    pub preload: f64,
    /// Slip velocity per unit of the castor's absolute yaw rate (m/s per rad/s): -trail across the castor wheel,
    /// 0 elsewhere.
    pub castor_lever: f64,
}

/// The chassis's mass (kg) and yaw inertia about its centre of mass (kg m^2).
#[derive(Clone, Copy, Debug)]
pub struct Chassis {
    /// Mass.
    pub mass: f64,
    /// Yaw inertia.
    pub inertia: f64,
}

/// The castor's swivel over the step.
#[derive(Clone, Copy, Debug)]
pub struct Swivel {
    /// The castor's yaw inertia about its swivel axis (kg m^2).
    pub inertia: f64,
    /// Coulomb friction torque of the pin (N m); 0 for a free pin.
    pub friction: f64,
    /// Swivel rate (castor yaw rate less the chassis's, rad/s) at the end of the step without the forces.
    pub free_rate: f64,
}

/// The forces of one step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Solution {
    /// Force along each direction (N).
    pub forces: [f64; DIRECTIONS],
    /// Friction torque of the pin on the castor (N m); the chassis gets its opposite.
    pub swivel_torque: f64,
}

impl Chassis {
    /// Velocity change along `a` per unit impulse along `b` (1/kg), through the rigid chassis.
    fn mobility(&self, a: &Direction, b: &Direction) -> f64 {
        (a.unit.0 * b.unit.0 + a.unit.1 * b.unit.1) / self.mass + moment(a) * moment(b) / self.inertia
    }
}

/// The yaw moment arm of a unit force along `d` (m).
fn moment(d: &Direction) -> f64 {
    d.lever.0 * d.unit.1 - d.lever.1 * d.unit.0
}

/// The mobility between two directions (1/kg): chassis, the wheel's own spin, the castor's yaw.
fn direction_mobility(a: &Direction, b: &Direction, same: bool, chassis: Chassis, swivel: &Swivel) -> f64 {
    let own = if same { a.own_mobility } else { 0.0 };
    chassis.mobility(a, b) + own + a.castor_lever * b.castor_lever / swivel.inertia
}

/// Swivel-rate change per unit force along `d` (rad/s per N s): the castor turns by its lever, the chassis by the
/// force's moment. By symmetry it is also the slip change along `d` per unit swivel torque.
fn swivel_mobility(d: &Direction, chassis: Chassis, swivel: &Swivel) -> f64 {
    d.castor_lever / swivel.inertia - moment(d) / chassis.inertia
}

/// Adds to each direction's free slip what an external force `force` (N, body frame) at `lever` (m from the centre
/// of mass) does to it over a step of `dt` (s): the solve must see every force that rapier will integrate.
pub fn add_external(
    directions: &mut [Direction; DIRECTIONS],
    chassis: Chassis,
    lever: (f64, f64),
    force: (f64, f64),
    dt: f64,
) {
    let magnitude = force.0.hypot(force.1);
    if magnitude == 0.0 {
        return;
    }
    let pull = Direction { lever, unit: (force.0 / magnitude, force.1 / magnitude), ..Default::default() };
    for d in directions.iter_mut() {
        d.free_slip += dt * magnitude * chassis.mobility(d, &pull);
    }
}

/// The forces over a step of `dt` (s).
pub fn solve(directions: &[Direction; DIRECTIONS], chassis: Chassis, swivel: Swivel, dt: f64) -> Solution {
    if swivel.friction > 0.0 {
        // Stick: the swivel rate ends at zero, for whatever torque that takes.
        let mut system = SMatrix::<f64, 7, 7>::zeros();
        let mut rhs = SVector::<f64, 7>::zeros();
        for (row, a) in directions.iter().enumerate() {
            for (col, b) in directions.iter().enumerate() {
                system[(row, col)] = dt * a.stiffness * direction_mobility(a, b, row == col, chassis, &swivel);
            }
            system[(row, row)] += 1.0;
            system[(row, 6)] = dt * a.stiffness * swivel_mobility(a, chassis, &swivel);
            system[(6, row)] = dt * swivel_mobility(a, chassis, &swivel);
            rhs[row] = -a.stiffness * a.free_slip - a.preload;
        }
        system[(6, 6)] = dt * (1.0 / swivel.inertia + 1.0 / chassis.inertia);
        rhs[6] = -swivel.free_rate;
        if let Some(x) = system.lu().solve(&rhs) {
            if x[6].abs() <= swivel.friction {
                return Solution { forces: std::array::from_fn(|i| x[i]), swivel_torque: x[6] };
            }
            return with_torque(directions, chassis, &swivel, dt, swivel.friction.copysign(x[6]));
        }
    }
    // A free pin, or (never for positive stiffnesses) a singular stick system: the pin slides against the rate.
    let torque = if swivel.friction > 0.0 { -swivel.friction.copysign(swivel.free_rate) } else { 0.0 };
    with_torque(directions, chassis, &swivel, dt, torque)
}

/// The tire forces for a given swivel friction torque (N m).
fn with_torque(
    directions: &[Direction; DIRECTIONS],
    chassis: Chassis,
    swivel: &Swivel,
    dt: f64,
    torque: f64,
) -> Solution {
    let mut system = Matrix6::<f64>::identity();
    for (row, a) in directions.iter().enumerate() {
        for (col, b) in directions.iter().enumerate() {
            system[(row, col)] += dt * a.stiffness * direction_mobility(a, b, row == col, chassis, swivel);
        }
    }
    let rhs = Vector6::from_fn(|row, _| {
        let a = &directions[row];
        -a.stiffness * (a.free_slip + dt * swivel_mobility(a, chassis, swivel) * torque) - a.preload
    });
    // I + dt K A is K-weighted positive definite, so LU succeeds; fall back to the explicit force if not.
    let solution = system.lu().solve(&rhs).unwrap_or(rhs);
    Solution { forces: std::array::from_fn(|i| solution[i]), swivel_torque: torque }
}

#[cfg(test)]
mod tests {
    use super::*;

    const FREE: Swivel = Swivel { inertia: 5e-4, friction: 0.0, free_rate: 0.0 };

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
            let f = solve(&d, chassis, FREE, dt).forces;
            assert!((f[0] - force).abs() < 1e-9, "dt {dt}: {} vs {force}", f[0]);
        }
    }

    /// A castor dragged sideways: `pull` is the lateral slip its wheel would have with no force. Returns the
    /// solution and the swivel rate it ends the step with.
    fn dragged_castor(friction: f64, pull: f64) -> (Solution, f64) {
        let chassis = Chassis { mass: 20.0, inertia: 0.4 };
        let swivel = Swivel { inertia: 5e-4, friction, free_rate: 0.0 };
        let mut d = [Direction::default(); DIRECTIONS];
        d[5] = Direction {
            lever: (0.2, 0.0),
            unit: (0.0, 1.0),
            stiffness: 1e4,
            free_slip: pull,
            own_mobility: 0.0,
            preload: 0.0,
            castor_lever: -0.03,
        };
        let dt = 1e-3;
        let s = solve(&d, chassis, swivel, dt);
        let rate = swivel.free_rate
            + dt * (swivel_mobility(&d[5], chassis, &swivel) * s.forces[5]
                + (1.0 / swivel.inertia + 1.0 / chassis.inertia) * s.swivel_torque);
        (s, rate)
    }

    #[test]
    fn the_swivel_sticks_below_its_friction_and_slides_at_it_above() {
        // A small pull: the pin holds, the swivel rate ends at zero, the torque within the limit.
        let (stuck, rate) = dragged_castor(0.03, 1e-5);
        assert!(stuck.swivel_torque.abs() < 0.03, "{stuck:?}");
        assert!(rate.abs() < 1e-9, "swivel rate {rate}");
        assert!(stuck.forces[5] < 0.0, "the tire pushes back: {stuck:?}");
        // A large pull: the pin slides at its friction limit, and the castor turns.
        let (sliding, rate) = dragged_castor(0.03, 0.05);
        assert_eq!(sliding.swivel_torque.abs(), 0.03);
        assert!(rate.abs() > 1e-3, "swivel rate {rate}");
        // The friction opposes the swivelling: torque and rate of opposite signs.
        assert!(sliding.swivel_torque * rate < 0.0, "{sliding:?} at rate {rate}");
        // A free pin passes no torque.
        assert_eq!(dragged_castor(0.0, 0.05).0.swivel_torque, 0.0);
    }
}
