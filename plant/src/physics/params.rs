//! Parameters of the physics plant, with their defaults and sources. Values marked (estimate) are engineering
//! estimates (see `shared/design/plant-physics.md`); all are parameters so that they can be varied.

pub use super::brush::BrushTire;
use super::measuring::MeasuringWheels;
use crate::beacon_receiver::BeaconReceiverParams;
use crate::gyro::GyroParams;
use crate::marker_reader::MarkerReaderParams;
use agv_core::marker::{Beacon, Marker};
use agv_core::param::{within, ParamError, MAX_COORDINATE, MAX_HEADING};
use agv_core::Pose;
use serde::{Deserialize, Serialize};

/// Chassis and payload (top-down plane; x forward, y left, origin at the axle centre C).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Body {
    /// Chassis mass (kg), without payload. 20 kg (estimate, a small AGV).
    pub mass: f64,
    /// Chassis yaw inertia about its centre of mass (kg m^2): a 0.4 m x 0.3 m box of 20 kg.
    pub inertia: f64,
    /// Chassis centre of mass x (m) ahead of the axle.
    pub com_x: f64,
    /// Chassis centre of mass y (m), left of the axle centre.
    pub com_y: f64,
    /// Payload mass (kg).
    pub payload_mass: f64,
    /// Payload centre of mass x (m).
    pub payload_x: f64,
    /// Payload centre of mass y (m).
    pub payload_y: f64,
    /// Payload yaw inertia about its own centre (kg m^2).
    pub payload_inertia: f64,
    /// Height of the centre of mass above the floor (m), for the load transfer m a h / l under acceleration:
    /// 0 (off) by default, so that the normal loads are the static ones.
    pub com_height: f64,
}

impl Default for Body {
    fn default() -> Self {
        Body {
            mass: 20.0,
            inertia: 20.0 * (0.4 * 0.4 + 0.3 * 0.3) / 12.0,
            com_x: 0.08,
            com_y: 0.0,
            payload_mass: 0.0,
            payload_x: 0.08,
            payload_y: 0.0,
            payload_inertia: 0.0,
            com_height: 0.0,
        }
    }
}

/// Which force law the tires follow.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TireModel {
    /// The slip-velocity law of Modelica PlanarMechanics' SlipBasedWheelJoint (`tire.rs`): its stiffness at
    /// small slip is 2 mu N / v_adh, so it scales with the floor's friction. The default.
    #[default]
    Regularised,
    /// The brush tyre with a relaxation length (`brush.rs`): slip stiffnesses that do not depend on mu,
    /// saturation at mu_adhesion N on the friction circle, a spring at standstill. `mu_slide`, the velocity
    /// thresholds and ratios are not used.
    Brush,
}

impl TireModel {
    /// Integer code of the FMU parameter `tireModel`: 0 regularised, 1 brush.
    pub fn code(self) -> i32 {
        match self {
            TireModel::Regularised => 0,
            TireModel::Brush => 1,
        }
    }

    /// The law of an integer code, if it is one.
    pub fn from_code(code: i32) -> Option<Self> {
        [TireModel::Regularised, TireModel::Brush].into_iter().find(|m| m.code() == code)
    }
}

/// Tire-ground friction: by default the slip-velocity law of Modelica PlanarMechanics' SlipBasedWheelJoint, with
/// low-speed thresholds suited to this robot (plant-physics notes); or the brush tyre.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Tire {
    /// Adhesion friction coefficient (peak), rubber on sealed concrete (estimate): 0.8.
    pub mu_adhesion: f64,
    /// Sliding friction coefficient (estimate): 0.6.
    pub mu_slide: f64,
    /// Smallest slip velocity (m/s) at which full adhesion is reached: 0.01.
    pub v_adhesion_min: f64,
    /// Smallest slip velocity (m/s) at which sliding starts: 0.03.
    pub v_slide_min: f64,
    /// Adhesion slip velocity as a share of the rolling speed |r w|: 0.04.
    pub adhesion_ratio: f64,
    /// Sliding slip velocity as a share of the rolling speed |r w|: 0.12.
    pub slide_ratio: f64,
    /// Load sensitivity c of the friction coefficients: mu = mu_0 (1 - c (Fz / Fz0 - 1)): 0.15 (estimate;
    /// Pacejka's pDy2 of car tires is -0.1 to -0.2). 0 makes friction proportional to load.
    pub load_sensitivity: f64,
    /// Nominal load Fz0 (N) of the load sensitivity: a drive wheel's share of the 20 kg robot, 66.7 N.
    pub nominal_load: f64,
    /// The force law: `"regularised"` (default) or `"brush"`.
    pub model: TireModel,
    /// The brush tyre's stiffnesses and relaxation length (`[physics_plant.tire.brush]`), for `model = "brush"`.
    pub brush: BrushTire,
}

impl Default for Tire {
    fn default() -> Self {
        Tire {
            mu_adhesion: 0.8,
            mu_slide: 0.6,
            v_adhesion_min: 0.01,
            v_slide_min: 0.03,
            adhesion_ratio: 0.04,
            slide_ratio: 0.12,
            load_sensitivity: 0.15,
            nominal_load: 66.7,
            model: TireModel::Regularised,
            brush: BrushTire::default(),
        }
    }
}

/// One drive: DC motor, gearbox, wheel (Pololu 37D 12 V 50:1 class gearmotor, datasheet-derived).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Drive {
    /// Armature resistance R (ohm): 2.18.
    pub resistance: f64,
    /// Armature inductance L (H): 1 mH (estimate).
    pub inductance: f64,
    /// Torque constant Kt (N m/A) = back-EMF constant Ke (V s/rad): 0.011.
    pub torque_constant: f64,
    /// Rotor inertia (kg m^2): 2.5e-6 (estimate).
    pub rotor_inertia: f64,
    /// Viscous friction at the motor shaft (N m s/rad): 1e-6 (estimate).
    pub viscous_friction: f64,
    /// Coulomb friction at the motor shaft (N m): 5e-4 (estimate).
    pub coulomb_friction: f64,
    /// Gear ratio N (motor turns per wheel turn): 50.
    pub gear_ratio: f64,
    /// Gearbox efficiency when the motor drives the wheel: 0.84. Back-driven the loss is N / efficiency.
    pub gear_efficiency: f64,
    /// Wheel inertia about its axle (kg m^2): a 0.4 kg disc of r = 0.051 m.
    pub wheel_inertia: f64,
    /// Gearbox backlash (rad at the wheel, full width): 0 (rigid). 1-2 degrees is typical of such gearboxes
    /// (estimate); 1 degree at r = 0.051 m is 0.89 mm of travel.
    pub backlash: f64,
    /// The drive firmware's setpoint ramp (rad/s^2 at the wheel): the PI loop's setpoint moves toward the
    /// commanded wheel speed by at most this much per second, as motor controllers' acceleration ramps do.
    /// 0 (the default): no ramp, the setpoint is the command.
    pub setpoint_ramp: f64,
}

impl Default for Drive {
    fn default() -> Self {
        Drive {
            resistance: 2.18,
            inductance: 1e-3,
            torque_constant: 0.011,
            rotor_inertia: 2.5e-6,
            viscous_friction: 1e-6,
            coulomb_friction: 5e-4,
            gear_ratio: 50.0,
            gear_efficiency: 0.84,
            wheel_inertia: 0.5 * 0.4 * 0.051 * 0.051,
            backlash: 0.0,
            setpoint_ramp: 0.0,
        }
    }
}

/// The wheel-speed PI loops of the paper's two PIC18F4431 slave controllers.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SpeedLoop {
    /// Loop period (s): 1 ms.
    pub period: f64,
    /// Proportional gain (V per rad/s of wheel speed): 20, for a closed loop of about 8 ms. The notes' 5
    /// (about 31 ms) leaves the paper's k2 = 4000 lateral loop too little phase margin: it oscillates on the
    /// curved part of the paper's path (see the book's physics/drift.md).
    pub kp: f64,
    /// Integral time (s): 0.286 = J / B of a 20 kg robot on one drive, cancelling the mechanical pole.
    pub integral_time: f64,
    /// Supply voltage (V): the PI output is limited to +-supply, with anti-windup.
    pub supply_voltage: f64,
}

impl Default for SpeedLoop {
    fn default() -> Self {
        SpeedLoop { period: 1e-3, kp: 20.0, integral_time: 0.286, supply_voltage: 12.0 }
    }
}

/// The castor: a swivelling wheel behind a vertical axis; its mass rides on the chassis at the pin, its swivel is
/// the plant's own degree of freedom (`castor.rs`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Castor {
    /// Swivel axis x (m) ahead of the axle: 0.25.
    pub swivel_x: f64,
    /// Swivel axis y (m): 0.
    pub swivel_y: f64,
    /// Trail (m): horizontal distance from the swivel axis back to the wheel contact: 0.03.
    pub trail: f64,
    /// Castor mass (kg), carried at the pin: 0.3.
    pub mass: f64,
    /// Castor yaw inertia about the swivel (kg m^2): 5e-4 (estimate).
    pub inertia: f64,
    /// Coulomb swivel friction torque (N m): 0.03 (estimate; Webots' Pioneer 3-DX uses 0.05).
    pub swivel_friction: f64,
    /// Rolling resistance coefficient: 0.02.
    pub rolling_resistance: f64,
    /// Initial swivel angle relative to the chassis (rad). 0: the wheel trails behind the swivel axis, as it does
    /// in forward motion; pi: reversed.
    pub initial_angle: f64,
}

impl Default for Castor {
    fn default() -> Self {
        Castor {
            swivel_x: 0.25,
            swivel_y: 0.0,
            trail: 0.03,
            mass: 0.3,
            inertia: 5e-4,
            swivel_friction: 0.03,
            rolling_resistance: 0.02,
            initial_angle: 0.0,
        }
    }
}

/// A floor zone with its own friction: a circle or a simple polygon (convex or not, its edges never crossing).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "snake_case")]
pub enum ZoneShape {
    /// Circle of `radius` (m) around (x, y).
    Circle { x: f64, y: f64, radius: f64 },
    /// Simple polygon through `points` (m), in order (either way round), the last joined to the first.
    Polygon { points: Vec<[f64; 2]> },
}

/// A zone of the floor (a wet patch, a steel plate) with its own friction coefficients.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FrictionZone {
    /// Where.
    pub shape: ZoneShape,
    /// Adhesion coefficient inside.
    pub mu_adhesion: f64,
    /// Sliding coefficient inside.
    pub mu_slide: f64,
}

/// Everything of the physics plant.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PhysicsParams {
    /// Physics step (s): 1 ms.
    pub physics_step: f64,
    /// Sub-steps of a physics step that starts with a wheel's or the castor's grip breaking, about to, or just
    /// regained, under the regularised law ([`crate::physics::tire::near_peak`]): 4. There the slip is unstable,
    /// or stiff, on a time scale of the step, and one step there took the open-loop limit cycle's missed heading
    /// 13 mrad from the converged one; with 4, 2.4 mrad (`plant/examples/limit_cycle_study.rs`,
    /// book/src/physics/verification.md). 1: none. The brush law has no falling branch and is not sub-stepped.
    pub peak_substeps: u32,
    /// Right wheel radius (m): 0.051 (set apart from the controller's for a calibration error).
    pub wheel_radius_right: f64,
    /// Left wheel radius (m): 0.051.
    pub wheel_radius_left: f64,
    /// Half track (m): 0.12.
    pub half_track: f64,
    /// Encoder counts per wheel revolution (x4 decoding): 3200, the controller's `encoder_counts_per_rev` in the
    /// same unit. The encoder sits on the motor shaft, so `drive.gear_ratio` must divide it: 64 a motor turn at
    /// 50:1.
    pub encoder_counts_per_rev: u32,
    /// Gravity (m/s^2) for the normal loads.
    pub gravity: f64,
    /// Chassis and payload.
    pub body: Body,
    /// Tires (both drive wheels and the castor).
    pub tire: Tire,
    /// Both drives.
    pub drive: Drive,
    /// Both wheel-speed loops.
    pub speed_loop: SpeedLoop,
    /// Castor.
    pub castor: Castor,
    /// Zones of other friction; the tire's coefficients hold elsewhere.
    pub zones: Vec<FrictionZone>,
    /// Pose of C at t = 0.
    pub initial_pose: Pose,
    /// The yaw-rate gyro on the chassis (`[physics_plant.gyro]`); ideal by default.
    pub gyro: GyroParams,
    /// The floor-marker reader (`[physics_plant.marker_reader]`); none by default.
    pub marker_reader: MarkerReaderParams,
    /// The markers truly on the floor: a scenario's `[[markers]]` or `[marker_grid]`, moved by its survey's
    /// error. Not a key of `[physics_plant]`.
    #[serde(skip)]
    pub markers: Vec<Marker>,
    /// The ultrasonic beacon receiver (`[physics_plant.beacon_receiver]`); none by default.
    pub beacon_receiver: BeaconReceiverParams,
    /// The beacons, where they are: a scenario's `[[beacons]]`. Not a key of `[physics_plant]`.
    #[serde(skip)]
    pub beacons: Vec<Beacon>,
    /// Passive measuring wheels with their own encoders (`[physics_plant.measuring_wheels]`); none by default.
    pub measuring_wheels: MeasuringWheels,
}

impl Default for PhysicsParams {
    fn default() -> Self {
        PhysicsParams {
            physics_step: 1e-3,
            peak_substeps: 4,
            wheel_radius_right: 0.051,
            wheel_radius_left: 0.051,
            half_track: 0.12,
            encoder_counts_per_rev: 3200,
            gravity: 9.81,
            body: Body::default(),
            tire: Tire::default(),
            drive: Drive::default(),
            speed_loop: SpeedLoop::default(),
            castor: Castor::default(),
            zones: Vec::new(),
            initial_pose: Pose::default(),
            gyro: GyroParams::default(),
            marker_reader: MarkerReaderParams::default(),
            markers: Vec::new(),
            beacon_receiver: BeaconReceiverParams::default(),
            beacons: Vec::new(),
            measuring_wheels: MeasuringWheels::default(),
        }
    }
}

impl PhysicsParams {
    /// Encoder counts per wheel revolution.
    pub fn counts_per_wheel_rev(&self) -> f64 {
        self.encoder_counts_per_rev as f64
    }

    /// Encoder counts per motor revolution: counts per wheel revolution over the gear ratio (whole, as
    /// [`PhysicsParams::validate`] checks).
    pub fn counts_per_motor_rev(&self) -> u32 {
        (self.encoder_counts_per_rev as f64 / self.drive.gear_ratio).round() as u32
    }

    /// Checks every parameter; the first problem is returned, named as in the scenario file.
    pub fn validate(&self) -> Result<(), ParamError> {
        // Ranges in which each parameter makes physical and numerical sense: wide around a lab AGV (a 0.1 kg
        // toy to a 10 t tugger), narrow enough that no finite value overflows the step into NaN.
        let ranges = [
            ("physics_step", self.physics_step, 1e-6, 0.01),
            ("peak_substeps", self.peak_substeps as f64, 1.0, 64.0),
            ("wheel_radius_right", self.wheel_radius_right, 1e-3, 2.0),
            ("wheel_radius_left", self.wheel_radius_left, 1e-3, 2.0),
            ("half_track", self.half_track, 1e-2, 5.0),
            ("gravity", self.gravity, 0.1, 100.0),
            ("body.mass", self.body.mass, 0.1, 1e4),
            ("body.inertia", self.body.inertia, 1e-4, 1e5),
            ("body.com_x", self.body.com_x, -10.0, 10.0),
            ("body.com_y", self.body.com_y, -10.0, 10.0),
            ("body.payload_mass", self.body.payload_mass, 0.0, 1e4),
            ("body.payload_x", self.body.payload_x, -10.0, 10.0),
            ("body.payload_y", self.body.payload_y, -10.0, 10.0),
            ("body.payload_inertia", self.body.payload_inertia, 0.0, 1e5),
            ("body.com_height", self.body.com_height, 0.0, 5.0),
            ("tire.mu_adhesion", self.tire.mu_adhesion, 1e-3, 5.0),
            ("tire.mu_slide", self.tire.mu_slide, 1e-3, 5.0),
            ("tire.v_adhesion_min", self.tire.v_adhesion_min, 1e-5, 1.0),
            ("tire.v_slide_min", self.tire.v_slide_min, 1e-5, 10.0),
            ("tire.adhesion_ratio", self.tire.adhesion_ratio, 0.0, 10.0),
            ("tire.slide_ratio", self.tire.slide_ratio, 0.0, 10.0),
            ("tire.load_sensitivity", self.tire.load_sensitivity, 0.0, 1.0),
            ("tire.nominal_load", self.tire.nominal_load, 1e-2, 1e6),
            ("tire.brush.longitudinal_stiffness", self.tire.brush.longitudinal_stiffness, 1e-2, 1e4),
            ("tire.brush.cornering_stiffness", self.tire.brush.cornering_stiffness, 1e-2, 1e4),
            ("tire.brush.relaxation_length", self.tire.brush.relaxation_length, 1e-5, 1.0),
            ("drive.resistance", self.drive.resistance, 1e-3, 1e3),
            ("drive.inductance", self.drive.inductance, 0.0, 10.0),
            ("drive.torque_constant", self.drive.torque_constant, 1e-4, 10.0),
            ("drive.rotor_inertia", self.drive.rotor_inertia, 1e-9, 1.0),
            ("drive.viscous_friction", self.drive.viscous_friction, 0.0, 10.0),
            ("drive.coulomb_friction", self.drive.coulomb_friction, 0.0, 100.0),
            ("drive.gear_ratio", self.drive.gear_ratio, 1.0, 1e4),
            ("drive.gear_efficiency", self.drive.gear_efficiency, 0.01, 1.0),
            ("drive.wheel_inertia", self.drive.wheel_inertia, 1e-7, 100.0),
            ("drive.backlash", self.drive.backlash, 0.0, 1.0),
            ("drive.setpoint_ramp", self.drive.setpoint_ramp, 0.0, 1e6),
            ("speed_loop.period", self.speed_loop.period, 1e-6, 1.0),
            ("speed_loop.kp", self.speed_loop.kp, 0.0, 1e6),
            ("speed_loop.integral_time", self.speed_loop.integral_time, 1e-4, 1e4),
            ("speed_loop.supply_voltage", self.speed_loop.supply_voltage, 0.1, 1e4),
            ("castor.swivel_x", self.castor.swivel_x, 1e-3, 10.0),
            ("castor.swivel_y", self.castor.swivel_y, -10.0, 10.0),
            ("castor.trail", self.castor.trail, 1e-3, 1.0),
            ("castor.mass", self.castor.mass, 1e-3, 1e3),
            ("castor.inertia", self.castor.inertia, 1e-6, 1e3),
            ("castor.swivel_friction", self.castor.swivel_friction, 0.0, 1e3),
            ("castor.rolling_resistance", self.castor.rolling_resistance, 0.0, 1.0),
            ("castor.initial_angle", self.castor.initial_angle, -10.0, 10.0),
            ("initial_pose.x", self.initial_pose.x, -MAX_COORDINATE, MAX_COORDINATE),
            ("initial_pose.y", self.initial_pose.y, -MAX_COORDINATE, MAX_COORDINATE),
            ("initial_pose.theta", self.initial_pose.theta, -MAX_HEADING, MAX_HEADING),
        ];
        for (name, value, min, max) in ranges {
            within(name, value, min, max)?;
        }
        if self.tire.v_slide_min <= self.tire.v_adhesion_min {
            return Err(ParamError::new("tire.v_slide_min", "must be > tire.v_adhesion_min"));
        }
        if self.tire.slide_ratio < self.tire.adhesion_ratio {
            return Err(ParamError::new("tire.slide_ratio", "must be >= tire.adhesion_ratio"));
        }
        sliding_not_above_adhesion("tire.mu_slide", self.tire.mu_slide, "tire.mu_adhesion", self.tire.mu_adhesion)?;
        self.gyro.validate()?;
        self.marker_reader.validate()?;
        self.beacon_receiver.validate()?;
        self.measuring_wheels.validate()?;
        let per_motor_rev = self.encoder_counts_per_rev as f64 / self.drive.gear_ratio;
        if !(1.0..=(1u32 << 20) as f64).contains(&per_motor_rev) || (per_motor_rev - per_motor_rev.round()).abs() > 1e-9
        {
            return Err(ParamError::new(
                "encoder_counts_per_rev",
                format!(
                    "must be a whole number of counts per motor turn, 1 to {} (the encoder is on the motor shaft): {} \
                        counts over drive.gear_ratio {} is {per_motor_rev}",
                    1u32 << 20,
                    self.encoder_counts_per_rev,
                    self.drive.gear_ratio
                ),
            ));
        }
        for (i, zone) in self.zones.iter().enumerate() {
            within(&format!("zones[{i}].mu_adhesion"), zone.mu_adhesion, 1e-3, 5.0)?;
            within(&format!("zones[{i}].mu_slide"), zone.mu_slide, 1e-3, 5.0)?;
            sliding_not_above_adhesion(
                &format!("zones[{i}].mu_slide"),
                zone.mu_slide,
                &format!("zones[{i}].mu_adhesion"),
                zone.mu_adhesion,
            )?;
            match &zone.shape {
                ZoneShape::Circle { x, y, radius } => {
                    within(&format!("zones[{i}].x"), *x, -MAX_COORDINATE, MAX_COORDINATE)?;
                    within(&format!("zones[{i}].y"), *y, -MAX_COORDINATE, MAX_COORDINATE)?;
                    within(&format!("zones[{i}].radius"), *radius, 1e-6, MAX_COORDINATE)?;
                }
                ZoneShape::Polygon { points } => simple_polygon(&format!("zones[{i}].points"), points)?,
            }
        }
        Ok(())
    }
}

/// Checks that `points` make a simple polygon: at least 3 finite points within range, an area, and no two edges
/// that meet but at a shared corner. A polygon that crosses itself has no one inside; it is refused, never
/// replaced by its hull.
fn simple_polygon(name: &str, points: &[[f64; 2]]) -> Result<(), ParamError> {
    if points.len() < 3 || points.iter().flatten().any(|v| !v.is_finite() || v.abs() > MAX_COORDINATE) {
        return Err(ParamError::new(
            name,
            format!("a polygon needs at least 3 points, each coordinate within +-{MAX_COORDINATE} m"),
        ));
    }
    let n = points.len();
    let edge = |k: usize| (points[k], points[(k + 1) % n]);
    for a in 0..n {
        for b in a + 1..n {
            let adjacent = b == a + 1 || (a == 0 && b == n - 1);
            if segments_meet(edge(a), edge(b), adjacent) {
                return Err(ParamError::new(
                    name,
                    format!(
                        "the polygon crosses itself: its edges {a} and {b} (from point {a} and from point {b}) meet"
                    ),
                ));
            }
        }
    }
    let twice_area: f64 = (0..n).map(|k| edge(k).0[0] * edge(k).1[1] - edge(k).1[0] * edge(k).0[1]).sum();
    let extent = points.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs())).max(1.0);
    if twice_area.abs() <= 1e-12 * extent * extent {
        return Err(ParamError::new(name, "the polygon has no area: its points lie on a line or repeat"));
    }
    Ok(())
}

/// Whether two closed segments share a point; for `adjacent` edges, one other than their common corner.
fn segments_meet((p, q): ([f64; 2], [f64; 2]), (r, s): ([f64; 2], [f64; 2]), adjacent: bool) -> bool {
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    let on = |a: [f64; 2], b: [f64; 2], c: [f64; 2]| {
        c[0] >= a[0].min(b[0]) && c[0] <= a[0].max(b[0]) && c[1] >= a[1].min(b[1]) && c[1] <= a[1].max(b[1])
    };
    let (d1, d2, d3, d4) = (cross(r, s, p), cross(r, s, q), cross(p, q, r), cross(p, q, s));
    if adjacent {
        // They share a corner; they overlap beyond it only when collinear and folding back.
        let (corner, a_far, b_far) = if q == r { (q, p, s) } else { (p, q, r) };
        let along = (a_far[0] - corner[0]) * (b_far[0] - corner[0]) + (a_far[1] - corner[1]) * (b_far[1] - corner[1]);
        return cross(corner, a_far, b_far) == 0.0 && along > 0.0;
    }
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0)) {
        return true;
    }
    (d1 == 0.0 && on(r, s, p)) || (d2 == 0.0 && on(r, s, q)) || (d3 == 0.0 && on(p, q, r)) || (d4 == 0.0 && on(p, q, s))
}

/// The slip-velocity law falls from the adhesion peak to the sliding value: a sliding coefficient above the
/// adhesion one would make the force rise past the peak.
fn sliding_not_above_adhesion(
    slide_name: &str,
    slide: f64,
    adhesion_name: &str,
    adhesion: f64,
) -> Result<(), ParamError> {
    if slide > adhesion {
        return Err(ParamError::new(
            slide_name,
            format!("must be <= {adhesion_name} ({adhesion}), got {slide}: the tire force would rise past its peak"),
        ));
    }
    Ok(())
}
