//! The seam between a model and FMI: what a model provides, and nothing of the C ABI.

use crate::variable::{Values, Variable};

/// Static facts about a model, for the model description and the checks of the FMI layer.
#[derive(Debug)]
pub struct ModelInfo {
    /// Model name and modelIdentifier (the shared library's name).
    pub name: &'static str,
    /// One-line description.
    pub description: &'static str,
    /// The variable table; a variable's value reference is its index.
    pub variables: &'static [Variable],
    /// Default experiment: start, stop, step size (s).
    pub default_experiment: fn() -> (f64, f64, f64),
    /// Lines of documentation for the documentation page (HTML-escaped text, one paragraph each).
    pub documentation: &'static [&'static str],
}

impl ModelInfo {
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
        for v in self.variables {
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

/// A model the FMI layer can export. Implementations know nothing of FMI: they read parameters and inputs from
/// [`Values`], write their outputs there, step in time and save their state.
pub trait Model: Sized {
    /// The model's static facts.
    fn info() -> &'static ModelInfo;

    /// Builds the model from its parameters (at the end of initialisation). Refuses invalid parameters with a
    /// message that names the variable.
    fn build(values: &Values) -> Result<Self, String>;

    /// Writes the outputs at `time` (s), from the inputs in `values` (direct feedthrough where the table says so).
    fn update_outputs(&mut self, time: f64, values: &mut Values);

    /// Advances from `time` over `step` (s), the inputs in `values` held.
    fn do_step(&mut self, time: f64, step: f64, values: &Values) -> Result<(), String>;

    /// The model's changing state as bytes.
    fn save(&self) -> Vec<u8>;

    /// Restores a state from [`Model::save`] of a model built with the same parameters.
    fn load(&mut self, bytes: &[u8]) -> Result<(), String>;
}
