//! One FMU instance behind one interface for FMI 2 and FMI 3 Co-Simulation, with its variables found by name.

use crate::error::FmuError;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation as _, Common as _};
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::{CoSimulation as _, Common as _, Fmi3Model as _, GetSet as _};
use fmi::traits::FmiImport as _;
use std::collections::HashMap;
use std::path::Path;

/// The type of an FMU variable as the engine uses it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Real (FMI 2) or Float64 (FMI 3).
    Real,
    /// Integer (FMI 2) or Int32 (FMI 3).
    Integer,
    /// Boolean.
    Boolean,
}

/// A loaded FMU: unpacked once, instantiated per case.
pub enum Import {
    /// FMI 2.0.
    V2(Fmi2Import),
    /// FMI 3.0.
    V3(Fmi3Import),
}

/// Unpacks an FMU into a temporary folder; returns it with the model description's text.
fn unpack(path: &Path) -> Result<(tempfile::TempDir, String), FmuError> {
    let what = |e: Box<dyn std::error::Error + Send + Sync>| FmuError::File { path: path.to_path_buf(), source: e };
    let file = std::fs::File::open(path).map_err(|e| what(e.into()))?;
    let mut archive = zip::ZipArchive::new(file).map_err(|e| what(e.into()))?;
    let dir = tempfile::Builder::new().prefix("agv-fmu-engine").tempdir().map_err(|e| what(e.into()))?;
    archive.extract(dir.path()).map_err(|e| what(e.into()))?;
    let xml = std::fs::read_to_string(dir.path().join("modelDescription.xml")).map_err(|e| what(e.into()))?;
    Ok((dir, xml))
}

/// fmi-schema 0.8 reads the FMI 3 `BaseUnit` exponents of ampere and kelvin as `a` and `k`, where the standard
/// (fmi3Unit.xsd) spells them `A` and `K`: the copy it parses is spelt its way (the FMU is not changed).
fn fmi_schema_spelling(xml: &str) -> String {
    let mut out = String::with_capacity(xml.len());
    let mut rest = xml;
    while let Some(start) = rest.find("<BaseUnit ") {
        let end = start + rest[start..].find('>').map_or(rest.len() - start, |e| e + 1);
        out.push_str(&rest[..start]);
        out.push_str(&rest[start..end].replace(" A=\"", " a=\"").replace(" K=\"", " k=\""));
        rest = &rest[end..];
    }
    out.push_str(rest);
    out
}

/// A variable's value reference and kind, by name.
pub type Variables = HashMap<String, (u32, Kind)>;

impl Import {
    /// Unpacks the FMU at `path` (FMI 2 or 3, as its model description says).
    pub fn load(path: &Path, version: u8) -> Result<Import, FmuError> {
        let what = |e: fmi::Error| FmuError::File { path: path.to_path_buf(), source: e.into() };
        match version {
            2 => Ok(Import::V2(fmi::import::from_path(path).map_err(what)?)),
            3 => {
                let (dir, xml) = unpack(path)?;
                Ok(Import::V3(Fmi3Import::new(dir, &fmi_schema_spelling(&xml)).map_err(what)?))
            }
            other => Err(FmuError::Version { what: "FMI version", version: other }),
        }
    }

    /// Its Real, Integer and Boolean variables by name.
    pub fn variables(&self) -> Variables {
        match self {
            Import::V2(import) => {
                use fmi::schema::fmi2::ScalarVariableElement as E;
                import
                    .model_description()
                    .get_model_variables()
                    .filter_map(|v| {
                        let kind = match v.elem {
                            E::Real(_) => Kind::Real,
                            E::Integer(_) => Kind::Integer,
                            E::Boolean(_) => Kind::Boolean,
                            _ => return None,
                        };
                        Some((v.name.clone(), (v.value_reference, kind)))
                    })
                    .collect()
            }
            Import::V3(import) => {
                use fmi::schema::fmi3::VariableType as T;
                import
                    .model_description()
                    .model_variables
                    .iter_abstract()
                    .filter_map(|v| {
                        let kind = match v.data_type() {
                            T::FmiFloat64 => Kind::Real,
                            T::FmiInt32 => Kind::Integer,
                            T::FmiBoolean => Kind::Boolean,
                            _ => return None,
                        };
                        Some((v.name().to_string(), (v.value_reference(), kind)))
                    })
                    .collect()
            }
        }
    }

    /// A new Co-Simulation instance.
    pub fn instantiate(&self, name: &str) -> Result<Slave, FmuError> {
        match self {
            Import::V2(import) => import
                .instantiate_cs(name, false, true)
                .map(Slave::V2)
                .map_err(|source| FmuError::Instantiate { name: name.to_string(), source }),
            Import::V3(import) => import
                .instantiate_cs(name, false, true, false, false, &[])
                .map(Slave::V3)
                .map_err(|source| FmuError::Instantiate { name: name.to_string(), source }),
        }
    }
}

/// One instance.
#[allow(clippy::large_enum_variant)] // one per case, never in a collection
pub enum Slave {
    /// FMI 2.0.
    V2(fmi::fmi2::instance::InstanceCS),
    /// FMI 3.0.
    V3(fmi::fmi3::instance::InstanceCS),
}

/// An FMI call's failure as text.
fn failed(call: &str, e: impl std::fmt::Debug) -> FmuError {
    FmuError::Call { call: call.to_string(), status: format!("{e:?}") }
}

impl Slave {
    /// Sets Reals.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), FmuError> {
        match self {
            Slave::V2(i) => i.set_real(vrs, values).map(|_| ()).map_err(|e| failed("setReal", e)),
            Slave::V3(i) => i.set_float64(vrs, values).map(|_| ()).map_err(|e| failed("setFloat64", e)),
        }
    }

    /// Sets Integers.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), FmuError> {
        match self {
            Slave::V2(i) => i.set_integer(vrs, values).map(|_| ()).map_err(|e| failed("setInteger", e)),
            Slave::V3(i) => i.set_int32(vrs, values).map(|_| ()).map_err(|e| failed("setInt32", e)),
        }
    }

    /// Sets Booleans.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), FmuError> {
        match self {
            Slave::V2(i) => {
                let ints: Vec<i32> = values.iter().map(|&b| b as i32).collect();
                i.set_boolean(vrs, &ints).map(|_| ()).map_err(|e| failed("setBoolean", e))
            }
            Slave::V3(i) => i.set_boolean(vrs, values).map(|_| ()).map_err(|e| failed("setBoolean", e)),
        }
    }

    /// Gets Reals.
    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), FmuError> {
        match self {
            Slave::V2(i) => i.get_real(vrs, values).map(|_| ()).map_err(|e| failed("getReal", e)),
            Slave::V3(i) => i.get_float64(vrs, values).map(|_| ()).map_err(|e| failed("getFloat64", e)),
        }
    }

    /// Gets Integers.
    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), FmuError> {
        match self {
            Slave::V2(i) => i.get_integer(vrs, values).map(|_| ()).map_err(|e| failed("getInteger", e)),
            Slave::V3(i) => i.get_int32(vrs, values).map(|_| ()).map_err(|e| failed("getInt32", e)),
        }
    }

    /// Gets Booleans.
    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<(), FmuError> {
        match self {
            Slave::V2(i) => {
                let mut ints = vec![0; values.len()];
                i.get_boolean(vrs, &mut ints).map_err(|e| failed("getBoolean", e))?;
                for (b, v) in values.iter_mut().zip(ints) {
                    *b = v != 0;
                }
                Ok(())
            }
            Slave::V3(i) => i.get_boolean(vrs, values).map(|_| ()).map_err(|e| failed("getBoolean", e)),
        }
    }

    /// Initialises at `start` (s): the parameters are set before this.
    pub fn initialize(&mut self, start: f64) -> Result<(), FmuError> {
        match self {
            Slave::V2(i) => {
                i.setup_experiment(None, start, None).map_err(|e| failed("setupExperiment", e))?;
                i.enter_initialization_mode().map_err(|e| failed("enterInitializationMode", e))?;
                i.exit_initialization_mode().map(|_| ()).map_err(|e| failed("exitInitializationMode", e))
            }
            Slave::V3(i) => {
                i.enter_initialization_mode(None, start, None).map_err(|e| failed("enterInitializationMode", e))?;
                i.exit_initialization_mode().map(|_| ()).map_err(|e| failed("exitInitializationMode", e))
            }
        }
    }

    /// doStep from `t` over `h` (s).
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), FmuError> {
        match self {
            Slave::V2(i) => i.do_step(t, h, true).map(|_| ()).map_err(|e| failed(&format!("doStep at t = {t}"), e)),
            Slave::V3(i) => {
                let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
                i.do_step(t, h, true, &mut event, &mut terminate, &mut early, &mut last)
                    .map(|_| ())
                    .map_err(|e| failed(&format!("doStep at t = {t}"), e))
            }
        }
    }
}
