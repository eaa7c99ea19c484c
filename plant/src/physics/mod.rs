//! The physics plant: a differential-drive AGV on rapier2d (top-down plane), with tire slip, a castor on a
//! swivel joint, DC motors with gearboxes, wheel-speed PI loops and quantised encoders on the motor shafts.
//!
//! Per physics step (default 1 ms): the PI loops (at their own period) set the motor voltages; the motor
//! currents advance exactly; the tire forces follow from the slip velocities, linearly implicit in the slip so
//! that the stiff slip mode (tau ~ 0.6 ms) stays stable; the wheel spins advance; rapier integrates the chassis
//! and the castor body, joined by a revolute joint whose velocity motor with bounded torque is the swivel's
//! Coulomb friction.

pub mod drive;
pub mod floor;
pub mod params;
pub mod tire;
mod truth;

use crate::encoder;
use crate::Plant;
use agv_controller::angle::wrap_angle;
use agv_controller::kinematics::WheelSpeeds;
use agv_controller::odometry::EncoderCounts;
use agv_controller::params::ParamError;
use agv_controller::Pose;
use drive::DriveState;
use floor::Floor;
use params::PhysicsParams;
use rapier2d_f64::prelude::*;
use serde::{Deserialize, Serialize};
use rapier2d_f64::prelude::nalgebra::{Matrix4, Vector4};
use tire::{implicit_force, secant_stiffness};
pub use truth::{GroundTruth, WheelTruth};

/// Rolling speed (m/s) below which the castor's rolling resistance is smoothed (tanh).
const ROLLING_SMOOTHING: f64 = 0.005;

/// Normal loads (N) from the static weight distribution over the three contacts.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct NormalLoads {
    /// Right wheel.
    pub right: f64,
    /// Left wheel.
    pub left: f64,
    /// Castor.
    pub castor: f64,
}

/// The whole plant; serializes completely (rapier world and own state) and continues bit-identically.
#[derive(Serialize, Deserialize)]
pub struct PhysicsPlant {
    params: PhysicsParams,
    world: PhysicsWorld,
    chassis: RigidBodyHandle,
    castor: RigidBodyHandle,
    /// Right (0) and left (1) drives.
    drives: [DriveState; 2],
    setpoints: WheelSpeeds,
    /// Time since the PI loops last ran (s).
    loop_elapsed: f64,
    /// Unwrapped heading of the chassis (rad).
    heading: f64,
    loads: NormalLoads,
    /// Chassis mass and yaw inertia about its centre of mass, payload included.
    mass: f64,
    inertia: f64,
    /// Centre of mass in the body frame (m).
    com: [f64; 2],
    truth: GroundTruth,
    time: f64,
    #[serde(skip)]
    floor: Option<Floor>,
}

impl PhysicsPlant {
    /// Builds the plant at rest at its initial pose. Refuses invalid parameters.
    pub fn new(params: PhysicsParams) -> Result<Self, ParamError> {
        params.validate()?;
        let b = &params.body;
        let mass = b.mass + b.payload_mass;
        let com = [(b.mass * b.com_x + b.payload_mass * b.payload_x) / mass, (b.mass * b.com_y + b.payload_mass * b.payload_y) / mass];
        // Parallel-axis theorem: both parts' inertias about the joint centre of mass.
        let d2 = |x: f64, y: f64| (x - com[0]).powi(2) + (y - com[1]).powi(2);
        let inertia = b.inertia + b.mass * d2(b.com_x, b.com_y) + b.payload_inertia + b.payload_mass * d2(b.payload_x, b.payload_y);
        let loads = normal_loads(&params, mass, com);
        if loads.right <= 0.0 || loads.left <= 0.0 || loads.castor <= 0.0 {
            return Err(ParamError::new("body", format!("the centre of mass ({:.3}, {:.3}) m lies outside the support triangle: the robot would tip", com[0], com[1])));
        }

        let mut world = PhysicsWorld::new();
        world.gravity = Vector::ZERO;
        world.integration_parameters.dt = params.physics_step;
        let p = params.initial_pose;
        let chassis = world.bodies.insert(
            RigidBodyBuilder::dynamic()
                .translation(Vector::new(p.x, p.y))
                .rotation(p.theta)
                .additional_mass_properties(MassProperties::new(Vector::new(com[0], com[1]), mass, inertia))
                .can_sleep(false)
                .build(),
        );
        let c = &params.castor;
        let (s, co) = p.theta.sin_cos();
        let swivel = Vector::new(p.x + co * c.swivel_x - s * c.swivel_y, p.y + s * c.swivel_x + co * c.swivel_y);
        let castor = world.bodies.insert(
            RigidBodyBuilder::dynamic()
                .translation(swivel)
                .rotation(p.theta + c.initial_angle)
                .additional_mass_properties(MassProperties::new(Vector::ZERO, c.mass, c.inertia))
                .can_sleep(false)
                .build(),
        );
        let joint = RevoluteJointBuilder::new()
            .local_anchor1(Vector::new(c.swivel_x, c.swivel_y))
            .local_anchor2(Vector::ZERO)
            .motor_model(MotorModel::ForceBased)
            .motor_velocity(0.0, 1e3)
            .motor_max_force(c.swivel_friction);
        world.impulse_joints.insert(chassis, castor, joint, true);
        let floor = Some(Floor::new(&params.tire, &params.zones));
        Ok(PhysicsPlant {
            world,
            chassis,
            castor,
            drives: [DriveState::default(); 2],
            setpoints: WheelSpeeds::default(),
            loop_elapsed: f64::INFINITY,
            heading: p.theta,
            loads,
            mass,
            inertia,
            com,
            truth: GroundTruth::default(),
            time: 0.0,
            floor,
            params,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &PhysicsParams {
        &self.params
    }

    /// Time since the start (s).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Static normal loads.
    pub fn normal_loads(&self) -> NormalLoads {
        self.loads
    }

    /// Everything measurable about the plant now.
    pub fn truth(&self) -> &GroundTruth {
        &self.truth
    }

    /// Serializes the whole state.
    pub fn save(&self) -> Vec<u8> {
        bincode::serialize(self).expect("the plant serializes")
    }

    /// Restores a state made by [`PhysicsPlant::save`].
    pub fn load(bytes: &[u8]) -> Result<Self, String> {
        let mut plant: PhysicsPlant = bincode::deserialize(bytes).map_err(|e| e.to_string())?;
        plant.params.validate().map_err(|e| e.to_string())?;
        plant.floor = Some(Floor::new(&plant.params.tire, &plant.params.zones));
        Ok(plant)
    }

    /// Replaces the held wheel-speed setpoints (rad/s).
    pub fn set_setpoints(&mut self, setpoints: WheelSpeeds) {
        self.setpoints = setpoints;
    }

    /// Advances by `duration` (s) in equal physics steps no longer than the physics step.
    pub fn advance(&mut self, duration: f64) {
        if !(duration > 0.0) {
            return;
        }
        let steps = (duration / self.params.physics_step - 1e-9).ceil().max(1.0) as u64;
        let dt = duration / steps as f64;
        for _ in 0..steps {
            self.physics_step(dt);
        }
    }

    fn physics_step(&mut self, dt: f64) {
        let params = &self.params;
        // The PI loops run at their own period, with the setpoints held.
        self.loop_elapsed += dt;
        if self.loop_elapsed >= params.speed_loop.period * (1.0 - 1e-9) {
            self.loop_elapsed = 0.0;
            let setpoints = [self.setpoints.right, self.setpoints.left];
            for (drive, setpoint) in self.drives.iter_mut().zip(setpoints) {
                drive.update_speed_loop(setpoint, &params.speed_loop);
            }
        }
        let floor = self.floor.as_ref().expect("floor built at construction and load");
        let body = &self.world.bodies[self.chassis];
        let position = body.translation();
        let angle = body.rotation().angle();
        let (sin, cos) = angle.sin_cos();
        let to_world = |x: f64, y: f64| Vector::new(position.x + cos * x - sin * y, position.y + sin * x + cos * y);
        let to_body = |v: Vector| (cos * v.x + sin * v.y, -sin * v.x + cos * v.y);
        let drive_params = &params.drive;
        let inertia = DriveState::inertia(drive_params);

        // The castor first: lateral tire force and rolling resistance at the contact, a trail behind the swivel,
        // implicit against the castor body's own effective mass (smaller than with the chassis behind it:
        // never overshoots).
        let castor = &self.world.bodies[self.castor];
        let castor_angle = castor.rotation().angle();
        let (cs, cc) = castor_angle.sin_cos();
        let c = &params.castor;
        let swivel = castor.translation();
        let contact = Vector::new(swivel.x - c.trail * cc, swivel.y - c.trail * cs);
        let v = castor.velocity_at_point(contact);
        let (v_long, v_lat) = (cc * v.x + cs * v.y, -cs * v.x + cc * v.y);
        let grip = floor.grip_at(contact.x, contact.y);
        let castor_load = self.loads.castor;
        let k_lat = secant_stiffness(&params.tire, grip, v_lat.abs(), v_long.abs(), castor_load);
        let m_lat = 1.0 / (1.0 / c.mass + c.trail * c.trail / c.inertia);
        let f_lat = implicit_force(k_lat, v_lat, dt, m_lat).clamp(-grip.mu_adhesion * castor_load, grip.mu_adhesion * castor_load);
        let resistance = c.rolling_resistance * castor_load;
        let k_long = if v_long.abs() > 1e-12 { resistance * (v_long.abs() / ROLLING_SMOOTHING).tanh() / v_long.abs() } else { resistance / ROLLING_SMOOTHING };
        let f_long = implicit_force(k_long, v_long, dt, c.mass);
        let castor_force = Vector::new(cc * f_long - cs * f_lat, cs * f_long + cc * f_lat);

        // The drive wheels: backward Euler on the linearised tire forces of both wheels together, coupled
        // through the chassis (3 DOF) and each wheel's spin: (I + dt K G) F = -K s0, where s0 is the slip
        // velocity the step would end with without these forces and G maps forces to slip accelerations.
        // At steady state this gives F = -k s exactly, whatever dt.
        let radii = [params.wheel_radius_right, params.wheel_radius_left];
        let sides = [-params.half_track, params.half_track];
        let loads = [self.loads.right, self.loads.left];
        let (mass, yaw_inertia, com) = (self.mass, self.inertia, self.com);
        // Lever arms of the contacts from the centre of mass, and of the castor's force at the swivel.
        let lever = |y: f64| (-com[0], y - com[1]);
        // Rate of change of the body-frame velocity component `d` (0 x, 1 y) at lever (rx, ry) per unit force
        // along `e` at lever (qx, qy).
        let coupling = |(rx, ry): (f64, f64), d: usize, (qx, qy): (f64, f64), e: usize| {
            let arm = |(x, y): (f64, f64), k: usize| if k == 0 { -y } else { x };
            (if d == e { 1.0 / mass } else { 0.0 }) + arm((rx, ry), d) * arm((qx, qy), e) / yaw_inertia
        };
        let castor_body = to_body(castor_force);
        let castor_lever = (c.swivel_x - com[0], c.swivel_y - com[1]);
        let mut torques = [0.0; 2];
        let mut stiffness = [0.0; 4];
        let mut s0 = [0.0; 4];
        let mut contact_velocity = [(0.0, 0.0); 2];
        let mut grips = [grip; 2];
        for i in 0..2 {
            let (r, y) = (radii[i], sides[i]);
            let drive = &mut self.drives[i];
            torques[i] = drive.motor_torque(drive_params, dt);
            let point = to_world(0.0, y);
            let (vx, vy) = to_body(body.velocity_at_point(point));
            contact_velocity[i] = (vx, vy);
            grips[i] = floor.grip_at(point.x, point.y);
            let rolling = (r * drive.wheel_speed).abs();
            let k = secant_stiffness(&params.tire, grips[i], (vx - r * drive.wheel_speed).hypot(vy), rolling, loads[i]);
            stiffness[2 * i] = k;
            stiffness[2 * i + 1] = k;
            // Known accelerations over the step: the castor's force on the chassis, the motor torque on the spin.
            let l = lever(y);
            let castor_effect = |d: usize| coupling(l, d, castor_lever, 0) * castor_body.0 + coupling(l, d, castor_lever, 1) * castor_body.1;
            s0[2 * i] = vx + dt * castor_effect(0) - r * (drive.wheel_speed + dt * torques[i] / inertia);
            s0[2 * i + 1] = vy + dt * castor_effect(1);
        }
        let mut system = Matrix4::<f64>::identity();
        for row in 0..4 {
            let (j, d) = (row / 2, row % 2);
            for col in 0..4 {
                let (i, e) = (col / 2, col % 2);
                let mut g = coupling(lever(sides[j]), d, lever(sides[i]), e);
                if row == col && d == 0 {
                    // The wheel's own spin: a force F_x decelerates it by r F_x / J, raising the slip by r^2 F_x / J.
                    g += radii[j] * radii[j] / inertia;
                }
                system[(row, col)] += dt * stiffness[row] * g;
            }
        }
        let rhs = Vector4::from_fn(|row, _| -stiffness[row] * s0[row]);
        let solution = system.lu().solve(&rhs).unwrap_or(rhs);
        let mut forces = [(Vector::ZERO, Vector::ZERO); 2];
        for i in 0..2 {
            let (mut fx, mut fy) = (solution[2 * i], solution[2 * i + 1]);
            // Never beyond the friction circle of the peak coefficient.
            let limit = grips[i].mu_adhesion * loads[i];
            let magnitude = fx.hypot(fy);
            if magnitude > limit {
                fx *= limit / magnitude;
                fy *= limit / magnitude;
            }
            let r = radii[i];
            let drive = &mut self.drives[i];
            let previous = drive.wheel_speed;
            drive.wheel_speed += dt * (torques[i] - r * fx) / inertia;
            drive.wheel_angle += 0.5 * dt * (previous + drive.wheel_speed);
            forces[i] = (Vector::new(cos * fx - sin * fy, sin * fx + cos * fy), to_world(0.0, sides[i]));
            let (vx, vy) = contact_velocity[i];
            self.truth.wheels[i] = WheelTruth::new(vx, vy, r, drive, drive_params, fx, fy);
        }

        // User forces persist in rapier: clear them (and the torques that add_force_at_point adds) every step.
        let chassis = &mut self.world.bodies[self.chassis];
        chassis.reset_forces(false);
        chassis.reset_torques(false);
        for (force, point) in forces {
            chassis.add_force_at_point(force, point, false);
        }
        let castor = &mut self.world.bodies[self.castor];
        castor.reset_forces(false);
        castor.reset_torques(false);
        castor.add_force_at_point(castor_force, contact, false);

        self.world.integration_parameters.dt = dt;
        self.world.step();
        self.time += dt;

        let body = &self.world.bodies[self.chassis];
        let new_angle = body.rotation().angle();
        self.heading += wrap_angle(new_angle - angle);
        let castor_heading = self.world.bodies[self.castor].rotation().angle();
        // Velocity of C (the body origin), not of the centre of mass.
        let velocity = body.velocity_at_point(body.translation());
        let (s2, c2) = new_angle.sin_cos();
        self.truth.pose = Pose::new(body.translation().x, body.translation().y, self.heading);
        self.truth.forward_speed = c2 * velocity.x + s2 * velocity.y;
        self.truth.lateral_speed = -s2 * velocity.x + c2 * velocity.y;
        self.truth.turn_rate = body.angvel();
        self.truth.castor_angle = wrap_angle(castor_heading - new_angle);
        self.truth.castor_lateral_force = f_lat;
        let cpm = params.encoder_counts_per_motor_rev;
        self.truth.encoders = EncoderCounts {
            right: encoder::counts(self.drives[0].motor_angle(drive_params), cpm),
            left: encoder::counts(self.drives[1].motor_angle(drive_params), cpm),
        };
    }
}

/// Static weight distribution over the two wheels (at y = -+b on the axle) and the castor (at its swivel).
fn normal_loads(params: &PhysicsParams, mass: f64, com: [f64; 2]) -> NormalLoads {
    let weight = mass * params.gravity;
    let castor = weight * com[0] / params.castor.swivel_x;
    let wheels = weight - castor;
    // Moments about the x axis; the castor's y offset shifts load between the wheels.
    let roll = (weight * com[1] - castor * params.castor.swivel_y) / (2.0 * params.half_track);
    NormalLoads { right: 0.5 * wheels - roll, left: 0.5 * wheels + roll, castor }
}

impl Plant for PhysicsPlant {
    fn step(&mut self, dt: f64, setpoints: WheelSpeeds) {
        self.set_setpoints(setpoints);
        self.advance(dt);
    }
    fn encoder_counts(&self) -> EncoderCounts {
        self.truth.encoders
    }
    fn pose(&self) -> Pose {
        self.truth.pose
    }
    fn ground_truth(&self) -> Option<GroundTruth> {
        Some(self.truth)
    }
}
