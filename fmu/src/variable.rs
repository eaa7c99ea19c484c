//! The variable table of a model, from which the model description, the get/set dispatch and the documentation
//! page are all made, and the store of the variables' current values.

use serde::{Deserialize, Serialize};

/// The FMI type of a variable (FMI 2 name; FMI 3: Float64, Int32, Boolean).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarType {
    /// 64-bit float.
    Real,
    /// 32-bit signed integer.
    Integer,
    /// Boolean.
    Boolean,
}

/// What a variable is for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    /// Set by the user before initialisation; fixed afterwards.
    Parameter,
    /// Set by the master at communication points.
    Input,
    /// Read by the master.
    Output,
}

/// When a variable may change.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Fixed after initialisation.
    Fixed,
    /// Changes only at discrete instants (sample times, communication points).
    Discrete,
    /// Changes continuously in time.
    Continuous,
}

/// One row of the table. Its value reference is its index in the table.
#[derive(Clone, Copy, Debug)]
pub struct Variable {
    /// Name, as users connect it.
    pub name: &'static str,
    /// Type.
    pub ty: VarType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// Start value of parameters and inputs (Integer and Boolean stored as f64: 0/1 for Boolean).
    pub start: f64,
    /// SI unit of a Real (a key of [`UNITS`]), or "" for none.
    pub unit: &'static str,
    /// Value references of the inputs an output depends on directly (ModelStructure), for outputs.
    pub depends_on: &'static [u32],
    /// Description, citing the paper's equations where they apply.
    pub description: &'static str,
}

impl Variable {
    /// A Real parameter with its start value and unit.
    pub const fn parameter(name: &'static str, start: f64, unit: &'static str, description: &'static str) -> Self {
        Variable { name, ty: VarType::Real, causality: Causality::Parameter, variability: Variability::Fixed, start, unit, depends_on: &[], description }
    }

    /// An Integer parameter.
    pub const fn integer_parameter(name: &'static str, start: i32, description: &'static str) -> Self {
        Variable { name, ty: VarType::Integer, causality: Causality::Parameter, variability: Variability::Fixed, start: start as f64, unit: "", depends_on: &[], description }
    }

    /// An input.
    pub const fn input(name: &'static str, ty: VarType, start: f64, unit: &'static str, description: &'static str) -> Self {
        let variability = match ty {
            VarType::Real => Variability::Continuous,
            _ => Variability::Discrete,
        };
        Variable { name, ty, causality: Causality::Input, variability, start, unit, depends_on: &[], description }
    }

    /// An output, discrete (held between sample instants) or continuous.
    pub const fn output(name: &'static str, ty: VarType, variability: Variability, unit: &'static str, depends_on: &'static [u32], description: &'static str) -> Self {
        Variable { name, ty, causality: Causality::Output, variability, start: 0.0, unit, depends_on, description }
    }
}

/// SI units used by the tables: name and exponents (kg, m, s, A, K, mol, cd, rad) and the display name.
pub const UNITS: &[(&str, [i32; 8])] = &[
    ("m", [0, 1, 0, 0, 0, 0, 0, 0]),
    ("s", [0, 0, 1, 0, 0, 0, 0, 0]),
    ("rad", [0, 0, 0, 0, 0, 0, 0, 1]),
    ("m/s", [0, 1, -1, 0, 0, 0, 0, 0]),
    ("m/s2", [0, 1, -2, 0, 0, 0, 0, 0]),
    ("rad/s", [0, 0, -1, 0, 0, 0, 0, 1]),
    ("1/s", [0, 0, -1, 0, 0, 0, 0, 0]),
    ("1/m", [0, -1, 0, 0, 0, 0, 0, 0]),
    ("1/m2", [0, -2, 0, 0, 0, 0, 0, 0]),
    ("m2", [0, 2, 0, 0, 0, 0, 0, 0]),
    ("kg", [1, 0, 0, 0, 0, 0, 0, 0]),
    ("kg.m2", [1, 2, 0, 0, 0, 0, 0, 0]),
    ("N", [1, 1, -2, 0, 0, 0, 0, 0]),
    ("N.m", [1, 2, -2, 0, 0, 0, 0, 0]),
    ("V", [1, 2, -3, -1, 0, 0, 0, 0]),
    ("A", [0, 0, 0, 1, 0, 0, 0, 0]),
    ("Ohm", [1, 2, -3, -2, 0, 0, 0, 0]),
    ("H", [1, 2, -2, -2, 0, 0, 0, 0]),
    ("V.s/rad", [1, 2, -2, -1, 0, 0, 0, -1]),
    ("N.m/A", [1, 2, -2, -1, 0, 0, 0, 0]),
    ("N.m.s/rad", [1, 2, -1, 0, 0, 0, 0, -1]),
    ("V/(rad/s)", [1, 2, -2, -1, 0, 0, 0, -1]),
];

/// One value of the store.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Value {
    /// A Real.
    Real(f64),
    /// An Integer.
    Integer(i32),
    /// A Boolean.
    Boolean(bool),
}

/// The current value of every variable, indexed by value reference.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Values(Vec<Value>);

impl Values {
    /// Start values of a table (outputs start at 0 / false).
    pub fn start(table: &[Variable]) -> Self {
        Values(
            table
                .iter()
                .map(|v| match v.ty {
                    VarType::Real => Value::Real(v.start),
                    VarType::Integer => Value::Integer(v.start as i32),
                    VarType::Boolean => Value::Boolean(v.start != 0.0),
                })
                .collect(),
        )
    }

    /// The Real at `vr`. Panics on a wrong type: the models' own value references are checked by tests.
    pub fn real(&self, vr: u32) -> f64 {
        match self.0[vr as usize] {
            Value::Real(v) => v,
            other => panic!("value reference {vr} is {other:?}, not Real"),
        }
    }

    /// The Integer at `vr`.
    pub fn integer(&self, vr: u32) -> i32 {
        match self.0[vr as usize] {
            Value::Integer(v) => v,
            other => panic!("value reference {vr} is {other:?}, not Integer"),
        }
    }

    /// The Boolean at `vr`.
    pub fn boolean(&self, vr: u32) -> bool {
        match self.0[vr as usize] {
            Value::Boolean(v) => v,
            other => panic!("value reference {vr} is {other:?}, not Boolean"),
        }
    }

    /// Stores `value` at `vr` (the caller has checked the type).
    pub fn set(&mut self, vr: u32, value: Value) {
        self.0[vr as usize] = value;
    }

    /// Number of values.
    pub fn len(&self) -> usize {
        self.0.len()
    }

    /// True when there are no values.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    /// The value at `vr`, if there is one.
    pub fn get(&self, vr: u32) -> Option<Value> {
        self.0.get(vr as usize).copied()
    }
}
