//! One FMU instance, independent of the FMI version: the state machine, the values, the model, FMU states.
//! The C ABI modules translate calls into these methods and their `Result`s into status codes and log messages.

use crate::model::Model;
use crate::variable::{Causality, Value, VarType, Values};
use serde::{Deserialize, Serialize};

/// Outcome of a call, as FMI reports it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    /// Done.
    Ok,
    /// Done, with something worth a look.
    Warning,
    /// The step could not be completed; the instance can go on from its last state.
    Discard,
    /// The call was refused or failed; the instance is as before the call.
    Error,
    /// The instance is unusable.
    Fatal,
}

/// Why a call did not succeed.
#[derive(Clone, Debug, PartialEq)]
pub struct Problem {
    /// What to answer.
    pub status: Status,
    /// What was wrong, for the log.
    pub message: String,
}

/// Result of an instance call.
pub type Outcome<T> = Result<T, Problem>;

fn error<T>(message: impl Into<String>) -> Outcome<T> {
    Err(Problem { status: Status::Error, message: message.into() })
}

/// The states of an instance (FMI 2 CS names; FMI 3 step mode is `Stepping`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Mode {
    /// After instantiation or reset: parameters and inputs may be set.
    Instantiated,
    /// Between entering and exiting initialisation mode.
    Initialization,
    /// Initialised: stepping.
    Stepping,
    /// A step failed: outputs may be read, the instance terminated, reset or restored.
    StepFailed,
    /// Terminated.
    Terminated,
}

/// Where logging goes: status, category, message.
pub type LogSink = Box<dyn Fn(Status, &str, &str)>;

/// Version of the serialized FMU state layout; a state of another version is refused.
const STATE_FORMAT: u32 = 1;

/// Everything an FMU state restores.
#[derive(Serialize, Deserialize)]
struct Snapshot {
    format: u32,
    token: String,
    mode: Mode,
    time: f64,
    start_time: f64,
    values: Values,
    model: Option<Vec<u8>>,
}

/// An instance of model `M`.
pub struct Instance<M: Model> {
    /// Instance name given by the importer.
    pub name: String,
    mode: Mode,
    values: Values,
    time: f64,
    start_time: f64,
    model: Option<M>,
    /// Parameters changed since the model was built.
    rebuild: bool,
    /// Inputs or time changed since the outputs were computed.
    outputs_stale: bool,
    log: LogSink,
    /// Debug messages (category logEvents) are logged only when on.
    pub debug_logging: bool,
}

impl<M: Model> Instance<M> {
    /// A new instance with start values, at time 0.
    pub fn new(name: String, log: LogSink, debug_logging: bool) -> Self {
        Instance {
            name,
            mode: Mode::Instantiated,
            values: Values::start(M::info().variables),
            time: 0.0,
            start_time: 0.0,
            model: None,
            rebuild: true,
            outputs_stale: true,
            log,
            debug_logging,
        }
    }

    /// Current mode.
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// Current time (s).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Logs a message (errors and warnings always; others only with debug logging on).
    pub fn log(&self, status: Status, category: &str, message: &str) {
        if status >= Status::Warning || self.debug_logging {
            (self.log)(status, category, message);
        }
    }

    /// Logs the problem of a failed call and returns its status.
    pub fn report<T>(&self, function: &str, outcome: Outcome<T>) -> Result<T, Status> {
        outcome.map_err(|p| {
            let category = match p.status {
                Status::Warning => "logStatusWarning",
                Status::Discard => "logStatusDiscard",
                Status::Fatal => "logStatusFatal",
                _ => "logStatusError",
            };
            self.log(p.status, category, &format!("{function}: {}", p.message));
            p.status
        })
    }

    fn require(&self, allowed: &[Mode], function: &str) -> Outcome<()> {
        if allowed.contains(&self.mode) {
            Ok(())
        } else {
            error(format!("{function} is not allowed in mode {:?}", self.mode))
        }
    }

    /// Sets the start time (FMI 2 setupExperiment, FMI 3 enterInitializationMode).
    pub fn setup_experiment(&mut self, start_time: f64) -> Outcome<()> {
        self.require(&[Mode::Instantiated], "setting up the experiment")?;
        if !start_time.is_finite() {
            return error(format!("start time must be finite, got {start_time}"));
        }
        self.start_time = start_time;
        self.time = start_time;
        Ok(())
    }

    /// Enters initialisation mode.
    pub fn enter_initialization(&mut self) -> Outcome<()> {
        self.require(&[Mode::Instantiated], "entering initialization mode")?;
        self.mode = Mode::Initialization;
        Ok(())
    }

    /// Builds the model if the parameters changed since it was built.
    fn ensure_model(&mut self) -> Outcome<&mut M> {
        if self.rebuild || self.model.is_none() {
            let model = M::build(&self.values).map_err(|m| Problem { status: Status::Error, message: format!("invalid parameters: {m}") })?;
            self.model = Some(model);
            self.rebuild = false;
            self.outputs_stale = true;
        }
        Ok(self.model.as_mut().expect("built above"))
    }

    /// Exits initialisation mode: the parameters are checked and the model built.
    pub fn exit_initialization(&mut self) -> Outcome<()> {
        self.require(&[Mode::Initialization], "exiting initialization mode")?;
        self.ensure_model()?;
        self.mode = Mode::Stepping;
        self.log(Status::Ok, "logEvents", "initialized");
        Ok(())
    }

    /// Checks that `vr` exists and has type `ty`.
    fn variable(&self, vr: u32, ty: VarType) -> Outcome<&'static crate::variable::Variable> {
        let table = M::info().variables;
        match table.get(vr as usize) {
            None => error(format!("unknown value reference {vr} (this model has 0..{})", table.len() - 1)),
            Some(v) if v.ty != ty => error(format!("value reference {vr} ({}) is {:?}, not {ty:?}", v.name, v.ty)),
            Some(v) => Ok(v),
        }
    }

    /// Sets one variable.
    pub fn set(&mut self, vr: u32, value: Value) -> Outcome<()> {
        let ty = match value {
            Value::Real(_) => VarType::Real,
            Value::Integer(_) => VarType::Integer,
            Value::Boolean(_) => VarType::Boolean,
        };
        let variable = self.variable(vr, ty)?;
        if let Value::Real(v) = value {
            if !v.is_finite() {
                return error(format!("{} must be finite, got {v}", variable.name));
            }
        }
        match variable.causality {
            Causality::Output => return error(format!("{} is an output and cannot be set", variable.name)),
            Causality::Parameter => {
                if !matches!(self.mode, Mode::Instantiated | Mode::Initialization) {
                    return error(format!("{} is a fixed parameter and cannot be set after initialization (mode {:?})", variable.name, self.mode));
                }
                self.rebuild = true;
            }
            Causality::Input => {
                self.require(&[Mode::Instantiated, Mode::Initialization, Mode::Stepping], "setting an input")?;
            }
        }
        self.values.set(vr, value);
        self.outputs_stale = true;
        Ok(())
    }

    /// Gets one variable of type `ty`; outputs are brought up to date first.
    pub fn get(&mut self, vr: u32, ty: VarType) -> Outcome<Value> {
        let variable = self.variable(vr, ty)?;
        self.require(&[Mode::Initialization, Mode::Stepping, Mode::StepFailed, Mode::Terminated], "getting a value")?;
        if variable.causality == Causality::Output {
            if self.mode == Mode::Initialization {
                self.ensure_model()?;
            }
            if self.outputs_stale {
                let time = self.time;
                if let Some(model) = self.model.as_mut() {
                    model.update_outputs(time, &mut self.values);
                }
                self.outputs_stale = false;
            }
        }
        Ok(self.values.get(vr).expect("checked by variable()"))
    }

    /// Advances from `time` by `step`. `time` must be the end of the last step.
    pub fn do_step(&mut self, time: f64, step: f64) -> Outcome<()> {
        self.require(&[Mode::Stepping], "doStep")?;
        if !(step > 0.0 && step.is_finite()) {
            return error(format!("communication step size must be > 0 and finite, got {step}"));
        }
        // A relative tolerance: masters accumulate their time in their own way (0.1 + 0.2 != 0.3).
        if !time.is_finite() || (time - self.time).abs() > 1e-9 * self.time.abs().max(1.0) {
            return error(format!("current communication point {time} is not the end of the last step {}", self.time));
        }
        let model = self.model.as_mut().expect("a model exists in Stepping mode");
        if let Err(message) = model.do_step(self.time, step, &self.values) {
            self.mode = Mode::StepFailed;
            return error(format!("step from t = {time} failed: {message}"));
        }
        self.time = time + step;
        self.outputs_stale = true;
        Ok(())
    }

    /// Terminates.
    pub fn terminate(&mut self) -> Outcome<()> {
        self.require(&[Mode::Stepping, Mode::StepFailed], "terminate")?;
        self.mode = Mode::Terminated;
        Ok(())
    }

    /// Back to the state right after instantiation: start values, time 0, no model.
    pub fn reset(&mut self) {
        self.mode = Mode::Instantiated;
        self.values = Values::start(M::info().variables);
        self.time = 0.0;
        self.start_time = 0.0;
        self.model = None;
        self.rebuild = true;
        self.outputs_stale = true;
    }

    /// The whole state as bytes: values, time, mode and the model's state.
    pub fn snapshot(&self) -> Outcome<Vec<u8>> {
        let snapshot = Snapshot {
            format: STATE_FORMAT,
            token: M::info().token(),
            mode: self.mode,
            time: self.time,
            start_time: self.start_time,
            values: self.values.clone(),
            model: if self.rebuild { None } else { self.model.as_ref().map(M::save) },
        };
        bincode::serialize(&snapshot).map_err(|e| Problem { status: Status::Error, message: format!("cannot serialize the state: {e}") })
    }

    /// Checks that `bytes` are a state of this model, without applying it.
    pub fn check_snapshot(&self, bytes: &[u8]) -> Outcome<()> {
        Self::decode(bytes).map(|_| ())
    }

    /// Restores a state made by [`Instance::snapshot`], here or in another instance of the same model.
    pub fn restore(&mut self, bytes: &[u8]) -> Outcome<()> {
        let (snapshot, model) = Self::decode(bytes)?;
        self.rebuild = model.is_none();
        self.model = model;
        self.mode = snapshot.mode;
        self.time = snapshot.time;
        self.start_time = snapshot.start_time;
        self.values = snapshot.values;
        self.outputs_stale = true;
        Ok(())
    }

    /// Reads and checks a serialized state, and rebuilds its model.
    fn decode(bytes: &[u8]) -> Outcome<(Snapshot, Option<M>)> {
        let snapshot: Snapshot = match bincode::deserialize(bytes) {
            Ok(s) => s,
            Err(e) => return error(format!("not an FMU state of this model ({} bytes): {e}", bytes.len())),
        };
        if snapshot.format != STATE_FORMAT {
            return error(format!("FMU state format {} is not the supported {STATE_FORMAT}", snapshot.format));
        }
        if snapshot.token != M::info().token() {
            return error(format!("FMU state is of another model or version (token {})", snapshot.token));
        }
        let table = M::info().variables;
        let types_match = snapshot.values.len() == table.len()
            && table.iter().enumerate().all(|(vr, v)| {
                matches!(
                    (v.ty, snapshot.values.get(vr as u32)),
                    (VarType::Real, Some(Value::Real(_))) | (VarType::Integer, Some(Value::Integer(_))) | (VarType::Boolean, Some(Value::Boolean(_)))
                )
            });
        if !types_match {
            return error("FMU state does not match this model's variables");
        }
        let model = match &snapshot.model {
            None => None,
            Some(bytes) => {
                let mut model = M::build(&snapshot.values).map_err(|m| Problem { status: Status::Error, message: format!("FMU state holds invalid parameters: {m}") })?;
                model.load(bytes).map_err(|m| Problem { status: Status::Error, message: format!("FMU state is corrupt: {m}") })?;
                Some(model)
            }
        };
        if !snapshot.time.is_finite() {
            return error("FMU state holds a non-finite time");
        }
        Ok((snapshot, model))
    }
}
