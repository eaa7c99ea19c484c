//! A controller FMU and the plant FMU as the closed loop's controller and plant. Their outputs come back into the
//! native types (`ControlOutput`, `GroundTruth`) through the FMU tables' output rows, by name: an output the FMU has
//! sets its field, so that our FMUs give the native numbers to the bit. A controller FMU that is not ours needs only
//! `encoderLeft`, `encoderRight` (and `gyroCounts`, if it has it) in and `wheelSpeedRightCmd`, `wheelSpeedLeftCmd` out;
//! what it does not output (reference, estimate, errors) comes from this project's controller observing the same
//! encoder counts, and its limits count as inactive.

use super::slave::{Kind, Slave, Variables};
use crate::error::FmuError;
use agv_controller::limits::LimitFlags;
use agv_controller::{ControlOutput, SampledController};
use agv_core::counts::Measurements;
use agv_core::kinematics::WheelSpeeds;
use agv_fmi::row::{Binding, Row};
use agv_fmi::variable::{Value, VarType};
use agv_fmu_plant_model::PlantOutputs;
use agv_sim::closed_loop::{LoopController, LoopPlant, Observation, StepError};

/// The outputs of `rows` that the FMU has, with the kind it has them in, and their setters.
struct Readback<O: 'static> {
    reals: Vec<u32>,
    real_setters: Vec<agv_fmi::row::Put<O>>,
    integers: Vec<u32>,
    integer_setters: Vec<agv_fmi::row::Put<O>>,
    booleans: Vec<u32>,
    boolean_setters: Vec<agv_fmi::row::Put<O>>,
}

impl<O: 'static> Readback<O> {
    fn new<P, I>(rows: &'static [Row<P, I, O>], variables: &Variables) -> Self {
        let mut r = Readback {
            reals: vec![],
            real_setters: vec![],
            integers: vec![],
            integer_setters: vec![],
            booleans: vec![],
            boolean_setters: vec![],
        };
        for row in rows {
            let Binding::Output { set: Some(set), .. } = row.binding else { continue };
            match variables.get(row.name) {
                Some(&(vr, Kind::Real)) => (r.reals.push(vr), r.real_setters.push(set)),
                Some(&(vr, Kind::Integer)) => (r.integers.push(vr), r.integer_setters.push(set)),
                Some(&(vr, Kind::Boolean)) => (r.booleans.push(vr), r.boolean_setters.push(set)),
                None => ((), ()),
            };
        }
        r
    }

    /// Reads them all from `slave` into `out`.
    fn read(&self, slave: &mut Slave, out: &mut O) -> Result<(), FmuError> {
        let mut reals = vec![0.0; self.reals.len()];
        slave.get_real(&self.reals, &mut reals)?;
        for (set, v) in self.real_setters.iter().zip(reals) {
            set(out, Value::Real(v));
        }
        let mut integers = vec![0; self.integers.len()];
        slave.get_integer(&self.integers, &mut integers)?;
        for (set, v) in self.integer_setters.iter().zip(integers) {
            set(out, Value::Integer(v));
        }
        let mut booleans = vec![false; self.booleans.len()];
        slave.get_boolean(&self.booleans, &mut booleans)?;
        for (set, v) in self.boolean_setters.iter().zip(booleans) {
            set(out, Value::Boolean(v));
        }
        Ok(())
    }

    fn has(&self, vr: u32) -> bool {
        self.reals.contains(&vr) || self.integers.contains(&vr) || self.booleans.contains(&vr)
    }
}

/// The value reference of `name` if the FMU has it with `kind`.
pub fn find(variables: &Variables, name: &str, kind: Kind, model: &str) -> Result<u32, FmuError> {
    match variables.get(name) {
        Some(&(vr, k)) if k == kind => Ok(vr),
        Some(&(_, k)) => {
            Err(FmuError::Variable { model: model.into(), reason: format!("{name} is {k:?}, the loop needs {kind:?}") })
        }
        None => {
            Err(FmuError::Variable { model: model.into(), reason: format!("no variable {name}, which the loop needs") })
        }
    }
}

/// The controller FMU's inputs that AgvController's table reads from the readings, where the FMU has them with
/// the type of the table (another controller FMU may have only the encoders, or the gyro too).
fn sensor_inputs(variables: &Variables) -> Vec<(u32, Kind, agv_fmi::row::Get<Measurements>)> {
    agv_fmu_controller_model::ROWS
        .iter()
        .filter_map(|row| {
            let Binding::Input { get, .. } = row.binding else { return None };
            let kind = match row.ty {
                VarType::Real => Kind::Real,
                VarType::Integer => Kind::Integer,
                VarType::Boolean => Kind::Boolean,
            };
            match variables.get(row.name) {
                Some(&(vr, k)) if k == kind => Some((vr, kind, get)),
                _ => None,
            }
        })
        .collect()
}

/// A controller FMU in the closed loop.
pub struct FmuController {
    slave: Slave,
    observer: SampledController,
    readback: Readback<ControlOutput>,
    /// The readings' inputs beyond the encoders' the FMU has, by AgvController's rows: value reference, kind,
    /// and how the row reads the value from the readings.
    sensors: Vec<(u32, Kind, agv_fmi::row::Get<Measurements>)>,
    /// The FMU outputs its limit flag.
    tells_limits: bool,
    /// The FMU outputs its speed and turn rate.
    tells_velocity: bool,
    time: f64,
}

impl FmuController {
    /// Wraps an initialised `slave`; `observer` is this project's controller with the scenario's parameters.
    pub fn new(slave: Slave, observer: SampledController, variables: &Variables) -> Result<Self, FmuError> {
        let model = "controller FMU";
        for name in ["encoderLeft", "encoderRight"] {
            find(variables, name, Kind::Integer, model)?;
        }
        let sensors = sensor_inputs(variables);
        for name in ["wheelSpeedRightCmd", "wheelSpeedLeftCmd"] {
            find(variables, name, Kind::Real, model)?;
        }
        let readback = Readback::new(&agv_fmu_controller_model::ROWS, variables);
        let present = |name: &str| variables.get(name).is_some_and(|(vr, _)| readback.has(*vr));
        let (tells_limits, tells_velocity) = (present("limitActive"), present("vCmd") && present("wCmd"));
        let time = observer.next_sample_time();
        Ok(FmuController { slave, observer, readback, sensors, tells_limits, tells_velocity, time })
    }

    /// The FMU's outputs for `measured` on top of what the observer computes.
    fn outputs(&mut self, measured: Measurements, observed: ControlOutput) -> Result<ControlOutput, FmuError> {
        for (vr, kind, get) in &self.sensors {
            match (kind, get(&measured)) {
                (Kind::Integer, Value::Integer(v)) => self.slave.set_integer(&[*vr], &[v])?,
                (Kind::Real, Value::Real(v)) => self.slave.set_real(&[*vr], &[v])?,
                (Kind::Boolean, Value::Boolean(v)) => self.slave.set_boolean(&[*vr], &[v])?,
                _ => unreachable!("sensor_inputs keeps the inputs of the rows' own type"),
            }
        }
        let mut out = observed;
        if !self.tells_limits {
            out.limits = LimitFlags::default();
        }
        self.readback.read(&mut self.slave, &mut out)?;
        if !self.tells_velocity {
            let (v, w) = self.observer.params().geometry().body_velocity(out.wheel_commands);
            (out.speed, out.turn_rate) = (v, w);
        }
        Ok(out)
    }
}

impl LoopController for FmuController {
    fn preview(&mut self, measured: Measurements) -> Result<ControlOutput, StepError> {
        let observed = self.observer.preview(measured).0;
        self.outputs(measured, observed).map_err(|e| StepError::Controller(e.into()))
    }

    fn sample(&mut self, measured: Measurements) -> Result<ControlOutput, StepError> {
        let observed = self.observer.sample(measured);
        let out = self.outputs(measured, observed).map_err(|e| StepError::Controller(e.into()))?;
        let ts = self.observer.params().sample_time;
        self.slave.do_step(self.time, ts).map_err(|e| StepError::Controller(e.into()))?;
        self.time = self.observer.next_sample_time();
        Ok(out)
    }
}

/// The plant FMU in the closed loop.
pub struct FmuPlant {
    slave: Slave,
    readback: Readback<PlantOutputs>,
    setpoints: [u32; 2],
    time: f64,
}

impl FmuPlant {
    /// Wraps an initialised plant `slave` starting at `time` (s).
    pub fn new(slave: Slave, variables: &Variables, time: f64) -> Result<Self, FmuError> {
        let model = "plant FMU";
        let setpoints = [
            find(variables, "wheelSpeedRightCmd", Kind::Real, model)?,
            find(variables, "wheelSpeedLeftCmd", Kind::Real, model)?,
        ];
        for (name, kind) in [
            ("x", Kind::Real),
            ("y", Kind::Real),
            ("theta", Kind::Real),
            ("encoderLeft", Kind::Integer),
            ("encoderRight", Kind::Integer),
        ] {
            find(variables, name, kind, model)?;
        }
        Ok(FmuPlant { slave, readback: Readback::new(&agv_fmu_plant_model::ROWS, variables), setpoints, time })
    }
}

impl FmuPlant {
    fn read_shown(&mut self) -> Result<PlantOutputs, FmuError> {
        let mut shown = PlantOutputs::default();
        self.readback.read(&mut self.slave, &mut shown)?;
        Ok(shown)
    }

    fn step(&mut self, dt: f64, commands: WheelSpeeds) -> Result<(), FmuError> {
        self.slave.set_real(&self.setpoints, &[commands.right, commands.left])?;
        self.slave.do_step(self.time, dt)?;
        self.time += dt;
        Ok(())
    }
}

impl LoopPlant for FmuPlant {
    fn observe(&mut self) -> Result<Observation, StepError> {
        let shown = self.read_shown().map_err(|e| StepError::Plant(e.into()))?;
        let truth = shown.truth;
        let measured = Measurements {
            encoders: truth.encoders,
            gyro: truth.gyro,
            marker: shown.marker,
            beacons: shown.beacons,
            measuring: truth.measuring,
        };
        Ok((truth.pose, measured, Some(truth)))
    }

    fn advance(&mut self, dt: f64, commands: WheelSpeeds) -> Result<(), StepError> {
        self.step(dt, commands).map_err(|e| StepError::Plant(e.into()))
    }
}
