//! The seam between a model and FMI: what a model provides, and nothing of the C ABI.

use crate::row::{Binding, Row};
use crate::variable::Variable;
use agv_core::param::ParamError;

/// Static facts about a model, for the model description and the checks of the FMI layer.
#[derive(Debug)]
pub struct ModelInfo {
    /// Model name and modelIdentifier (the shared library's name).
    pub name: &'static str,
    /// One-line description.
    pub description: &'static str,
    /// The variable table, made from the model's rows; a variable's value reference is its index.
    pub variables: Vec<Variable>,
    /// Default experiment: start, stop, step size (s).
    pub default_experiment: fn() -> (f64, f64, f64),
    /// Lines of documentation for the documentation page (HTML-escaped text, one paragraph each).
    pub documentation: &'static [&'static str],
}

impl ModelInfo {
    /// The facts of model `M`: its variables come from [`Model::rows`], start values from the defaults of its
    /// parameters and inputs.
    pub fn new<M: Model>(
        description: &'static str,
        default_experiment: fn() -> (f64, f64, f64),
        documentation: &'static [&'static str],
    ) -> Self {
        let (name, rows) = (M::NAME, M::rows());
        let (params, inputs) = (M::Params::default(), M::Inputs::default());
        let vr_of = |input: &str| {
            rows.iter()
                .position(|r| r.name == input)
                .unwrap_or_else(|| panic!("{name}: no variable {input} to depend on")) as u32
        };
        let variables = rows
            .iter()
            .map(|row| {
                let (start, depends_on) = match &row.binding {
                    Binding::Parameter { get, .. } => (get(&params).as_number(), Vec::new()),
                    Binding::Input { get, .. } => (get(&inputs).as_number(), Vec::new()),
                    Binding::Output { depends_on, .. } => (0.0, depends_on.iter().map(|d| vr_of(d)).collect()),
                };
                Variable {
                    name: row.name,
                    ty: row.ty,
                    causality: row.causality(),
                    variability: row.variability,
                    start,
                    unit: row.unit,
                    depends_on,
                    description: row.description,
                }
            })
            .collect();
        ModelInfo { name, description, variables, default_experiment, documentation }
    }

    /// The instantiation token (FMI 3) and GUID (FMI 2): a hash of the interface, so that a changed table
    /// changes the token and an old model description no longer loads the new binary.
    pub fn token(&self) -> String {
        let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
        let mut feed = |bytes: &[u8]| {
            for b in bytes {
                hash ^= *b as u64;
                hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
            }
        };
        feed(self.name.as_bytes());
        for v in &self.variables {
            feed(v.name.as_bytes());
            feed(&[v.ty as u8, v.causality as u8, v.variability as u8]);
            feed(&v.start.to_le_bytes());
            feed(v.unit.as_bytes());
        }
        let h2 = hash.rotate_left(29).wrapping_mul(0x9E37_79B9_7F4A_7C15);
        format!(
            "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
            (hash >> 32) as u32,
            (hash >> 16) as u16,
            hash as u16,
            (h2 >> 48) as u16,
            h2 & 0xffff_ffff_ffff
        )
    }

    /// Value reference of the variable called `name`.
    pub fn vr(&self, name: &str) -> Option<u32> {
        self.variables.iter().position(|v| v.name == name).map(|i| i as u32)
    }
}

/// A model the FMI layer can export. Implementations know nothing of FMI: they are built from their parameters,
/// step with their inputs held, compute their outputs and save their state; their table of [`Row`]s says how
/// each variable maps to a field.
pub trait Model: Sized {
    /// Model name and modelIdentifier (the shared library's name).
    const NAME: &'static str;
    /// The parameters; `Default` gives the start values.
    type Params: Default + 'static;
    /// The inputs; `Default` gives the start values.
    type Inputs: Default + 'static;
    /// What the model computes at a communication point.
    type Outputs: 'static;
    /// Why the model refuses a step or a saved state; its text goes to the importer's log.
    type Error: std::error::Error;

    /// The model's static facts.
    fn info() -> &'static ModelInfo;

    /// The variable table, in value-reference order.
    fn rows() -> &'static [Row<Self::Params, Self::Inputs, Self::Outputs>];

    /// Builds the model (at the end of initialisation) to start at `start_time` (s). Refuses invalid
    /// parameters, naming them by their keys.
    fn build(params: Self::Params, start_time: f64) -> Result<Self, ParamError>;

    /// Checks the built model against the experiment's stop time (s), when the importer gave one: a model that
    /// cannot do its job by then refuses, naming `stopTime`. Default: nothing to check.
    fn check_stop_time(&self, _start_time: f64, _stop_time: f64) -> Result<(), ParamError> {
        Ok(())
    }

    /// The outputs at `time` (s) for `inputs` (direct feedthrough where the table says so).
    fn outputs(&mut self, time: f64, inputs: &Self::Inputs) -> Self::Outputs;

    /// Advances from `time` over `step` (s), `inputs` held. Refuses a step it will not take before changing
    /// anything.
    fn do_step(&mut self, time: f64, step: f64, inputs: &Self::Inputs) -> Result<(), Self::Error>;

    /// What the last step did with its inputs that the importer should know, though the step succeeded (a
    /// reading the model could not use): told once, as a Warning of that step. Default: nothing.
    fn warning(&mut self) -> Option<String> {
        None
    }

    /// The model's changing state as bytes.
    fn save(&self) -> Vec<u8>;

    /// Restores a state from [`Model::save`] of a model built with the same parameters.
    fn load(&mut self, bytes: &[u8]) -> Result<(), Self::Error>;
}

/// A communication step that would take more of the model's own steps than one doStep does: refused rather
/// than left to run for minutes.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[error("it spans {count:.3e} {unit} of {name} {size} s, more than the {limit:e} one doStep takes")]
pub struct StepTooLong {
    /// The model's steps the communication step spans.
    pub count: f64,
    /// What the model's steps are (`"physics steps"`, `"samples"`).
    pub unit: &'static str,
    /// The parameter that sets their size, as the FMU names it (`physicsStep`).
    pub name: &'static str,
    /// Their size (s).
    pub size: f64,
    /// Most of them one doStep takes.
    pub limit: f64,
}

impl StepTooLong {
    /// Refuses a step of `step` (s) that spans more than `limit` of the model's `unit` of `size` (s), set by
    /// the parameter `name`.
    pub fn check(step: f64, size: f64, limit: f64, unit: &'static str, name: &'static str) -> Result<(), Self> {
        let count = step / size;
        if count > limit {
            return Err(StepTooLong { count, unit, name, size, limit });
        }
        Ok(())
    }
}
