//! The FMI export layer: one thin, generic layer that owns the C ABI (FMI 2.0 and 3.0 Co-Simulation), the state
//! machine, logging, value-reference dispatch, FMU states and the model descriptions. It knows no model: a
//! model implements [`Model`] with a variable table (in its own crate), and a `cdylib` crate of one line,
//! [`export_fmu!`], makes it an FMU's shared library.
//!
//! The C ABI ([`abi`]) is this crate's only `unsafe` code.

pub mod abi;
pub mod capture;
pub mod description;
pub mod instance;
pub mod model;
pub mod naming;
pub mod numbering;
pub mod row;
pub mod variable;
pub mod wrapper;
pub mod xml;

pub use instance::{Instance, Status};
pub use model::{Model, ModelInfo};
