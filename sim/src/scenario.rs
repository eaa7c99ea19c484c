//! A scenario: the controller's and the plant's parameters and the run's length. Every field is optional in the
//! TOML file; what is left out keeps the paper's values.

use crate::error::SimError;
use crate::markers::{MarkerGrid, MarkerSurvey};
use agv_controller::estimator::OdometrySource;
use agv_controller::mission::Mission;
use agv_controller::ControllerParams;
use agv_core::marker::{Beacon, Marker, MAX_BEACONS};
use agv_core::ParamError;
use agv_core::Pose;
use agv_plant::{IdealPlantParams, PhysicsParams};
use serde::{Deserialize, Serialize};

/// Which plant the controller drives.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PlantKind {
    /// The paper's ideal robot: no slip, wheels exactly as commanded.
    Ideal,
    /// The rapier2d robot: tire slip, castor, motors, gearboxes, speed loops, encoders on the motor shafts.
    #[default]
    Physics,
}

/// How the controller's and the plant's values are exchanged at each communication point, as a co-simulation
/// master would.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Coupling {
    /// Gauss-Seidel: the plant's counts reach the controller, whose commands (direct feedthrough) reach the plant
    /// at the same point. The paper's loop; the default.
    #[default]
    GaussSeidel,
    /// Jacobi (libcosim's fixed-step algorithm): both read the other's outputs of the point before the exchange,
    /// so the plant gets the commands the controller computed from the previous counts: one step of delay.
    Jacobi,
}

/// A whole run.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Scenario {
    /// Stop time (s); `None`: the trajectory's duration plus 5 s.
    pub stop_time: Option<f64>,
    /// The robot's true start pose, also the odometry's initial estimate; `None` keeps each one's own.
    pub initial_pose: Option<Pose>,
    /// The plant.
    pub plant: PlantKind,
    /// The exchange at each communication point.
    pub coupling: Coupling,
    /// Controller parameters.
    pub controller: ControllerParams,
    /// Parameters of the ideal plant.
    pub ideal_plant: IdealPlantParams,
    /// Parameters of the physics plant.
    pub physics_plant: PhysicsParams,
    /// The mission: laps of the controller's path and stops on it (`[mission]`, `[[mission.stops]]`).
    pub mission: Mission,
    /// The floor markers as the map gives them (`[[markers]]`: id, x, y, theta); or `marker_grid`.
    pub markers: Vec<Marker>,
    /// Markers every `spacing` metres along the route instead of a list (`[marker_grid]`).
    pub marker_grid: Option<MarkerGrid>,
    /// How far the true markers lie from the map (`[marker_survey]`).
    pub marker_survey: MarkerSurvey,
    /// Ultrasonic beacons (`[[beacons]]`: x, y, height), at most [`agv_core::marker::MAX_BEACONS`].
    pub beacons: Vec<Beacon>,
}

impl Scenario {
    /// The paper's own simulation: its values and its ideal robot.
    pub fn paper() -> Self {
        Scenario { plant: PlantKind::Ideal, ..Default::default() }
    }

    /// Reads a scenario from TOML text; unknown keys and wrong types are errors.
    pub fn from_toml(text: &str) -> Result<Self, SimError> {
        toml::from_str(text).map_err(SimError::Scenario)
    }

    /// Applies `initial_pose` to both the plant and the estimate, then validates everything.
    pub fn resolved(&self) -> Result<Scenario, ParamError> {
        let mut s = self.clone();
        s.controller.mission = s.mission.clone();
        if let Some(pose) = s.initial_pose {
            s.controller.initial_estimate = pose;
            s.ideal_plant.initial_pose = pose;
            s.physics_plant.initial_pose = pose;
        }
        // The plants first: the controller's gyro defaults below are derived from theirs.
        s.ideal_plant.validate().map_err(|e| e.under("ideal_plant"))?;
        s.physics_plant.validate().map_err(|e| e.under("physics_plant"))?;
        // The firmware knows the gyro it is built for: unless the scenario says otherwise, the plant's.
        let gyro = match s.plant {
            PlantKind::Ideal => s.ideal_plant.gyro.model(),
            PlantKind::Physics => s.physics_plant.gyro.model(),
        };
        s.controller.gyro_lsb_per_dps.get_or_insert(gyro.lsb_per_dps);
        s.controller.gyro_output_rate.get_or_insert(gyro.output_rate);
        // And its data sheet's noises (the part's, not this unit's draw): the EKF's model of it.
        s.controller.ekf_gyro_noise_density.get_or_insert(gyro.noise_density);
        s.controller.ekf_bias_random_walk.get_or_insert(gyro.bias_random_walk());
        s.controller.ekf_gyro_scale_sigma.get_or_insert(gyro.scale_error.abs());
        s.controller.validate()?;
        let measuring = s.plant == PlantKind::Physics && s.physics_plant.measuring_wheels.enabled;
        if s.controller.odometry_source == OdometrySource::Measuring && !measuring {
            return Err(ParamError::new(
                "controller.odometry_source",
                "`measuring` needs the physics plant with [physics_plant.measuring_wheels] enabled = true",
            ));
        }
        s.resolve_markers()?;
        s.resolve_beacons()?;
        if let Some(t) = s.stop_time {
            agv_core::param::positive("stop_time", t)?;
            s.controller.check_finishes_by(0.0, t, "stop_time")?;
        }
        Ok(s)
    }
}

impl Scenario {
    /// The marker map to the controller, the true markers (the map moved by the survey's error) to the physics
    /// plant, and the EKF's fix noise, unless set, from the reader's and the survey's in quadrature.
    fn resolve_markers(&mut self) -> Result<(), ParamError> {
        self.marker_survey.validate()?;
        if self.markers.is_empty() && self.marker_grid.is_none() {
            return Ok(());
        }
        let trajectory = self.controller.trajectory()?;
        let map = crate::markers::map(&self.markers, self.marker_grid.as_ref(), &trajectory, self.mission.laps)?;
        let (reader, survey) = (&self.physics_plant.marker_reader, &self.marker_survey);
        self.physics_plant.markers =
            agv_plant::marker_reader::surveyed(&map, survey.position_error, survey.angle_error, reader.seed);
        // A floor under an exact reader and map, so that the update stays well-posed.
        let position = reader.position_noise.hypot(survey.position_error).max(FIX_NOISE_FLOOR);
        let angle = reader.angle_noise.hypot(survey.angle_error).max(FIX_NOISE_FLOOR);
        self.controller.ekf_marker_position_sigma.get_or_insert(position);
        self.controller.ekf_marker_angle_sigma.get_or_insert(angle);
        self.controller.marker_map = map;
        self.controller.validate()
    }
}

impl Scenario {
    /// The beacons to the controller and the physics plant, and the EKF's range noise, unless set, the
    /// receiver's.
    fn resolve_beacons(&mut self) -> Result<(), ParamError> {
        if self.beacons.is_empty() {
            return Ok(());
        }
        if self.beacons.len() > MAX_BEACONS {
            return Err(ParamError::new(
                "beacons",
                format!("at most {MAX_BEACONS} beacons, got {}", self.beacons.len()),
            ));
        }
        agv_core::marker::check_beacons(&self.beacons)?;
        self.physics_plant.beacons = self.beacons.clone();
        let sigma = self.physics_plant.beacon_receiver.noise.max(FIX_NOISE_FLOOR);
        self.controller.ekf_beacon_range_sigma.get_or_insert(sigma);
        self.controller.beacon_map = self.beacons.clone();
        self.controller.validate()
    }
}

/// The smallest fix noise (m, rad) the EKF is given by default.
const FIX_NOISE_FLOOR: f64 = 1e-5;
