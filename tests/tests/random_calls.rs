//! A seeded random-call harness through the C ABI of the shipped binaries: both models, both FMI versions,
//! thousands of sequences mixing legal and illegal calls, NaN, infinities and extremes of every parameter,
//! garbage, freed and foreign instances and states, huge, tiny and negative steps. A sequence fails on a
//! crash, on a hang (a time limit per sequence), on a status that is not one of FMI's five, on Fatal (which
//! only an internal error gives), on an error without a log message, and on OK where the standard demands an
//! error. Any OK get of a Real must give finite values.

use agv_fmi::variable::{Causality, VarType};
use agv_fmi::ModelInfo;
use agv_fmu_controller_model as controller;
use agv_fmu_plant_model as plant;
use agv_fmu_system_model as system;
use agv_tests::abi::{logged, Api, Fmi2, Fmi3, Ptr};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::ffi::CStr;
use std::fmt::Write as _;
use std::sync::mpsc;
use std::sync::{Arc, Mutex};
use std::time::Duration;

/// Sequences per model and FMI version, calls per sequence.
const SEQUENCES: u64 = 1500;
const CALLS: usize = 50;
/// A sequence that takes longer than this hangs (each call is bounded at about a second by the FMU).
const SEQUENCE_LIMIT: Duration = Duration::from_secs(60);

/// What the harness knows of the instance's mode; `Unknown` after a failed step (it may or may not have
/// failed the instance), until a call tells.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Mode {
    Instantiated,
    Initialization,
    Stepping,
    Terminated,
    Unknown,
}

/// A state handed out by the FMU, with what the instance was when it was taken.
#[derive(Clone, Copy)]
struct Saved {
    ptr: Ptr,
    mode: Mode,
    time: f64,
    start: f64,
}

/// The other model's library: its instance and state pointers are foreign here.
struct Foreign {
    instance: Ptr,
    state: Ptr,
    state_bytes: Vec<u8>,
}

struct Sequence<'a> {
    api: &'a dyn Api,
    info: &'a ModelInfo,
    /// FMI 3's `time` variable.
    time_vr: Option<u32>,
    rng: ChaCha8Rng,
    seed: u64,
    i: Ptr,
    mode: Mode,
    time: f64,
    start: f64,
    pending_start: f64,
    states: Vec<Saved>,
    freed: Vec<Ptr>,
    foreign: &'a Foreign,
    trace: Vec<String>,
    current: Arc<Mutex<String>>,
    /// A parameter and the extreme value this sequence gives it before initialisation.
    extreme: Option<(u32, f64)>,
}

/// The extremes every Real parameter is tried with, one sequence each.
const EXTREMES: [f64; 8] = [1e308, -1e308, 1e-300, -1e-300, 5e-324, 0.0, 1e6, -1e6];

/// The value references of the model's Real variables of `causality`.
fn real_references(info: &ModelInfo, causality: Causality) -> Vec<u32> {
    let real = |v: &&agv_fmi::variable::Variable| v.causality == causality && v.ty == VarType::Real;
    info.variables.iter().enumerate().filter(|(_, v)| real(v)).map(|(vr, _)| vr as u32).collect()
}

/// The `k`-th (parameter, extreme) pair, for the first sequences of a run; `None` after all were tried.
fn extreme(info: &ModelInfo, k: u64) -> Option<(u32, f64)> {
    let parameters = real_references(info, Causality::Parameter);
    let k = k as usize;
    (k < parameters.len() * EXTREMES.len()).then(|| (parameters[k % parameters.len()], EXTREMES[k / parameters.len()]))
}

/// Start value of variable `vr` as the model description gives it.
fn start_of(info: &ModelInfo, vr: u32) -> f64 {
    info.variables.get(vr as usize).map_or(1.0, |v| v.start)
}

impl Sequence<'_> {
    fn fail(&self, reason: &str) -> ! {
        let mut trace = String::new();
        for line in self.trace.iter().rev().take(30).rev() {
            let _ = writeln!(trace, "  {line}");
        }
        panic!("{} seed {}: {reason}\nlast calls:\n{trace}", self.info.name, self.seed);
    }

    /// Records a call and checks its status: one of the five, never Fatal, logged unless OK, and not OK when
    /// `must_fail`, and OK when `must_succeed`.
    fn check(&mut self, call: String, before: usize, status: u32, must_fail: bool, must_succeed: bool) -> bool {
        self.trace.push(format!("{call} -> {status}"));
        if status > 4 {
            self.fail(&format!("{call}: status {status} is not an FMI status"));
        }
        if status == 4 {
            self.fail(&format!("{call}: Fatal, an internal error"));
        }
        if status != 0 && logged() == before {
            self.fail(&format!("{call}: status {status} without a log message"));
        }
        if must_fail && status == 0 {
            self.fail(&format!("{call}: OK where the standard demands an error"));
        }
        if must_succeed && status != 0 {
            self.fail(&format!("{call}: status {status} where it must succeed"));
        }
        status == 0
    }

    fn announce(&self, call: &str) {
        *self.current.lock().unwrap() = format!("{} seed {}: {call}", self.info.name, self.seed);
    }

    /// [`Self::announce`]s `call` and gives it back.
    fn announced(&self, call: String) -> String {
        self.announce(&call);
        call
    }

    /// A value reference: mostly the table's, sometimes `time`, one past the end or far out.
    fn vr(&mut self) -> u32 {
        let n = self.info.variables.len() as u32;
        match self.rng.random_range(0..40) {
            0 => n,
            1 => u32::MAX,
            2 => n + self.rng.random_range(1..1000),
            _ => self.rng.random_range(0..n),
        }
    }

    fn real_value(&mut self, start: f64) -> f64 {
        match self.rng.random_range(0..24) {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => f64::NEG_INFINITY,
            3 => 1e308,
            4 => -1e308,
            5 => 1e-300,
            6 => 5e-324,
            7 => -1e-300,
            8 => 0.0,
            9 => -start,
            10 => self.rng.random_range(-50.0..50.0),
            11..=13 => start * self.rng.random_range(0.5..2.0),
            _ => start,
        }
    }

    fn integer_value(&mut self, start: f64) -> i32 {
        match self.rng.random_range(0..12) {
            0 => i32::MIN,
            1 => i32::MAX,
            2 => -1,
            3 => 0,
            4 => self.rng.random_range(-5..10),
            _ => start as i32,
        }
    }

    /// Why setting `vr` with a value of type `ty` must fail, if it must.
    fn set_must_fail(&self, vr: u32, ty: VarType, finite: bool) -> bool {
        if Some(vr) == self.time_vr {
            return true;
        }
        let Some(v) = self.info.variables.get(vr as usize) else { return true };
        if v.ty != ty || !finite || v.causality == Causality::Output {
            return true;
        }
        match v.causality {
            Causality::Parameter => matches!(self.mode, Mode::Stepping | Mode::Terminated),
            Causality::Input => self.mode == Mode::Terminated,
            Causality::Output => true,
        }
    }

    fn get_must_fail(&self, vr: u32, ty: VarType) -> bool {
        if self.mode == Mode::Instantiated {
            return true;
        }
        if Some(vr) == self.time_vr {
            return ty != VarType::Real;
        }
        self.info.variables.get(vr as usize).is_none_or(|v| v.ty != ty)
    }

    fn set(&mut self) {
        let n = self.rng.random_range(1..4);
        let vrs: Vec<u32> = (0..n).map(|_| self.vr()).collect();
        let ty = [VarType::Real, VarType::Integer, VarType::Boolean][self.rng.random_range(0..3)];
        let before = logged();
        let starts: Vec<f64> = vrs.iter().map(|&vr| start_of(self.info, vr)).collect();
        let (status, must_fail, call) = match ty {
            VarType::Real => {
                let values: Vec<f64> = starts.into_iter().map(|s| self.real_value(s)).collect();
                let must_fail = vrs.iter().zip(&values).any(|(&vr, v)| self.set_must_fail(vr, ty, v.is_finite()));
                let call = self.announced(format!("setReal {vrs:?} {values:?}"));
                (self.api.set_real(self.i, &vrs, &values), must_fail, call)
            }
            VarType::Integer => {
                let values: Vec<i32> = starts.into_iter().map(|s| self.integer_value(s)).collect();
                let must_fail = vrs.iter().any(|&vr| self.set_must_fail(vr, ty, true));
                let call = self.announced(format!("setInteger {vrs:?} {values:?}"));
                (self.api.set_integer(self.i, &vrs, &values), must_fail, call)
            }
            VarType::Boolean => {
                let values: Vec<bool> = vrs.iter().map(|_| self.rng.random()).collect();
                let must_fail = vrs.iter().any(|&vr| self.set_must_fail(vr, ty, true));
                let call = self.announced(format!("setBoolean {vrs:?} {values:?}"));
                (self.api.set_boolean(self.i, &vrs, &values), must_fail, call)
            }
        };
        self.check(call, before, status, must_fail, false);
    }

    fn get(&mut self) {
        let n = self.rng.random_range(1..5);
        let vrs: Vec<u32> = (0..n).map(|_| self.vr()).collect();
        let ty = [VarType::Real, VarType::Integer, VarType::Boolean][self.rng.random_range(0..3)];
        let must_fail = vrs.iter().any(|&vr| self.get_must_fail(vr, ty));
        let before = logged();
        self.announce(&format!("get{ty:?} {vrs:?}"));
        let status = match ty {
            VarType::Real => {
                let mut values = vec![0.0; n];
                let status = self.api.get_real(self.i, &vrs, &mut values);
                if status == 0 && values.iter().any(|v| !v.is_finite()) {
                    self.fail(&format!("getReal {vrs:?} answered OK with {values:?}"));
                }
                status
            }
            VarType::Integer => self.api.get_integer(self.i, &vrs, &mut vec![0; n]),
            VarType::Boolean => self.api.get_boolean(self.i, &vrs, &mut vec![false; n]),
        };
        self.check(format!("get{ty:?} {vrs:?}"), before, status, must_fail, false);
    }

    /// After an OK step every Real output is finite.
    fn check_outputs(&mut self) {
        let vrs = real_references(self.info, Causality::Output);
        let mut values = vec![0.0; vrs.len()];
        let before = logged();
        let status = self.api.get_real(self.i, &vrs, &mut values);
        self.check("getReal (all Real outputs)".into(), before, status, false, true);
        if let Some((vr, v)) = vrs.iter().zip(&values).find(|(_, v)| !v.is_finite()) {
            self.fail(&format!("after an OK step, output {} is {v}", self.info.variables[*vr as usize].name));
        }
    }

    fn do_step(&mut self) {
        let t = match self.rng.random_range(0..20) {
            0 => f64::NAN,
            1 => self.time + 0.05,
            2 => -1.0,
            3 => 1e300,
            _ => self.time,
        };
        let h = match self.rng.random_range(0..24) {
            0 => 1e-300,
            1 => 5e-324,
            2 => 0.0,
            3 => -0.1,
            4 => 1e300,
            5 => 1e9,
            6 => f64::NAN,
            7 => f64::INFINITY,
            8 => 1e-3,
            9 => 0.05,
            10 => 0.2,
            _ => 0.1,
        };
        let wrong_time = self.mode == Mode::Stepping && (t - self.time).abs() > 1e-9 * self.time.abs().max(1.0);
        let callable = matches!(self.mode, Mode::Stepping | Mode::Unknown);
        let step_valid = h > 0.0 && h.is_finite() && t.is_finite();
        let must_fail = !callable || !step_valid || wrong_time;
        let call = format!("doStep t = {t} h = {h}");
        self.announce(&call);
        let before = logged();
        let status = self.api.do_step(self.i, t, h);
        if self.check(call, before, status, must_fail, false) {
            self.mode = Mode::Stepping;
            self.time = t + h;
            self.check_outputs();
        } else if self.mode == Mode::Stepping {
            self.mode = Mode::Unknown;
        }
    }

    fn lifecycle(&mut self) {
        let before = logged();
        match self.rng.random_range(0..7) {
            0 => {
                let start = [0.0, 0.0, 0.0, 1e12, -5.0, 1e300, f64::NAN, f64::INFINITY][self.rng.random_range(0..8)];
                self.announce(&format!("setupExperiment {start}"));
                match self.api.setup(self.i, start) {
                    Some(status) => {
                        let must_fail = !matches!(self.mode, Mode::Instantiated | Mode::Unknown) || !start.is_finite();
                        if self.check(format!("setupExperiment {start}"), before, status, must_fail, false) {
                            self.start = start;
                        }
                    }
                    None => self.pending_start = start,
                }
            }
            1 | 2 => {
                let start = self.pending_start;
                let fmi3 = self.time_vr.is_some();
                self.announce("enterInitializationMode");
                let status = self.api.enter(self.i, start);
                let must_fail =
                    !matches!(self.mode, Mode::Instantiated | Mode::Unknown) || (fmi3 && !start.is_finite());
                if self.check(format!("enterInitializationMode (start {start})"), before, status, must_fail, false) {
                    self.mode = Mode::Initialization;
                    if fmi3 {
                        self.start = start;
                    }
                }
            }
            3 | 4 => {
                self.announce("exitInitializationMode");
                let status = self.api.exit(self.i);
                let must_fail = !matches!(self.mode, Mode::Initialization | Mode::Unknown);
                if self.check("exitInitializationMode".into(), before, status, must_fail, false) {
                    self.mode = Mode::Stepping;
                    self.time = self.start;
                }
            }
            5 => {
                self.announce("terminate");
                let status = self.api.terminate(self.i);
                let must_fail = matches!(self.mode, Mode::Instantiated | Mode::Initialization | Mode::Terminated);
                if self.check("terminate".into(), before, status, must_fail, false) {
                    self.mode = Mode::Terminated;
                }
            }
            _ => {
                self.announce("reset");
                let status = self.api.reset(self.i);
                self.check("reset".into(), before, status, false, true);
                (self.mode, self.time, self.start, self.pending_start) = (Mode::Instantiated, 0.0, 0.0, 0.0);
            }
        }
    }

    fn states(&mut self) {
        let before = logged();
        let mut garbage = [0xA5u64; 64];
        let garbage_ptr = garbage.as_mut_ptr() as Ptr;
        match self.rng.random_range(0..9) {
            0 | 1 => {
                // A new state, or one handed back to be overwritten.
                let reuse = !self.states.is_empty() && self.rng.random_bool(0.3);
                let index = if reuse { self.rng.random_range(0..self.states.len()) } else { usize::MAX };
                let mut ptr = if reuse { self.states[index].ptr } else { std::ptr::null_mut() };
                self.announce("getFMUState");
                let status = self.api.get_state(self.i, &mut ptr);
                self.check(format!("getFMUState (reuse {reuse})"), before, status, false, true);
                let saved = Saved { ptr, mode: self.mode, time: self.time, start: self.start };
                // The allocator may hand out a freed state's address again.
                self.freed.retain(|p| *p != ptr);
                if reuse {
                    self.states[index] = saved;
                } else {
                    self.states.push(saved);
                }
            }
            2 => {
                let mut ptr = garbage_ptr;
                self.announce("getFMUState into garbage");
                let status = self.api.get_state(self.i, &mut ptr);
                self.check("getFMUState with *state garbage".into(), before, status, true, false);
            }
            3 | 4 => {
                let choice = self.rng.random_range(0..10);
                let (what, ptr, own) = match choice {
                    0 => ("garbage", garbage_ptr, None),
                    1 => ("foreign", self.foreign.state, None),
                    2 if !self.freed.is_empty() => {
                        ("freed", self.freed[self.rng.random_range(0..self.freed.len())], None)
                    }
                    _ if !self.states.is_empty() => {
                        let s = self.states[self.rng.random_range(0..self.states.len())];
                        ("own", s.ptr, Some(s))
                    }
                    _ => ("NULL", std::ptr::null_mut(), None),
                };
                self.announce(&format!("setFMUState {what}"));
                let status = self.api.set_state(self.i, ptr);
                if self.check(format!("setFMUState ({what})"), before, status, own.is_none(), own.is_some()) {
                    let s = own.expect("only an own state restores");
                    (self.mode, self.time, self.start) = (s.mode, s.time, s.start);
                }
            }
            5 => {
                if self.states.is_empty() || self.rng.random_bool(0.2) {
                    let mut ptr = garbage_ptr;
                    self.announce("freeFMUState garbage");
                    let status = self.api.free_state(self.i, &mut ptr);
                    self.check("freeFMUState (garbage)".into(), before, status, true, false);
                } else {
                    let s = self.states.swap_remove(self.rng.random_range(0..self.states.len()));
                    let mut ptr = s.ptr;
                    self.announce("freeFMUState own");
                    let status = self.api.free_state(self.i, &mut ptr);
                    self.check("freeFMUState (own)".into(), before, status, false, true);
                    if !ptr.is_null() {
                        self.fail("freeFMUState left the pointer set");
                    }
                    self.freed.push(s.ptr);
                }
            }
            6 if !self.states.is_empty() => {
                let s = self.states[self.rng.random_range(0..self.states.len())];
                self.announce("serializeFMUState");
                let (status, bytes) = self.api.serialize(self.i, s.ptr);
                self.check("serializeFMUState (own)".into(), before, status, false, true);
                let before = logged();
                let mut ptr = std::ptr::null_mut();
                self.announce("deserializeFMUState own bytes");
                let status = self.api.deserialize(self.i, &bytes, &mut ptr);
                self.check("deserializeFMUState (own bytes)".into(), before, status, false, true);
                self.freed.retain(|p| *p != ptr);
                self.states.push(Saved { ptr, ..s });
                let before = logged();
                let cut = bytes[..bytes.len() / 2].to_vec();
                let mut ptr = std::ptr::null_mut();
                let status = self.api.deserialize(self.i, &cut, &mut ptr);
                self.check("deserializeFMUState (truncated)".into(), before, status, true, false);
            }
            _ => {
                let bytes: Vec<u8> = match self.rng.random_range(0..3) {
                    0 => self.foreign.state_bytes.clone(),
                    1 => (0..self.rng.random_range(0..600)).map(|_| self.rng.random()).collect(),
                    _ => Vec::new(),
                };
                let mut ptr = std::ptr::null_mut();
                self.announce("deserializeFMUState garbage");
                let status = self.api.deserialize(self.i, &bytes, &mut ptr);
                self.check(
                    format!("deserializeFMUState ({} foreign or random bytes)", bytes.len()),
                    before,
                    status,
                    true,
                    false,
                );
            }
        }
    }

    fn misc(&mut self) {
        let before = logged();
        match self.rng.random_range(0..4) {
            0 => {
                let pool: [&CStr; 4] = [c"logEvents", c"logStatusError", c"logBogus%s%n", c""];
                let n = self.rng.random_range(0..3);
                let categories: Vec<&CStr> = (0..n).map(|_| pool[self.rng.random_range(0..pool.len())]).collect();
                let must_fail =
                    categories.iter().any(|c| !c.to_bytes().starts_with(b"logE") && !c.to_bytes().starts_with(b"logS"));
                self.announce("setDebugLogging");
                let status = self.api.debug_logging(self.i, self.rng.random(), &categories);
                self.check(format!("setDebugLogging {categories:?}"), before, status, must_fail, false);
            }
            1 => {
                // The other model's instance, passed to this library.
                self.announce("doStep on a foreign instance");
                let status = self.api.do_step(self.foreign.instance, 0.0, 0.1);
                self.trace.push(format!("doStep (foreign instance) -> {status}"));
                if status != 3 {
                    self.fail(&format!("an instance of the other model got status {status}, not Error"));
                }
            }
            2 => {
                self.announce("calls on NULL");
                let null = std::ptr::null_mut();
                for status in [self.api.do_step(null, 0.0, 0.1), self.api.reset(null), self.api.exit(null)] {
                    if status != 3 {
                        self.fail(&format!("a NULL instance got status {status}, not Error"));
                    }
                }
            }
            _ => {
                let mut garbage = [0u64; 32];
                self.announce("terminate on garbage");
                let status = self.api.terminate(garbage.as_mut_ptr() as Ptr);
                if status != 3 {
                    self.fail(&format!("a garbage instance got status {status}, not Error"));
                }
            }
        }
    }

    /// The usual start of a simulation, with a few parameters changed within a factor of 1.25 and a start
    /// time that may be far from 0: so that most sequences go on to step the model.
    fn initialise(&mut self) {
        let start = [0.0, 0.0, 0.0, 3.7, -5.0, 1e12][self.rng.random_range(0..6)];
        let before = logged();
        match self.api.setup(self.i, start) {
            Some(status) => {
                self.check(format!("setupExperiment {start}"), before, status, false, true);
                self.start = start;
            }
            None => self.pending_start = start,
        }
        for _ in 0..self.rng.random_range(0..4) {
            let vr = self.rng.random_range(0..self.info.variables.len() as u32);
            let v = &self.info.variables[vr as usize];
            if v.causality != Causality::Parameter || v.ty != VarType::Real {
                continue;
            }
            let value = v.start * self.rng.random_range(0.8..1.25);
            let before = logged();
            let status = self.api.set_real(self.i, &[vr], &[value]);
            self.check(format!("setReal [{vr}] [{value}] ({})", v.name), before, status, false, true);
        }
        // Half the sequences switch one of the models' options (an Integer parameter that is a code, such as
        // speedProfile, tireModel or odometryMethod) to a code from 0 to 2, valid or not.
        let codes: Vec<u32> = (0..self.info.variables.len() as u32)
            .filter(|&vr| {
                let v = &self.info.variables[vr as usize];
                v.causality == Causality::Parameter && v.ty == VarType::Integer && v.start < 3.0
            })
            .collect();
        if !codes.is_empty() && self.rng.random_bool(0.5) {
            let vr = codes[self.rng.random_range(0..codes.len())];
            let value = self.rng.random_range(0..3);
            let before = logged();
            let status = self.api.set_integer(self.i, &[vr], &[value]);
            let name = self.info.variables[vr as usize].name;
            self.check(format!("setInteger [{vr}] [{value}] ({name})"), before, status, false, true);
        }
        if let Some((vr, value)) = self.extreme {
            let before = logged();
            let status = self.api.set_real(self.i, &[vr], &[value]);
            self.check(
                format!("setReal [{vr}] [{value}] ({}, extreme)", self.info.variables[vr as usize].name),
                before,
                status,
                false,
                true,
            );
        }
        let before = logged();
        let status = self.api.enter(self.i, self.pending_start);
        self.check("enterInitializationMode".into(), before, status, false, true);
        if self.time_vr.is_some() {
            self.start = self.pending_start;
        }
        let before = logged();
        // Parameters changed together may still be refused (a sliding coefficient above the adhesion one).
        if self.check("exitInitializationMode".into(), before, self.api.exit(self.i), false, false) {
            (self.mode, self.time) = (Mode::Stepping, self.start);
        } else {
            self.mode = Mode::Initialization;
        }
    }

    fn run(&mut self) {
        let name = c"random";
        self.i = self.api.instantiate(name);
        if self.i.is_null() {
            self.fail("instantiate returned NULL");
        }
        if self.extreme.is_some() || self.rng.random_bool(0.75) {
            self.initialise();
        }
        for _ in 0..CALLS {
            match self.rng.random_range(0..100) {
                0..=19 => self.set(),
                20..=31 => self.get(),
                32..=64 => self.do_step(),
                65..=77 => self.lifecycle(),
                78..=93 => self.states(),
                _ => self.misc(),
            }
        }
        // Some states freed, the others left to freeInstance.
        for s in std::mem::take(&mut self.states) {
            if self.rng.random_bool(0.5) {
                let mut ptr = s.ptr;
                let before = logged();
                let status = self.api.free_state(self.i, &mut ptr);
                self.check("freeFMUState (own, at the end)".into(), before, status, false, true);
            }
        }
        self.announce("freeInstance");
        self.api.free(self.i);
    }
}

/// Runs the sequences of one model and version on a worker thread, failing when one hangs.
fn harness(version: &'static str, model: &'static str, other: &'static str) {
    let info_of = |name: &str| -> &'static ModelInfo {
        match name {
            "AgvController" => &controller::INFO,
            "AgvPlant" => &plant::INFO,
            _ => &system::INFO,
        }
    };
    let load = |name: &'static str| -> Box<dyn Api + Send> {
        let token = info_of(name).token();
        if version == "2.0" {
            Box::new(Fmi2::load(name, &token))
        } else {
            Box::new(Fmi3::load(name, &token))
        }
    };
    let (api, other_api) = (load(model), load(other));
    let current = Arc::new(Mutex::new(String::from("loading")));
    let (progress, done) = mpsc::channel();
    let worker_current = current.clone();
    let worker = std::thread::spawn(move || {
        let info = info_of(model);
        let time_vr = (version == "3.0").then_some(info.variables.len() as u32);
        // The other model's instance and state, initialised, for foreign pointers and bytes.
        let fi = other_api.instantiate(c"foreign");
        assert!(!fi.is_null());
        other_api.setup(fi, 0.0);
        assert_eq!(other_api.enter(fi, 0.0), 0);
        assert_eq!(other_api.exit(fi), 0);
        let mut fs = std::ptr::null_mut();
        assert_eq!(other_api.get_state(fi, &mut fs), 0);
        let (status, state_bytes) = other_api.serialize(fi, fs);
        assert_eq!(status, 0);
        let foreign = Foreign { instance: fi, state: fs, state_bytes };
        let (mut calls, mut steps) = (0, 0);
        for k in 0..SEQUENCES {
            let seed = (k << 8)
                ^ (version == "3.0") as u64
                ^ ((model == "AgvPlant") as u64) << 1
                ^ ((model == "AgvSystem") as u64) << 2;
            let mut sequence = Sequence {
                api: api.as_ref(),
                info,
                time_vr,
                rng: ChaCha8Rng::seed_from_u64(seed),
                seed,
                i: std::ptr::null_mut(),
                mode: Mode::Instantiated,
                time: 0.0,
                start: 0.0,
                pending_start: 0.0,
                states: Vec::new(),
                freed: Vec::new(),
                foreign: &foreign,
                trace: Vec::new(),
                current: worker_current.clone(),
                extreme: extreme(info, k),
            };
            sequence.run();
            calls += sequence.trace.len();
            steps += sequence.trace.iter().filter(|c| c.starts_with("doStep t") && c.ends_with("-> 0")).count();
            progress.send(k).unwrap();
        }
        other_api.free(fi);
        (calls, steps)
    });
    let mut finished = 0;
    while finished < SEQUENCES {
        match done.recv_timeout(SEQUENCE_LIMIT) {
            Ok(_) => finished += 1,
            Err(mpsc::RecvTimeoutError::Timeout) => {
                panic!("{model} FMI {version}: hangs in {}", current.lock().unwrap())
            }
            Err(mpsc::RecvTimeoutError::Disconnected) => break,
        }
    }
    match worker.join() {
        Ok((calls, steps)) => {
            println!("{model} FMI {version}: {SEQUENCES} sequences, {calls} checked calls, {steps} steps taken");
            // The mix must reach stepping often enough to exercise the models, not only the state machine.
            assert!(steps as u64 > SEQUENCES, "{model} FMI {version}: only {steps} steps taken");
        }
        Err(panic) => std::panic::resume_unwind(panic),
    }
}

/// A module of two tests per FMU, `fmi2` and `fmi3` (`random_calls_to_the_plant::fmi3`), each run with the other
/// FMU the harness loads beside it in that version.
macro_rules! random_calls_to {
    ($($module:ident: $model:literal beside $fmi2_other:literal, $fmi3_other:literal;)*) => {$(
        mod $module {
            #[test]
            fn fmi2() {
                super::harness("2.0", $model, $fmi2_other);
            }
            #[test]
            fn fmi3() {
                super::harness("3.0", $model, $fmi3_other);
            }
        }
    )*};
}

random_calls_to! {
    random_calls_to_the_controller: "AgvController" beside "AgvPlant", "AgvPlant";
    random_calls_to_the_plant: "AgvPlant" beside "AgvController", "AgvController";
    random_calls_to_the_system: "AgvSystem" beside "AgvController", "AgvPlant";
}
