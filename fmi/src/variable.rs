//! What a variable is (type, causality, variability, unit) as the model description states it, and the store of
//! the variables' current values.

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

impl VarType {
    /// The FMI 2 element name, which SSP connectors use too.
    pub fn fmi2_name(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
        }
    }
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

impl Causality {
    /// The name FMI 2 and 3 write (and an SSP connector's `kind`).
    pub fn name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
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

/// One variable as the model description and the documentation show it; made from a model's
/// [`crate::row::Row`]s. Its value reference is its index in the table.
#[derive(Clone, Debug)]
pub struct Variable {
    /// Name, as users connect it.
    pub name: &'static str,
    /// Type.
    pub ty: VarType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// Start value of parameters and inputs (Integer and Boolean stored as f64: 0/1 for Boolean); 0 for outputs.
    pub start: f64,
    /// SI unit of a Real (a key of [`UNITS`]), or "" for none.
    pub unit: &'static str,
    /// Value references of the inputs an output depends on directly (ModelStructure), for outputs.
    pub depends_on: Vec<u32>,
    /// Description, citing the paper's equations where they apply.
    pub description: &'static str,
}

/// SI units used by the tables: name and exponents (kg, m, s, A, K, mol, cd, rad) and the display name.
pub const UNITS: &[(&str, [i32; 8])] = &[
    ("m", [0, 1, 0, 0, 0, 0, 0, 0]),
    ("s", [0, 0, 1, 0, 0, 0, 0, 0]),
    ("rad", [0, 0, 0, 0, 0, 0, 0, 1]),
    ("m/s", [0, 1, -1, 0, 0, 0, 0, 0]),
    ("m/s2", [0, 1, -2, 0, 0, 0, 0, 0]),
    ("m/s3", [0, 1, -3, 0, 0, 0, 0, 0]),
    ("rad/s", [0, 0, -1, 0, 0, 0, 0, 1]),
    ("rad/s2", [0, 0, -2, 0, 0, 0, 0, 1]),
    ("1/s", [0, 0, -1, 0, 0, 0, 0, 0]),
    ("1/m", [0, -1, 0, 0, 0, 0, 0, 0]),
    ("1/rad", [0, 0, 0, 0, 0, 0, 0, -1]),
    ("1/m2", [0, -2, 0, 0, 0, 0, 0, 0]),
    ("m2", [0, 2, 0, 0, 0, 0, 0, 0]),
    ("m.rad", [0, 1, 0, 0, 0, 0, 0, 1]),
    ("rad2", [0, 0, 0, 0, 0, 0, 0, 2]),
    ("rad2/s2", [0, 0, -2, 0, 0, 0, 0, 2]),
    ("Hz", [0, 0, -1, 0, 0, 0, 0, 0]),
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

impl Value {
    /// The number of a Real; NaN for another type (the layer checks types before it stores a value).
    pub fn real(self) -> f64 {
        match self {
            Value::Real(v) => v,
            _ => f64::NAN,
        }
    }

    /// The number of an Integer; 0 for another type.
    pub fn integer(self) -> i32 {
        match self {
            Value::Integer(v) => v,
            _ => 0,
        }
    }

    /// The truth of a Boolean; false for another type.
    pub fn boolean(self) -> bool {
        matches!(self, Value::Boolean(true))
    }

    /// The FMI type of this value.
    pub fn ty(self) -> VarType {
        match self {
            Value::Real(_) => VarType::Real,
            Value::Integer(_) => VarType::Integer,
            Value::Boolean(_) => VarType::Boolean,
        }
    }

    /// The value of type `ty` that `number` stands for (start values are kept as f64).
    pub fn of_type(ty: VarType, number: f64) -> Value {
        match ty {
            VarType::Real => Value::Real(number),
            VarType::Integer => Value::Integer(number as i32),
            VarType::Boolean => Value::Boolean(number != 0.0),
        }
    }

    /// This value as the f64 that start values are kept in.
    pub fn as_number(self) -> f64 {
        match self {
            Value::Real(v) => v,
            Value::Integer(v) => v as f64,
            Value::Boolean(b) => b as u8 as f64,
        }
    }
}

/// The current value of every variable, indexed by value reference.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Values(Vec<Value>);

impl Values {
    /// Start values of a table (outputs start at 0 / false).
    pub fn start(table: &[Variable]) -> Self {
        Values(table.iter().map(|v| Value::of_type(v.ty, v.start)).collect())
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
