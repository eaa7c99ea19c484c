//! The physics plant itself: its state, its construction, and the physics step in its stages.

use super::brush::{self, Tread};
use super::castor::CastorState;
use super::contact;
use super::drive::DriveState;
use super::floor::Floor;
use super::loads::{self, NormalLoads};
use super::measuring::MeasuringState;
use super::params::{PhysicsParams, TireModel};
use super::tire::{self, Grip};
use super::truth::{GroundTruth, WheelTruth};
use crate::beacon_receiver::BeaconReceiver;
use crate::encoder;
use crate::gyro::Gyro;
use crate::marker_reader::MarkerReader;
use crate::Plant;
use agv_core::angle::wrap_angle;
use agv_core::counts::EncoderCounts;
use agv_core::kinematics::WheelSpeeds;
use agv_core::marker::{BeaconReading, MarkerReading};
use agv_core::param::ParamError;
use agv_core::wheels::Wheels;
use agv_core::Pose;
use rapier2d_f64::prelude::*;
use serde::{Deserialize, Serialize};

/// Rolling speed (m/s) below which the castor's rolling resistance is smoothed (tanh).
const ROLLING_SMOOTHING: f64 = 0.005;

/// The regularised law's step is solved until the law's force at the slip the solve ends with differs from the
/// solve's force by less than this share of the contact's peak force mu N.
const NEWTON_TOLERANCE: f64 = 1e-4;

/// Most solves of one step's contacts (the first included): the iteration stops there if not converged.
const MAX_NEWTON_SOLVES: usize = 8;

/// The contacts under the regularised law, by their directions in the solve: (along, across) at each wheel,
/// the castor's across alone (its rolling resistance along is no slip law).
const REGULARISED_CONTACTS: [(Option<usize>, usize); 3] = [(Some(0), 1), (Some(2), 3), (None, 5)];

/// Why a saved state does not restore.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum StateError {
    /// The bytes are not a state of this plant (truncated, of another model or version).
    #[error("not a saved physics plant state: {0}")]
    Unreadable(String),
    /// The state holds parameters the plant refuses.
    #[error(transparent)]
    Param(#[from] ParamError),
}

/// The whole plant; serializes completely (rapier world and own state) and continues bit-identically.
#[derive(Serialize, Deserialize)]
pub struct PhysicsPlant {
    params: PhysicsParams,
    world: PhysicsWorld,
    chassis: RigidBodyHandle,
    castor: CastorState,
    drives: Wheels<DriveState>,
    setpoints: WheelSpeeds,
    /// Time from the PI loops' last run to the start of the next step (s).
    loop_elapsed: f64,
    /// Unwrapped heading of the chassis (rad).
    heading: f64,
    loads: NormalLoads,
    /// Static normal loads, before load transfer.
    static_loads: NormalLoads,
    /// Velocity of the centre of mass at the end of the last step (world frame, m/s), for the load transfer.
    com_velocity: [f64; 2],
    /// Chassis mass and yaw inertia about its centre of mass, payload and the castor's mass at its pin included.
    mass: f64,
    inertia: f64,
    /// Centre of mass in the body frame (m).
    com: [f64; 2],
    truth: GroundTruth,
    /// The yaw-rate gyro on the chassis.
    gyro: Gyro,
    /// The floor-marker reader.
    marker_reader: MarkerReader,
    /// The ultrasonic beacon receiver.
    beacon_receiver: BeaconReceiver,
    /// The passive measuring wheels.
    measuring: MeasuringState,
    time: f64,
    /// Test-rig brake holding both wheels.
    brake: bool,
    /// The brush tyre's tread deflections: right wheel, left wheel, castor (m).
    treads: [Tread; 3],
    /// Test-rig pull on the chassis at C, body frame (forward, lateral; N).
    test_force: (f64, f64),
    /// The last step ended with a contact's grip breaking, about to, or just regained ([`tire::near_peak`]): the
    /// next is sub-stepped.
    #[serde(default)]
    near_peak: bool,
    /// Each regularised contact's slip speed at the last step's end (m/s): right, left, castor.
    #[serde(default)]
    last_slips: [f64; 3],
    /// Physics steps taken, each sub-step one.
    #[serde(default)]
    physics_steps: u64,
    /// Whether [`PhysicsPlant::keep_joint_assembly`] acts (always, but in the test that shows it changes nothing).
    #[serde(skip, default = "keep_assembly")]
    keep_assembly: bool,
    #[serde(skip)]
    floor: Option<Floor>,
}

impl PhysicsPlant {
    /// Builds the plant at rest at its initial pose. Refuses invalid parameters.
    pub fn new(params: PhysicsParams) -> Result<Self, ParamError> {
        params.validate()?;
        let (b, c) = (&params.body, &params.castor);
        // The castor's mass rides at its pin; its yaw inertia about the pin is the swivel's own (castor.rs).
        let parts = [
            (b.mass, b.com_x, b.com_y, b.inertia),
            (b.payload_mass, b.payload_x, b.payload_y, b.payload_inertia),
            (c.mass, c.swivel_x, c.swivel_y, 0.0),
        ];
        let mass: f64 = parts.iter().map(|p| p.0).sum();
        let com =
            [parts.iter().map(|p| p.0 * p.1).sum::<f64>() / mass, parts.iter().map(|p| p.0 * p.2).sum::<f64>() / mass];
        // Parallel-axis theorem: every part's inertia about the joint centre of mass.
        let inertia = parts.iter().map(|p| p.3 + p.0 * ((p.1 - com[0]).powi(2) + (p.2 - com[1]).powi(2))).sum();
        let loads = loads::static_loads(&params, mass, com);
        if loads.right <= 0.0 || loads.left <= 0.0 || loads.castor <= 0.0 {
            return Err(ParamError::new(
                "body",
                format!(
                    "the centre of mass ({:.3}, {:.3}) m lies outside the support triangle: the robot would tip",
                    com[0], com[1]
                ),
            ));
        }

        let mut world = PhysicsWorld::new();
        world.gravity = Vector::ZERO;
        world.integration_parameters.dt = params.physics_step;
        // One free body, no joint and no contact: rapier's solver has nothing to iterate on.
        world.integration_parameters.num_solver_iterations = 1;
        let p = params.initial_pose;
        let chassis = world.bodies.insert(
            RigidBodyBuilder::dynamic()
                .translation(Vector::new(p.x, p.y))
                .rotation(p.theta)
                .additional_mass_properties(MassProperties::new(Vector::new(com[0], com[1]), mass, inertia))
                .can_sleep(false)
                .build(),
        );
        let floor = Some(Floor::new(&params.tire, &params.zones));
        Ok(PhysicsPlant {
            world,
            chassis,
            castor: CastorState { angle: params.castor.initial_angle, yaw_rate: 0.0 },
            drives: Wheels::default(),
            setpoints: WheelSpeeds::default(),
            loop_elapsed: f64::INFINITY,
            heading: p.theta,
            loads,
            static_loads: loads,
            com_velocity: [0.0; 2],
            mass,
            inertia,
            com,
            truth: GroundTruth { pose: p, castor_angle: wrap_angle(params.castor.initial_angle), ..Default::default() },
            gyro: Gyro::new(&params.gyro),
            marker_reader: MarkerReader::new(&params.marker_reader, params.markers.clone()),
            beacon_receiver: BeaconReceiver::new(&params.beacon_receiver, params.beacons.clone()),
            measuring: MeasuringState::default(),
            time: 0.0,
            brake: false,
            treads: [Tread::default(); 3],
            test_force: (0.0, 0.0),
            near_peak: false,
            last_slips: [0.0; 3],
            physics_steps: 0,
            keep_assembly: true,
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

    /// Normal loads of the last step: static, plus the load transfer when `body.com_height` > 0.
    pub fn normal_loads(&self) -> NormalLoads {
        self.loads
    }

    /// Updates the normal loads for the chassis's acceleration over the last step (load transfer).
    fn transfer_load(&mut self, dt: f64) {
        let body = &self.world.bodies[self.chassis];
        let v = body.linvel();
        let (s, c) = (body.rotation().sin(), body.rotation().cos());
        let (ax_world, ay_world) = ((v.x - self.com_velocity[0]) / dt, (v.y - self.com_velocity[1]) / dt);
        self.com_velocity = [v.x, v.y];
        if self.params.body.com_height == 0.0 {
            return;
        }
        let acceleration = (c * ax_world + s * ay_world, -s * ax_world + c * ay_world);
        self.loads = loads::transferred(self.static_loads, &self.params, self.mass, acceleration);
    }

    /// Everything measurable about the plant now.
    pub fn truth(&self) -> &GroundTruth {
        &self.truth
    }

    /// The heading the encoders miss (rad): the turn of the chassis since the start less the one its wheel
    /// angles give, (r_R a_R - r_L a_L) / 2b with the plant's own radii and track. Only slip (and backlash, whose
    /// gap the motor-side encoders count) makes it non-zero: the step studies measure the physics step by it.
    pub fn missed_heading(&self) -> f64 {
        let p = &self.params;
        let wheels = &self.truth.wheels;
        let (right, left) =
            (wheels.right.motor_angle / p.drive.gear_ratio, wheels.left.motor_angle / p.drive.gear_ratio);
        (self.truth.pose.theta - p.initial_pose.theta)
            - (p.wheel_radius_right * right - p.wheel_radius_left * left) / (2.0 * p.half_track)
    }

    /// The travel the encoders miss (m): the chassis' displacement along its start heading less the distance its
    /// wheel angles give, (r_R a_R + r_L a_L) / 2. In a straight run it is the along-track slip: a start's
    /// wheelspin makes it negative, a stop's skid positive (`plant/examples/stop_study.rs`).
    pub fn missed_travel(&self) -> f64 {
        let p = &self.params;
        let (wheels, pose, start) = (&self.truth.wheels, &self.truth.pose, &p.initial_pose);
        let (right, left) =
            (wheels.right.motor_angle / p.drive.gear_ratio, wheels.left.motor_angle / p.drive.gear_ratio);
        let travel = (pose.x - start.x) * start.theta.cos() + (pose.y - start.y) * start.theta.sin();
        travel - 0.5 * (p.wheel_radius_right * right + p.wheel_radius_left * left)
    }

    /// The gyro.
    pub fn gyro(&self) -> &Gyro {
        &self.gyro
    }

    /// Serializes the whole state.
    pub fn save(&self) -> Vec<u8> {
        bincode::serialize(self).expect("the plant serializes")
    }

    /// Restores a state made by [`PhysicsPlant::save`].
    pub fn load(bytes: &[u8]) -> Result<Self, StateError> {
        let mut plant: PhysicsPlant = bincode::deserialize(bytes).map_err(|e| StateError::Unreadable(e.to_string()))?;
        plant.params.validate()?;
        plant.floor = Some(Floor::new(&plant.params.tire, &plant.params.zones));
        Ok(plant)
    }

    /// Test-rig brake: while on, both wheels are held still (locked), whatever the motors do.
    pub fn set_brake(&mut self, on: bool) {
        self.brake = on;
        if on {
            for drive in self.drives.iter_mut() {
                drive.wheel_speed = 0.0;
                drive.gear_speed = 0.0;
            }
        }
    }

    /// rapier's world of the plant (the chassis), read-only: for tools and tests that look at
    /// what rapier itself does, such as the allocation test's copy of it stepped bare.
    pub fn rapier_world(&self) -> &PhysicsWorld {
        &self.world
    }

    /// Test-rig push: sets the chassis velocity (body frame, at C: forward, lateral in m/s; yaw rate in rad/s)
    /// and the castor's yaw rate to match (no swivelling); the wheels keep their spin.
    pub fn set_velocity(&mut self, forward: f64, lateral: f64, turn_rate: f64) {
        let body = &self.world.bodies[self.chassis];
        let (s, c) = body.rotation().angle().sin_cos();
        let origin = body.translation();
        let com = body.center_of_mass();
        let at_c = Vector::new(c * forward - s * lateral, s * forward + c * lateral);
        // Rigid-body velocity of the centre of mass for that velocity of C.
        let linvel = Vector::new(at_c.x - turn_rate * (com.y - origin.y), at_c.y + turn_rate * (com.x - origin.x));
        let body = &mut self.world.bodies[self.chassis];
        body.set_linvel(linvel, true);
        body.set_angvel(turn_rate, true);
        self.castor.yaw_rate = turn_rate;
    }

    /// Test-rig pull: a constant force (N) on the chassis at C, forward and lateral in the body frame, until
    /// changed; (0, 0) for none.
    pub fn set_test_force(&mut self, forward: f64, lateral: f64) {
        self.test_force = (forward, lateral);
    }

    /// Replaces the held wheel-speed setpoints (rad/s).
    pub fn set_setpoints(&mut self, setpoints: WheelSpeeds) {
        self.setpoints = setpoints;
    }

    /// Physics steps taken since t = 0, each sub-step where a grip breaks one: the work done.
    pub fn physics_steps(&self) -> u64 {
        self.physics_steps
    }

    /// Advances by `duration` (s) in equal physics steps no longer than the physics step; a step that starts
    /// with a contact's grip breaking, about to, or just regained, is cut into `peak_substeps` (see
    /// [`tire::near_peak`]).
    pub fn advance(&mut self, duration: f64) {
        if duration.is_nan() || duration <= 0.0 {
            return;
        }
        let step = self.params.physics_step;
        let whole = (duration / step).round();
        // A duration that is a whole number of physics steps, up to a master's rounding (libcosim sends
        // 0.30000000000000004 - 0.2), runs exactly those steps: the physics does not depend on the master's
        // time arithmetic. Any other duration is cut into equal steps no longer than the physics step.
        let (steps, dt) = if whole >= 1.0 && (whole * step - duration).abs() <= 1e-9 * duration {
            (whole as u64, step)
        } else {
            let steps = (duration / step - 1e-9).ceil().max(1.0) as u64;
            (steps, duration / steps as f64)
        };
        for _ in 0..steps {
            if self.near_peak {
                let substeps = self.params.peak_substeps;
                for _ in 0..substeps {
                    self.physics_step(dt / substeps as f64);
                }
            } else {
                self.physics_step(dt);
            }
        }
    }

    /// One physics step of `dt` (s), in stages.
    fn physics_step(&mut self, dt: f64) {
        self.physics_steps += 1;
        self.run_speed_loops(dt);
        let contacts = self.contacts(dt);
        let forces = self.solve_and_clamp(&contacts, dt);
        self.near_peak = self.any_contact_near_peak(&forces.end_slips, &contacts.rolling, dt);
        self.last_slips = forces.end_slips;
        self.apply_forces(&contacts, &forces, dt);
        self.world.integration_parameters.dt = dt;
        self.world.step();
        let c = &self.params.castor;
        let yaw_rate = self.world.bodies[self.chassis].angvel();
        self.castor.finish_step(c.inertia, c.trail, forces.castor_lateral, forces.swivel_torque, yaw_rate, dt);
        self.time += dt;
        self.record_truth(&contacts.frame, forces.castor_lateral, dt);
        self.read_sensors(dt);
    }

    /// True when a regularised contact's grip is breaking at the step's end, about to, or just regained
    /// ([`tire::near_peak`]), from its `end_slips` (m/s) against the last step's, at `rolling` speeds (m/s), the
    /// step `dt` (s) long.
    fn any_contact_near_peak(&self, end_slips: &[f64; 3], rolling: &[f64; 3], dt: f64) -> bool {
        if self.params.tire.model != TireModel::Regularised {
            return false;
        }
        // The slip's change over a whole physics step, whether this step was one or a sub-step.
        let per_step = self.params.physics_step / dt;
        (0..3).any(|c| {
            let change = (end_slips[c] - self.last_slips[c]) * per_step;
            tire::near_peak(&self.params.tire, end_slips[c], change, rolling[c])
        })
    }

    /// The PI loops run at their own period, with the setpoints held: at the start of the step that begins a
    /// period after their last run. The time is counted to the step's start, so that a step cut into sub-steps
    /// runs them at its first, as the whole step would (counted to its end, they ran at the last sub-step, 0.75 ms
    /// late with 4, which made a hard stop's skid 1.3 % short at 1 ms).
    fn run_speed_loops(&mut self, dt: f64) {
        if self.loop_elapsed >= self.params.speed_loop.period * (1.0 - 1e-9) {
            self.loop_elapsed = 0.0;
            for (drive, setpoint) in self.drives.iter_mut().zip(self.setpoints.into_array()) {
                drive.update_speed_loop(setpoint, &self.params.speed_loop, self.params.drive.setpoint_ramp);
            }
        }
        self.loop_elapsed += dt;
    }

    /// The contacts at the start of the step: both drive wheels on the axle, the castor a trail behind its
    /// swivel; each with its slip directions for the solver. Advances the motor currents over the step.
    fn contacts(&mut self, dt: f64) -> Contacts {
        let params = &self.params;
        let floor = self.floor.as_ref().expect("floor built at construction and load");
        let body = &self.world.bodies[self.chassis];
        let position = body.translation();
        // Sines and cosines straight from the rotations: no atan2 in the hot path but for the heading update.
        let frame = Frame { x: position.x, y: position.y, sin: body.rotation().sin(), cos: body.rotation().cos() };
        let drive_params = &params.drive;
        let c = &params.castor;
        let pin = (c.swivel_x, c.swivel_y);
        let castor_world = frame.to_world(pin.0, pin.1);
        let castor_point = self.castor.contact_point(pin, c.trail);
        let castor_contact_world = frame.to_world(castor_point.0, castor_point.1);
        let pin_velocity = frame.to_body(body.velocity_at_point(castor_world));
        let turning = turning_drift(frame.to_body(body.linvel()), body.angvel() * dt);
        let radii = self.radii();
        let sides = self.sides();
        let loads = [self.loads.right, self.loads.left, self.loads.castor];
        let com = self.com;
        let lever = |(x, y): (f64, f64)| (x - com[0], y - com[1]);
        let tire = &params.tire;
        let mut directions = [contact::Direction::default(); contact::DIRECTIONS];
        let mut torques = Wheels::new(0.0, 0.0);
        let mut grips = [Grip { mu_adhesion: 0.0, mu_slide: 0.0 }; 3];
        let mut wheel_velocity = Wheels::new((0.0, 0.0), (0.0, 0.0));
        let mut rolling = [0.0; 3];
        let mut brush_secants = [0.0; contact::DIRECTIONS];
        for i in 0..2 {
            let (r, y) = (radii[i], sides[i]);
            let drive = &mut self.drives[i];
            torques[i] = drive.motor_torque(drive_params, dt);
            let point = frame.to_world(0.0, y);
            let (vx, vy) = frame.to_body(body.velocity_at_point(point));
            wheel_velocity[i] = (vx, vy);
            grips[i] = tire::load_adjusted(tire, floor.grip_at(point.x, point.y), loads[i]);
            rolling[i] = (r * drive.wheel_speed).abs();
            let ((kx, px), (ky, py), secants) = match tire.model {
                TireModel::Regularised => {
                    let slip = (vx - r * drive.wheel_speed, vy);
                    let [along, across] = tire::linearised(tire, grips[i], slip, rolling[i], loads[i]);
                    (along, across, (0.0, 0.0))
                }
                TireModel::Brush => {
                    let (tread, length) = (self.treads[i], tire.brush.relaxation_length);
                    let sigma = (tread.along / length, tread.across / length);
                    let (sx, sy) = tire.brush.secant(sigma, grips[i].mu_adhesion, loads[i]);
                    // New tread enters the contact as the wheel rolls: the deflection relaxes with |r w|, and a
                    // locked wheel is a spring.
                    let rolling = r * drive.wheel_speed;
                    let along = brush::implicit(sx, length, tread.along, rolling, dt);
                    (along, brush::implicit(sy, length, tread.across, rolling, dt), (sx, sy))
                }
            };
            brush_secants[2 * i] = secants.0;
            brush_secants[2 * i + 1] = secants.1;
            // Without tire force the motor torque alone would spin the wheel up (a locked wheel stays still).
            let (inertia, driving) = drive.spin(drive_params, torques[i]);
            let spin = if self.brake { 0.0 } else { drive.wheel_speed + dt * driving / inertia };
            let own = if self.brake { 0.0 } else { r * r / inertia };
            directions[2 * i] = contact::Direction {
                lever: lever((0.0, y)),
                unit: (1.0, 0.0),
                stiffness: kx,
                free_slip: vx + turning.0 - r * spin,
                own_mobility: own,
                preload: px,
                ..Default::default()
            };
            directions[2 * i + 1] = contact::Direction {
                lever: lever((0.0, y)),
                unit: (0.0, 1.0),
                stiffness: ky,
                free_slip: vy + turning.1,
                preload: py,
                ..Default::default()
            };
        }
        let (along, across) = self.castor.axes();
        // The contact turns about the pin with the castor: only its lateral velocity sees the castor's yaw.
        let v_long = pin_velocity.0 * along.0 + pin_velocity.1 * along.1;
        let v_lat = pin_velocity.0 * across.0 + pin_velocity.1 * across.1 - c.trail * self.castor.yaw_rate;
        let (long_drift, lat_drift) =
            (turning.0 * along.0 + turning.1 * along.1, turning.0 * across.0 + turning.1 * across.1);
        let contact = (castor_contact_world.x, castor_contact_world.y);
        grips[2] = tire::load_adjusted(tire, floor.grip_at(contact.0, contact.1), loads[2]);
        let resistance = c.rolling_resistance * loads[2];
        rolling[2] = v_long.abs();
        let k_long = if v_long.abs() > 1e-12 {
            resistance * (v_long.abs() / ROLLING_SMOOTHING).tanh() / v_long.abs()
        } else {
            resistance / ROLLING_SMOOTHING
        };
        let (k_lat, lateral_preload) = match tire.model {
            TireModel::Regularised => tire::linearised(tire, grips[2], (0.0, v_lat), rolling[2], loads[2])[1],
            TireModel::Brush => {
                let (tread, length) = (self.treads[2].across, tire.brush.relaxation_length);
                let (_, sy) = tire.brush.secant((0.0, tread / length), grips[2].mu_adhesion, loads[2]);
                brush_secants[5] = sy;
                brush::implicit(sy, length, tread, v_long, dt)
            }
        };
        directions[4] = contact::Direction {
            lever: lever(pin),
            unit: along,
            stiffness: k_long,
            free_slip: v_long + long_drift,
            ..Default::default()
        };
        directions[5] = contact::Direction {
            lever: lever(pin),
            unit: across,
            stiffness: k_lat,
            free_slip: v_lat + lat_drift,
            preload: lateral_preload,
            castor_lever: -c.trail,
            ..Default::default()
        };
        let chassis = contact::Chassis { mass: self.mass, inertia: self.inertia };
        contact::add_external(&mut directions, chassis, lever((0.0, 0.0)), self.test_force, dt);
        let swivel = contact::Swivel {
            inertia: c.inertia,
            friction: c.swivel_friction,
            free_rate: self.castor.yaw_rate - body.angvel(),
        };
        Contacts {
            frame,
            directions,
            torques,
            grips,
            loads,
            rolling,
            wheel_velocity,
            swivel,
            brush_secants,
            castor_axes: (along, across),
            castor_world,
            rolling_resistance: resistance,
        }
    }

    /// The contact forces of the step (body frame, N), from the implicit solve, each limited to what
    /// friction allows: the friction circle of the peak coefficient at the wheels, the rolling resistance and
    /// the lateral grip at the castor.
    fn solve_and_clamp(&self, contacts: &Contacts, dt: f64) -> ContactForces {
        let chassis = contact::Chassis { mass: self.mass, inertia: self.inertia };
        let (solution, end_slips) = match self.params.tire.model {
            TireModel::Regularised => {
                let (solution, slips) = self.solve_regularised(contacts, chassis, dt);
                (solution, slips.map(|(along, across)| along.hypot(across)))
            }
            TireModel::Brush => (contact::solve(&contacts.directions, chassis, contacts.swivel, dt), [0.0; 3]),
        };
        let f = solution.forces;
        let (grips, loads) = (&contacts.grips, &contacts.loads);
        let mut wheels = Wheels::new((0.0, 0.0), (0.0, 0.0));
        for i in 0..2 {
            let (mut fx, mut fy) = (f[2 * i], f[2 * i + 1]);
            let limit = grips[i].mu_adhesion * loads[i];
            let magnitude = fx.hypot(fy);
            if magnitude > limit {
                fx *= limit / magnitude;
                fy *= limit / magnitude;
            }
            wheels[i] = (fx, fy);
        }
        let resistance = contacts.rolling_resistance;
        ContactForces {
            wheels,
            castor_lateral: f[5].clamp(-grips[2].mu_adhesion * loads[2], grips[2].mu_adhesion * loads[2]),
            castor_longitudinal: f[4].clamp(-resistance, resistance),
            swivel_torque: solution.swivel_torque,
            end_slips,
        }
    }

    /// The step's contact forces under the regularised law, solved to convergence: Newton's method on the
    /// backward-Euler step. Each solve is linear in the forces, with the law linearised about a slip; the next
    /// is linearised about the slip the last one ended with (F = -k s - p gives it: s = -(F + p) / k), until
    /// the law's force there is the solve's within [`NEWTON_TOLERANCE`]. One linearisation about the slip the
    /// step starts from is not enough in a hard stop: past the law's peak its stiffness is held at half the
    /// secant (`tire::linearised`), so the wheel's slip ran into the slide too slowly, and the skid of a stop
    /// from 0.2 m/s (40 kg, mu 0.5) was 12 % short at the 1 ms step, 0.70 mm against a 1/64 ms step; converged,
    /// 0.008 mm (`plant/examples/stop_study.rs`).
    ///
    /// Returns the solution and each regularised contact's slip at the step's end (m/s, along and across).
    fn solve_regularised(
        &self,
        contacts: &Contacts,
        chassis: contact::Chassis,
        dt: f64,
    ) -> (contact::Solution, [(f64, f64); 3]) {
        let mut directions = contacts.directions;
        let mut solution = contact::solve(&directions, chassis, contacts.swivel, dt);
        let mut slips = end_slips(&directions, &solution);
        for _ in 1..MAX_NEWTON_SOLVES {
            if self.law_holds(contacts, &solution, &slips) {
                break;
            }
            for (contact, ((along, across), slip)) in REGULARISED_CONTACTS.iter().zip(slips).enumerate() {
                let (grip, load, rolling) =
                    (contacts.grips[contact], contacts.loads[contact], contacts.rolling[contact]);
                let [(kx, px), (ky, py)] = tire::linearised(&self.params.tire, grip, slip, rolling, load);
                if let Some(along) = along {
                    (directions[*along].stiffness, directions[*along].preload) = (kx, px);
                }
                (directions[*across].stiffness, directions[*across].preload) = (ky, py);
            }
            solution = contact::solve(&directions, chassis, contacts.swivel, dt);
            slips = end_slips(&directions, &solution);
        }
        (solution, slips)
    }

    /// True when the regularised law's force at each contact's end `slips` (m/s, along and across) is the
    /// `solution`'s, as a vector, within [`NEWTON_TOLERANCE`] of its peak.
    fn law_holds(&self, contacts: &Contacts, solution: &contact::Solution, slips: &[(f64, f64); 3]) -> bool {
        REGULARISED_CONTACTS.iter().zip(slips).enumerate().all(|(contact, ((along, across), slip))| {
            let (grip, load, rolling) = (contacts.grips[contact], contacts.loads[contact], contacts.rolling[contact]);
            let solved = (along.map_or(0.0, |j| solution.forces[j]), solution.forces[*across]);
            // The law's force is the secant's: -mu(|s|) N s / |s|.
            let secant = tire::secant_stiffness(&self.params.tire, grip, slip.0.hypot(slip.1), rolling, load);
            let mismatch = (solved.0 + secant * slip.0).hypot(solved.1 + secant * slip.1);
            mismatch <= NEWTON_TOLERANCE * grip.mu_adhesion * load
        })
    }

    /// Ends the drives' step under their tire forces, and puts the forces on the rapier bodies.
    fn apply_forces(&mut self, contacts: &Contacts, forces: &ContactForces, dt: f64) {
        let frame = &contacts.frame;
        let (radii, sides) = (self.radii(), self.sides());
        let mut at_points = [(Vector::ZERO, Vector::ZERO); 2];
        for i in 0..2 {
            let (fx, fy) = forces.wheels[i];
            let drive = &mut self.drives[i];
            drive.finish_step(&self.params.drive, contacts.torques[i], fx, radii[i], dt, self.brake);
            at_points[i] = (frame.rotate(fx, fy), frame.to_world(0.0, sides[i]));
            let (vx, vy) = contacts.wheel_velocity[i];
            self.truth.wheels[i] = WheelTruth::new(vx, vy, radii[i], drive, &self.params.drive, fx, fy);
        }
        let (along, across) = contacts.castor_axes;
        let (f_long, f_lat) = (forces.castor_longitudinal, forces.castor_lateral);
        let body_force = (f_long * along.0 + f_lat * across.0, f_long * along.1 + f_lat * across.1);
        let castor_force = frame.rotate(body_force.0, body_force.1);

        // User forces persist in rapier: clear them (and the torques that add_force_at_point adds) every step.
        let chassis = &mut self.world.bodies[self.chassis];
        chassis.reset_forces(false);
        chassis.reset_torques(false);
        for (force, point) in at_points {
            chassis.add_force_at_point(force, point, false);
        }
        // The castor's force reaches the chassis through the pin; its friction turns the chassis against the
        // castor.
        chassis.add_force_at_point(castor_force, contacts.castor_world, false);
        chassis.add_torque(-forces.swivel_torque, false);
        if self.test_force != (0.0, 0.0) {
            chassis.add_force_at_point(
                frame.rotate(self.test_force.0, self.test_force.1),
                frame.to_world(0.0, 0.0),
                false,
            );
        }
        self.keep_treads(contacts, forces);
        self.keep_joint_assembly();
    }

    /// The brush tyre's tread deflections after the step: those that hold the step's (clamped) forces.
    fn keep_treads(&mut self, contacts: &Contacts, forces: &ContactForces) {
        if self.params.tire.model != TireModel::Brush {
            return;
        }
        let (length, k) = (self.params.tire.brush.relaxation_length, &contacts.brush_secants);
        for i in 0..2 {
            let (fx, fy) = forces.wheels[i];
            self.treads[i] = Tread {
                along: brush::deflection_for(fx, k[2 * i], length),
                across: brush::deflection_for(fy, k[2 * i + 1], length),
            };
        }
        self.treads[2].across = brush::deflection_for(forces.castor_lateral, k[5], length);
    }

    /// rapier 0.36 takes every mutable borrow of a jointed body for a possible change of its pose, mass or type,
    /// and rebuilds its joint assembly in the next step: a third of its step for this robot (`cargo xtask bench`,
    /// the two rapier rows). Once the world has taken the bodies in (its first step), the plant changes only
    /// forces and velocities, which rapier reads from the bodies themselves. `iter_mut` empties rapier's list of
    /// modified bodies and leaves their flags set, so they are not listed again and the assembly is kept.
    /// `tests::keeping_the_joint_assembly_changes_no_bit` runs the plant with and without this.
    fn keep_joint_assembly(&mut self) {
        if self.time > 0.0 && self.keep_assembly {
            drop(self.world.bodies.iter_mut());
        }
    }

    /// The ground truth after the step: pose (heading unwrapped from the rotation since `before`),
    /// velocities of C, the castor's swivel angle, encoder counts; then the load transfer.
    fn record_truth(&mut self, before: &Frame, castor_lateral_force: f64, dt: f64) {
        let body = &self.world.bodies[self.chassis];
        let (s2, c2) = (body.rotation().sin(), body.rotation().cos());
        let turned = (s2 * before.cos - c2 * before.sin).atan2(c2 * before.cos + s2 * before.sin);
        self.heading += turned;
        self.gyro.advance(dt, turned);
        self.truth.gyro = self.gyro.counts();
        // Velocity of C (the body origin), not of the centre of mass.
        let velocity = body.velocity_at_point(body.translation());
        self.truth.pose = Pose::new(body.translation().x, body.translation().y, self.heading);
        self.truth.forward_speed = c2 * velocity.x + s2 * velocity.y;
        self.truth.lateral_speed = -s2 * velocity.x + c2 * velocity.y;
        self.truth.turn_rate = body.angvel();
        self.truth.castor_angle = wrap_angle(self.castor.angle);
        self.truth.castor_lateral_force = castor_lateral_force;
        let cpm = self.params.counts_per_motor_rev();
        let drive_params = &self.params.drive;
        self.truth.encoders = self.drives.map(|d| encoder::counts(d.motor_angle(drive_params), cpm));
        self.transfer_load(dt);
    }

    /// The sensors besides the drive encoders and the gyro, at the step's end: the marker reader, the beacon
    /// receiver and the measuring wheels.
    fn read_sensors(&mut self, dt: f64) {
        let t = &self.truth;
        self.marker_reader.advance(self.time, &t.pose);
        self.beacon_receiver.advance(self.time, &t.pose);
        let wheels = &self.params.measuring_wheels;
        if let (true, Some(floor)) = (wheels.enabled, &self.floor) {
            let motion = (&t.pose, t.forward_speed, t.turn_rate);
            self.measuring.advance(wheels, (&self.params.tire, floor), motion, dt);
            self.truth.measuring = self.measuring.counts(wheels);
        }
        self.truth.marker_valid = self.marker_reader.valid();
    }

    /// True wheel radii (m).
    fn radii(&self) -> Wheels<f64> {
        Wheels::new(self.params.wheel_radius_right, self.params.wheel_radius_left)
    }

    /// Lateral positions of the wheels in the body frame (m): the right wheel at -b, the left at +b.
    fn sides(&self) -> Wheels<f64> {
        Wheels::new(-self.params.half_track, self.params.half_track)
    }
}

/// Each regularised contact's slip (m/s, along and across) at the end of a step solved with the law linearised
/// in `directions`: F = -k s - p gives s = -(F + p) / k.
fn end_slips(directions: &[contact::Direction; contact::DIRECTIONS], solution: &contact::Solution) -> [(f64, f64); 3] {
    REGULARISED_CONTACTS.map(|(along, across)| {
        let end = |j: usize| -(solution.forces[j] + directions[j].preload) / directions[j].stiffness;
        (along.map_or(0.0, end), end(across))
    })
}

fn keep_assembly() -> bool {
    true
}

/// The chassis's placement at the start of a step: its origin (m) and the sine and cosine of its heading.
#[derive(Clone, Copy)]
struct Frame {
    x: f64,
    y: f64,
    sin: f64,
    cos: f64,
}

impl Frame {
    /// A body-frame point in the world (m).
    fn to_world(self, x: f64, y: f64) -> Vector {
        Vector::new(self.x + self.cos * x - self.sin * y, self.y + self.sin * x + self.cos * y)
    }

    /// A world vector in the body frame.
    fn to_body(self, v: Vector) -> (f64, f64) {
        (self.cos * v.x + self.sin * v.y, -self.sin * v.x + self.cos * v.y)
    }

    /// A body-frame vector in the world.
    fn rotate(self, x: f64, y: f64) -> Vector {
        Vector::new(self.cos * x - self.sin * y, self.sin * x + self.cos * y)
    }
}

/// How the body-frame velocity of the centre of mass `velocity` (m/s) changes over a step in which the chassis
/// turns by `angle` (rad) with no force on it: the world velocity stays, the frame turns under it. The solve
/// predicts each contact's slip at the end of the step in the body frame, so it must see this (in a steady turn of
/// 0.2 rad/s at 0.05 m/s it is 1e-5 m/s of lateral slip a 1 ms step, half the slip the turn needs).
fn turning_drift(velocity: (f64, f64), angle: f64) -> (f64, f64) {
    let (sin, cos_less_one) = (angle.sin(), angle.cos() - 1.0);
    (velocity.0 * cos_less_one + velocity.1 * sin, -velocity.0 * sin + velocity.1 * cos_less_one)
}

/// The contacts of one step, as [`PhysicsPlant::contacts`] finds them.
struct Contacts {
    frame: Frame,
    /// Slip directions: right wheel (longitudinal, lateral), left wheel, castor (along, across).
    directions: [contact::Direction; contact::DIRECTIONS],
    /// Motor torques at the gearbox output (N m).
    torques: Wheels<f64>,
    /// Friction coefficients at the right, left and castor contacts.
    grips: [Grip; 3],
    /// Normal loads at the right, left and castor contacts (N).
    loads: [f64; 3],
    /// Rolling speeds (m/s) the tyre law is taken at: |r w| of each wheel, the castor's speed along its wheel.
    rolling: [f64; 3],
    /// Contact velocities of the wheels in the body frame (m/s).
    wheel_velocity: Wheels<(f64, f64)>,
    /// The castor's swivel over the step.
    swivel: contact::Swivel,
    /// The brush tyre's secant stiffness of each direction (N per unit slip), 0 for the regularised law.
    brush_secants: [f64; contact::DIRECTIONS],
    /// Unit vectors along and across the castor wheel, in the body frame.
    castor_axes: ((f64, f64), (f64, f64)),
    /// The castor's pin in the world (m), where its force reaches the chassis.
    castor_world: Vector,
    /// Castor rolling resistance (N).
    rolling_resistance: f64,
}

/// The contact forces of one step in the body frame (N).
struct ContactForces {
    /// Longitudinal and lateral force of each wheel.
    wheels: Wheels<(f64, f64)>,
    /// Castor force along its wheel.
    castor_longitudinal: f64,
    /// Castor force across its wheel.
    castor_lateral: f64,
    /// The pin's friction torque on the castor (N m).
    swivel_torque: f64,
    /// Each regularised contact's slip speed at the step's end (m/s; 0 under the brush law).
    end_slips: [f64; 3],
}

impl Plant for PhysicsPlant {
    fn step(&mut self, dt: f64, setpoints: WheelSpeeds) {
        self.set_setpoints(setpoints);
        self.advance(dt);
    }
    fn encoder_counts(&self) -> EncoderCounts {
        self.truth.encoders
    }
    fn gyro_counts(&self) -> i32 {
        self.truth.gyro
    }
    fn pose(&self) -> Pose {
        self.truth.pose
    }
    fn ground_truth(&self) -> Option<GroundTruth> {
        Some(self.truth)
    }
    fn marker_reading(&self) -> MarkerReading {
        self.marker_reader.reading()
    }
    fn beacon_reading(&self) -> BeaconReading {
        self.beacon_receiver.reading()
    }
    fn measuring_counts(&self) -> EncoderCounts {
        self.truth.measuring
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Steps two plants, one rebuilding rapier's joint assembly every step, through turns, a castor flip on
    /// reversal, the test-rig push and a save and load, and compares every bit of their ground truth.
    #[test]
    fn keeping_the_joint_assembly_changes_no_bit() {
        let params = PhysicsParams::default();
        let mut kept = PhysicsPlant::new(params.clone()).unwrap();
        let mut rebuilt = PhysicsPlant::new(params).unwrap();
        rebuilt.keep_assembly = false;
        let bits = |p: &PhysicsPlant| {
            let t = p.truth();
            [t.pose.x, t.pose.y, t.pose.theta, t.castor_angle, t.turn_rate, t.lateral_speed].map(f64::to_bits)
        };
        let setpoints = [(2.0, 1.0), (1.0, 2.0), (-1.5, -1.5), (0.0, 0.0), (3.0, -3.0)];
        for (k, (right, left)) in setpoints.iter().cycle().take(20).enumerate() {
            if k == 7 {
                kept.set_velocity(0.05, 0.02, 0.3);
                rebuilt.set_velocity(0.05, 0.02, 0.3);
            }
            if k == 11 {
                kept = PhysicsPlant::load(&kept.save()).unwrap();
            }
            for plant in [&mut kept, &mut rebuilt] {
                plant.step(0.1, WheelSpeeds { right: *right, left: *left });
            }
            assert_eq!(bits(&kept), bits(&rebuilt), "after {} s", (k + 1) as f64 * 0.1);
        }
        assert!(kept.truth().pose.x.abs() + kept.truth().pose.y.abs() > 0.01, "the robot moved");
    }
}
