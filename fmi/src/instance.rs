//! One FMU instance, independent of the FMI version: the state machine, the values, the model, FMU states.
//! The C ABI modules translate calls into these methods and their `Result`s into status codes and log messages.

use crate::model::Model;
use crate::naming;
use crate::numbering::{Numbering, Reference};
use crate::row::{Binding, Row};
use crate::variable::{Causality, Value, Values, VarType, Variable};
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
    /// An internal error (a caught panic) left the instance unusable: every call but freeInstance answers Fatal.
    Broken,
}

/// The calls whose order the standard constrains.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call {
    /// FMI 2 setupExperiment; the start time of FMI 3 enterInitializationMode.
    SetupExperiment,
    /// enterInitializationMode.
    EnterInitialization,
    /// exitInitializationMode.
    ExitInitialization,
    /// Setting a parameter.
    SetParameter,
    /// Setting an input.
    SetInput,
    /// Getting any value.
    Get,
    /// doStep.
    DoStep,
    /// terminate.
    Terminate,
    /// Getting or setting an FMU state.
    State,
}

impl Call {
    /// The call as the standard names it.
    pub fn name(self) -> &'static str {
        match self {
            Call::SetupExperiment => "setupExperiment",
            Call::EnterInitialization => "enterInitializationMode",
            Call::ExitInitialization => "exitInitializationMode",
            Call::SetParameter => "setting a parameter",
            Call::SetInput => "setting an input",
            Call::Get => "getting a value",
            Call::DoStep => "doStep",
            Call::Terminate => "terminate",
            Call::State => "getting or setting an FMU state",
        }
    }
}

/// The modes in which each call is allowed: the state machine of FMI 2 Co-Simulation (section 4.2.4) and FMI 3
/// (section 4.2), for a model whose parameters are all fixed. reset and freeInstance are allowed in every mode.
const ALLOWED: &[(Call, &[Mode])] = &[
    (Call::SetupExperiment, &[Mode::Instantiated]),
    (Call::EnterInitialization, &[Mode::Instantiated]),
    (Call::ExitInitialization, &[Mode::Initialization]),
    (Call::SetParameter, &[Mode::Instantiated, Mode::Initialization]),
    (Call::SetInput, &[Mode::Instantiated, Mode::Initialization, Mode::Stepping]),
    (Call::Get, &[Mode::Initialization, Mode::Stepping, Mode::StepFailed, Mode::Terminated]),
    (Call::DoStep, &[Mode::Stepping]),
    (Call::Terminate, &[Mode::Stepping, Mode::StepFailed]),
    (Call::State, &[Mode::Instantiated, Mode::Initialization, Mode::Stepping, Mode::StepFailed, Mode::Terminated]),
];

/// Where logging goes: status, category, message.
pub type LogSink = Box<dyn Fn(Status, &str, &str)>;

/// Version of the serialized FMU state layout; a state of another version is refused.
const STATE_FORMAT: u32 = 2;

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
    /// The experiment's stop time, when the importer defined one.
    stop_time: Option<f64>,
    model: Option<M>,
    /// Parameters changed since the model was built.
    rebuild: bool,
    /// Inputs or time changed since the outputs were computed.
    outputs_stale: bool,
    log: LogSink,
    /// Debug messages (category logEvents) are logged only when on.
    debug_logging: bool,
    /// How the importer's value references name the table's rows (and FMI 3's `time`).
    numbering: Numbering,
}

fn rows<M: Model>() -> &'static [Row<M::Params, M::Inputs, M::Outputs>] {
    M::rows()
}

fn table<M: Model>() -> &'static [Variable] {
    &M::info().variables
}

impl<M: Model> Instance<M> {
    /// A new instance with start values, at time 0, its variables numbered as `numbering` says.
    pub fn new(name: String, log: LogSink, debug_logging: bool, numbering: Numbering) -> Self {
        Instance {
            name,
            mode: Mode::Instantiated,
            values: Values::start(table::<M>()),
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            model: None,
            rebuild: true,
            outputs_stale: true,
            log,
            debug_logging,
            numbering,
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

    /// Marks the instance unusable after an internal error: from now on every call but freeInstance is Fatal.
    pub fn break_down(&mut self) {
        self.mode = Mode::Broken;
    }

    /// Fatal once the instance is broken, else Ok.
    pub fn usable(&self) -> Outcome<()> {
        if self.mode == Mode::Broken {
            return Err(Problem {
                status: Status::Fatal,
                message: "an earlier internal error left this instance unusable; only freeInstance is allowed".into(),
            });
        }
        Ok(())
    }

    /// Refuses a call the current mode does not allow (Fatal once the instance is broken).
    pub fn require(&self, call: Call) -> Outcome<()> {
        self.usable()?;
        let allowed = ALLOWED.iter().find(|(c, _)| *c == call).map_or(&[][..], |(_, modes)| modes);
        if allowed.contains(&self.mode) {
            Ok(())
        } else {
            error(format!("{} is not allowed in mode {:?}", call.name(), self.mode))
        }
    }

    /// Turns debug logging on or off for `categories` (all when empty); an unknown category is refused.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Outcome<()> {
        self.usable()?;
        if let Some(unknown) =
            categories.iter().find(|c| !crate::description::LOG_CATEGORIES.iter().any(|(name, _)| name == c))
        {
            return error(format!("unknown log category {unknown:?}"));
        }
        self.debug_logging = on;
        Ok(())
    }

    /// Sets the start time and, when the importer defines it, the stop time (FMI 2 setupExperiment, FMI 3
    /// enterInitializationMode).
    pub fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Outcome<()> {
        self.require(Call::SetupExperiment)?;
        if !start_time.is_finite() {
            return error(format!("start time must be finite, got {start_time}"));
        }
        if let Some(stop) = stop_time.filter(|&stop| stop.is_nan() || stop < start_time) {
            return error(format!("stop time {stop} must not be before the start time {start_time}"));
        }
        self.start_time = start_time;
        self.stop_time = stop_time;
        self.time = start_time;
        self.rebuild = true;
        Ok(())
    }

    /// Enters initialisation mode.
    pub fn enter_initialization(&mut self) -> Outcome<()> {
        self.require(Call::EnterInitialization)?;
        self.mode = Mode::Initialization;
        Ok(())
    }

    /// The model's parameters from the values set.
    fn params(values: &Values) -> Outcome<M::Params> {
        let mut params = M::Params::default();
        for (vr, row) in rows::<M>().iter().enumerate() {
            if let Binding::Parameter { set, .. } = row.binding {
                let value = values.get(vr as u32).expect("one value per row");
                set(&mut params, value).map_err(|m| Problem {
                    status: Status::Error,
                    message: format!("invalid parameters: {}: {m}", row.name),
                })?;
            }
        }
        Ok(params)
    }

    /// The model's inputs from the values set.
    fn inputs(&self) -> M::Inputs {
        let mut inputs = M::Inputs::default();
        for (vr, row) in rows::<M>().iter().enumerate() {
            if let Binding::Input { set, .. } = row.binding {
                set(&mut inputs, self.values.get(vr as u32).expect("one value per row"));
            }
        }
        inputs
    }

    /// A model built from `values`, starting at `start_time`; refusals name the FMU's variables.
    fn build(values: &Values, start_time: f64) -> Outcome<M> {
        let params = Self::params(values)?;
        M::build(params, start_time).map_err(|e| Problem {
            status: Status::Error,
            message: format!("invalid parameters: {}", naming::refusal(rows::<M>(), &e.name, &e.reason)),
        })
    }

    /// Builds the model if the parameters changed since it was built.
    fn ensure_model(&mut self) -> Outcome<&mut M> {
        if self.rebuild || self.model.is_none() {
            self.model = Some(Self::build(&self.values, self.start_time)?);
            self.rebuild = false;
            self.outputs_stale = true;
        }
        Ok(self.model.as_mut().expect("built above"))
    }

    /// Exits initialisation mode: the parameters are checked and the model built.
    pub fn exit_initialization(&mut self) -> Outcome<()> {
        self.require(Call::ExitInitialization)?;
        self.ensure_model()?;
        if let Some(stop) = self.stop_time {
            let model = self.model.as_ref().expect("built above");
            model.check_stop_time(self.start_time, stop).map_err(|e| Problem {
                status: Status::Error,
                message: format!("invalid parameters: {}", naming::refusal(rows::<M>(), &e.name, &e.reason)),
            })?;
        }
        self.mode = Mode::Stepping;
        self.log(Status::Ok, "logEvents", "initialized");
        Ok(())
    }

    /// Checks that `vr` exists and has type `ty`.
    /// The row that `vr` names, and its variable, if it is of type `ty`.
    fn variable(&self, vr: u32, ty: VarType) -> Outcome<(u32, &'static Variable)> {
        let table = table::<M>();
        let unknown =
            || error(format!("unknown value reference {vr} (this model has {})", self.numbering.range(table.len())));
        let Reference::Row(row) = self.numbering.resolve(vr, table.len()) else { return unknown() };
        let v = &table[row];
        if v.ty != ty {
            return error(format!("value reference {vr} ({}) is {:?}, not {ty:?}", v.name, v.ty));
        }
        Ok((row as u32, v))
    }

    /// Sets one variable.
    pub fn set(&mut self, vr: u32, value: Value) -> Outcome<()> {
        self.usable()?;
        if Some(vr) == self.numbering.time() {
            self.require(Call::SetInput)?;
            return error("time is the independent variable and cannot be set");
        }
        let (row, variable) = self.variable(vr, value.ty())?;
        if let Value::Real(v) = value {
            if !v.is_finite() {
                return error(format!("{} must be finite, got {v}", variable.name));
            }
        }
        match variable.causality {
            Causality::Output => return error(format!("{} is an output and cannot be set", variable.name)),
            Causality::Parameter => {
                if self.require(Call::SetParameter).is_err() {
                    return error(format!(
                        "{} is a fixed parameter and cannot be set after initialization (mode {:?})",
                        variable.name, self.mode
                    ));
                }
                self.rebuild = true;
            }
            Causality::Input => self.require(Call::SetInput)?,
        }
        self.values.set(row, value);
        self.outputs_stale = true;
        Ok(())
    }

    /// Recomputes the outputs if inputs or time changed since they were computed.
    fn refresh_outputs(&mut self) {
        if !self.outputs_stale {
            return;
        }
        let inputs = self.inputs();
        let time = self.time;
        if let Some(model) = self.model.as_mut() {
            let outputs = model.outputs(time, &inputs);
            for (vr, row) in rows::<M>().iter().enumerate() {
                if let Binding::Output { get, .. } = row.binding {
                    self.values.set(vr as u32, get(&outputs));
                }
            }
        }
        self.outputs_stale = false;
    }

    /// Gets one variable of type `ty`; outputs are brought up to date first.
    pub fn get(&mut self, vr: u32, ty: VarType) -> Outcome<Value> {
        self.require(Call::Get)?;
        if Some(vr) == self.numbering.time() && ty == VarType::Real {
            return Ok(Value::Real(self.time));
        }
        let (row, variable) = self.variable(vr, ty)?;
        if variable.causality == Causality::Output {
            if self.mode == Mode::Initialization {
                self.ensure_model()?;
            }
            self.refresh_outputs();
        }
        Ok(self.values.get(row).expect("checked by variable()"))
    }

    /// The first Real output that is not finite, with its value.
    fn non_finite_output(&self) -> Option<(&'static str, f64)> {
        table::<M>().iter().enumerate().find_map(|(vr, v)| {
            let value = self.values.get(vr as u32)?;
            (v.causality == Causality::Output && v.ty == VarType::Real && !value.real().is_finite())
                .then(|| (v.name, value.real()))
        })
    }

    /// Advances from `time` by `step`. `time` must be the end of the last step. A step the model refuses
    /// changes nothing; a step whose outputs turn non-finite fails the instance.
    pub fn do_step(&mut self, time: f64, step: f64) -> Outcome<()> {
        self.require(Call::DoStep)?;
        if !(step > 0.0 && step.is_finite()) {
            return error(format!("communication step size must be > 0 and finite, got {step}"));
        }
        // A relative tolerance: masters accumulate their time in their own way (0.1 + 0.2 != 0.3).
        if !time.is_finite() || (time - self.time).abs() > 1e-9 * self.time.abs().max(1.0) {
            return error(format!("current communication point {time} is not the end of the last step {}", self.time));
        }
        let inputs = self.inputs();
        let model = self.model.as_mut().expect("a model exists in Stepping mode");
        model.do_step(self.time, step, &inputs).map_err(|m| Problem {
            status: Status::Error,
            message: format!("step of {step} s from t = {time} refused: {m}"),
        })?;
        self.time = time + step;
        self.outputs_stale = true;
        self.refresh_outputs();
        if let Some((name, value)) = self.non_finite_output() {
            self.mode = Mode::StepFailed;
            return error(format!(
                "the step to t = {} made output {name} {value}: the model's state is lost; reset or \
                restore an earlier FMU state",
                self.time
            ));
        }
        if let Some(note) = self.model.as_mut().and_then(|m| m.warning()) {
            return Err(Problem { status: Status::Warning, message: format!("step to t = {}: {note}", self.time) });
        }
        Ok(())
    }

    /// Terminates.
    pub fn terminate(&mut self) -> Outcome<()> {
        self.require(Call::Terminate)?;
        self.mode = Mode::Terminated;
        Ok(())
    }

    /// Back to the state right after instantiation: start values, time 0, no model. Refused once broken.
    pub fn reset(&mut self) -> Outcome<()> {
        self.usable()?;
        self.mode = Mode::Instantiated;
        self.values = Values::start(table::<M>());
        self.time = 0.0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.model = None;
        self.rebuild = true;
        self.outputs_stale = true;
        Ok(())
    }

    /// The whole state as bytes: values, time, mode and the model's state.
    pub fn snapshot(&self) -> Outcome<Vec<u8>> {
        self.require(Call::State)?;
        let snapshot = Snapshot {
            format: STATE_FORMAT,
            token: M::info().token(),
            mode: self.mode,
            time: self.time,
            start_time: self.start_time,
            values: self.values.clone(),
            model: if self.rebuild { None } else { self.model.as_ref().map(M::save) },
        };
        bincode::serialize(&snapshot)
            .map_err(|e| Problem { status: Status::Error, message: format!("cannot serialize the state: {e}") })
    }

    /// Checks that `bytes` are a state of this model, without applying it.
    pub fn check_snapshot(&self, bytes: &[u8]) -> Outcome<()> {
        self.require(Call::State)?;
        Self::decode(bytes).map(|_| ())
    }

    /// Restores a state made by [`Instance::snapshot`] of this model.
    pub fn restore(&mut self, bytes: &[u8]) -> Outcome<()> {
        self.require(Call::State)?;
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
        let table = table::<M>();
        let types_match = snapshot.values.len() == table.len()
            && table.iter().enumerate().all(|(vr, v)| snapshot.values.get(vr as u32).map(Value::ty) == Some(v.ty));
        if !types_match {
            return error("FMU state does not match this model's variables");
        }
        if !snapshot.time.is_finite() || !snapshot.start_time.is_finite() || snapshot.mode == Mode::Broken {
            return error("FMU state holds a non-finite time or a broken instance");
        }
        let model = match &snapshot.model {
            None => None,
            Some(bytes) => {
                let mut model = Self::build(&snapshot.values, snapshot.start_time).map_err(|p| Problem {
                    status: Status::Error,
                    message: format!("FMU state holds {}", p.message),
                })?;
                model
                    .load(bytes)
                    .map_err(|m| Problem { status: Status::Error, message: format!("FMU state is corrupt: {m}") })?;
                Some(model)
            }
        };
        Ok((snapshot, model))
    }
}
