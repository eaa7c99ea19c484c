//! A row of a model's variable table: what the FMI layer publishes of one variable and how its value moves to
//! and from the model. A model has one table of rows; the model description, the documentation, the book's
//! reference page and get/set dispatch are all made from it, so a variable's order, name, start value and
//! field are written once.

use crate::variable::{Causality, Value, VarType, Variability};

/// Reads a value from a `T`. A reference to a function object rather than a function pointer, so that a table
/// can be made from other tables' rows (the AgvSystem model's are its parts' rows, under a prefix).
pub type Get<T> = &'static (dyn Fn(&T) -> Value + Sync);
/// Writes a value into a `T`.
pub type Put<T> = &'static (dyn Fn(&mut T, Value) + Sync);
/// Writes a value into a `T`, refusing one the field cannot hold.
pub type TryPut<T> = &'static (dyn Fn(&mut T, Value) -> Result<(), FieldError> + Sync);

/// An Integer value that a parameter's field cannot hold: a negative count, an option code outside its set.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[error("must be {allowed}, got {got}")]
pub struct FieldError {
    /// What the field holds, as the message says it (`"> 0"`, `"0, 1 or 2"`).
    pub allowed: &'static str,
    /// The value refused.
    pub got: i32,
}

/// How a row's value reaches the model: through a field of its parameters `P`, its inputs `I` or its outputs `O`.
pub enum Binding<P: 'static, I: 'static, O: 'static> {
    /// A parameter, fixed after initialisation.
    Parameter {
        /// The field's dotted name in `P`, as the scenario file and the model's own messages name it
        /// (`tire.mu_adhesion`, `eta[0]`).
        key: &'static str,
        /// Reads the field; `P::default()` gives the variable's start value.
        get: Get<P>,
        /// Writes the field. Refuses only a value the field cannot hold (a negative count); the model checks
        /// ranges when it is built.
        set: TryPut<P>,
    },
    /// An input, set at communication points.
    Input {
        /// Reads the field; `I::default()` gives the start value.
        get: Get<I>,
        /// Writes the field.
        set: Put<I>,
    },
    /// An output.
    Output {
        /// Reads the output from what the model computed.
        get: Get<O>,
        /// Writes the output's field, for an importer that rebuilds the model's outputs from the FMU's
        /// (`agv matrix --engine fmu`); `None` when the output is not one field.
        set: Option<Put<O>>,
        /// Names of the inputs it depends on directly (feedthrough); empty when none.
        depends_on: &'static [&'static str],
    },
}

// By hand: a derive would ask `P`, `I` and `O` to be `Copy` too, and the bindings hold only references.
impl<P: 'static, I: 'static, O: 'static> Clone for Binding<P, I, O> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<P: 'static, I: 'static, O: 'static> Copy for Binding<P, I, O> {}

impl<P: 'static, I: 'static, O: 'static> Clone for Row<P, I, O> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<P: 'static, I: 'static, O: 'static> Copy for Row<P, I, O> {}

/// One variable: its public facts and its [`Binding`].
pub struct Row<P: 'static, I: 'static, O: 'static> {
    /// Name, as users connect it.
    pub name: &'static str,
    /// Type.
    pub ty: VarType,
    /// Variability.
    pub variability: Variability,
    /// SI unit of a Real (a key of [`crate::variable::UNITS`]), or "".
    pub unit: &'static str,
    /// Description, citing the paper's equations where they apply.
    pub description: &'static str,
    /// How the value reaches the model.
    pub binding: Binding<P, I, O>,
}

impl<P: 'static, I: 'static, O: 'static> Row<P, I, O> {
    /// A parameter row.
    pub const fn parameter(
        name: &'static str,
        ty: VarType,
        unit: &'static str,
        description: &'static str,
        key: &'static str,
        get: Get<P>,
        set: TryPut<P>,
    ) -> Self {
        Row {
            name,
            ty,
            variability: Variability::Fixed,
            unit,
            description,
            binding: Binding::Parameter { key, get, set },
        }
    }

    /// An input row: a Real changes continuously, an Integer or Boolean at communication points.
    pub const fn input(
        name: &'static str,
        ty: VarType,
        unit: &'static str,
        description: &'static str,
        get: Get<I>,
        set: Put<I>,
    ) -> Self {
        let variability = match ty {
            VarType::Real => Variability::Continuous,
            _ => Variability::Discrete,
        };
        Row { name, ty, variability, unit, description, binding: Binding::Input { get, set } }
    }

    /// An output row.
    #[allow(clippy::too_many_arguments)]
    pub const fn output(
        name: &'static str,
        ty: VarType,
        variability: Variability,
        unit: &'static str,
        depends_on: &'static [&'static str],
        description: &'static str,
        get: Get<O>,
        set: Option<Put<O>>,
    ) -> Self {
        Row { name, ty, variability, unit, description, binding: Binding::Output { get, set, depends_on } }
    }

    /// The causality the binding gives.
    pub fn causality(&self) -> Causality {
        match self.binding {
            Binding::Parameter { .. } => Causality::Parameter,
            Binding::Input { .. } => Causality::Input,
            Binding::Output { .. } => Causality::Output,
        }
    }

    /// The parameter key, for parameter rows.
    pub fn key(&self) -> Option<&'static str> {
        match self.binding {
            Binding::Parameter { key, .. } => Some(key),
            _ => None,
        }
    }
}

/// A Real parameter row of the field at a dotted path: it reads as `$read` (`|p|`, the parameters) and a value
/// `|x|` set makes the field `$write`. [`real_parameter!`] and [`optional_parameter!`] are the two kinds the
/// models have.
#[macro_export]
macro_rules! real_field_parameter {
    (
        $name:literal,
        $head:ident $(. $tail:ident)*,
        $unit:literal,
        |$p:ident| $read:expr,
        |$x:ident| $write:expr,
        $description:literal
    ) => {
        $crate::row::Row::parameter(
            $name,
            $crate::variable::VarType::Real,
            $unit,
            $description,
            concat!(stringify!($head) $(, ".", stringify!($tail))*),
            &|$p| $crate::variable::Value::Real($read),
            &|p, v| {
                let $x = v.real();
                p.$head $(.$tail)* = $write;
                Ok(())
            },
        )
    };
}

/// A Real parameter row bound to the field at a dotted path of the parameters: `real_parameter!("comX",
/// body.com_x, "m", "...")`. The key is the path as written.
#[macro_export]
macro_rules! real_parameter {
    ($name:literal, $head:ident $(. $tail:ident)*, $unit:literal, $description:literal) => {
        $crate::real_field_parameter!($name, $head $(. $tail)*, $unit, |p| p.$head $(.$tail)*, |x| x, $description)
    };
}

/// A Real parameter row of an `Option<f64>` field (at a dotted path), `None` until set: it reads as `$read` (a
/// closure of the parameters: the field's value or what stands in for it unset) and a value set makes it `Some`:
/// `optional_parameter!("gyroOutputRate", gyro_output_rate, "Hz", |p| p.gyro_output_rate.unwrap_or(1000.0), "...")`.
#[macro_export]
macro_rules! optional_parameter {
    ($name:literal, $head:ident $(. $tail:ident)*, $unit:literal, |$p:ident| $read:expr, $doc:literal $(,)?) => {
        $crate::real_field_parameter!($name, $head $(. $tail)*, $unit, |$p| $read, |x| Some(x), $doc)
    };
}

/// An Integer parameter row of a field held in another type: it reads as `$read` of the field (`|f|`, a
/// reference to it) and takes a value `$parse` turns into the field (`|i|`, the Integer given), `None` refused
/// with `must be $allowed`. [`option_parameter!`] and [`count_parameter!`] are the two kinds the models have.
#[macro_export]
macro_rules! integer_parameter {
    (
        $name:literal,
        $head:ident $(. $tail:ident)*,
        |$f:ident| $read:expr,
        |$i:ident| $parse:expr,
        $allowed:literal,
        $description:literal
    ) => {
        $crate::row::Row::parameter(
            $name,
            $crate::variable::VarType::Integer,
            "",
            $description,
            concat!(stringify!($head) $(, ".", stringify!($tail))*),
            &|p| {
                let $f = &p.$head $(.$tail)*;
                $crate::variable::Value::Integer($read)
            },
            &|p, v| {
                let $i = v.integer();
                p.$head $(.$tail)* = ($parse).ok_or($crate::row::FieldError { allowed: $allowed, got: $i })?;
                Ok(())
            },
        )
    };
}

/// An Integer parameter row of an option that the model codes as a number (`code()` and `from_code()` of
/// `$option`): `option_parameter!("tireModel", tire.model, TireModel, "0 or 1", "...")`. A code outside the
/// set is refused with `must be $allowed`.
#[macro_export]
macro_rules! option_parameter {
    ($name:literal, $head:ident $(. $tail:ident)*, $option:ty, $allowed:literal, $description:literal) => {
        $crate::integer_parameter!($name, $head $(. $tail)*, |f| f.code(), |i| <$option>::from_code(i), $allowed,
            $description)
    };
}

/// An Integer parameter row of a count held in an unsigned field (`$int`: `u32`, `u64`):
/// `count_parameter!("gyroSeed", gyro.seed, u64, ">= 0", "...")`. A negative value is refused with
/// `must be $allowed`.
#[macro_export]
macro_rules! count_parameter {
    ($name:literal, $head:ident $(. $tail:ident)*, $int:ty, $allowed:literal, $description:literal) => {
        $crate::integer_parameter!($name, $head $(. $tail)*, |f| *f as i32, |i| <$int>::try_from(i).ok(), $allowed,
            $description)
    };
}

/// A Real output row read from the field at a dotted path of the outputs.
#[macro_export]
macro_rules! real_output {
    (
        $name:literal,
        $variability:ident,
        $unit:literal,
        $depends_on:expr,
        $head:ident $(. $tail:ident)*,
        $description:literal
    ) => {
        $crate::row::Row::output(
            $name,
            $crate::variable::VarType::Real,
            $crate::variable::Variability::$variability,
            $unit,
            $depends_on,
            $description,
            &|o| $crate::variable::Value::Real(o.$head $(.$tail)*),
            Some(&|o, v| o.$head $(.$tail)* = v.real()),
        )
    };
}
