//! Which engine runs a matrix's cases: native (in process, the default) or fmu (through the FMUs, with the
//! cargo feature `fmu-engine`).

use crate::{run, Run, Scenario};
use agv_controller::ParamError;
use std::path::PathBuf;

/// The engine asked for on the command line.
#[derive(Clone, Debug, Default, PartialEq)]
pub enum EngineChoice {
    /// The native closed loop.
    #[default]
    Native,
    /// A controller FMU and the plant FMU.
    Fmu {
        /// Folder of this project's FMUs (`cargo xtask fmu` writes `target/fmu`).
        fmu_dir: PathBuf,
        /// 2 or 3.
        fmi_version: u8,
        /// Another controller FMU with our controller's interface, instead of AgvController.
        controller_fmu: Option<PathBuf>,
    },
}

/// A loaded engine.
pub enum Engine {
    /// The native closed loop.
    Native,
    /// The FMUs, loaded.
    #[cfg(feature = "fmu-engine")]
    Fmu(Box<crate::fmu_engine::FmuEngine>),
}

impl Engine {
    /// Loads `choice`; `controller_parameters` is the spec's `[controller_fmu]`.
    pub fn load(choice: &EngineChoice, controller_parameters: &toml::Table) -> Result<Engine, String> {
        match choice {
            EngineChoice::Native if !controller_parameters.is_empty() => Err("[controller_fmu] is for --engine fmu with --controller-fmu".into()),
            EngineChoice::Native => Ok(Engine::Native),
            #[cfg(feature = "fmu-engine")]
            EngineChoice::Fmu { fmu_dir, fmi_version, controller_fmu } => {
                let options = crate::fmu_engine::FmuEngineOptions { fmu_dir: fmu_dir.clone(), fmi_version: *fmi_version, controller_fmu: controller_fmu.clone(), controller_parameters: controller_parameters.clone() };
                Ok(Engine::Fmu(Box::new(crate::fmu_engine::FmuEngine::new(&options)?)))
            }
            #[cfg(not(feature = "fmu-engine"))]
            EngineChoice::Fmu { .. } => Err("this agv was built without the fmu engine: build it with `--features fmu-engine` (its FMI bindings need libclang)".into()),
        }
    }

    /// What case hashes carry of the engine ("" for native, so that native hashes stay as they are).
    pub fn tag(&self) -> &str {
        match self {
            Engine::Native => "",
            #[cfg(feature = "fmu-engine")]
            Engine::Fmu(engine) => engine.tag(),
        }
    }

    /// Runs one scenario.
    pub fn run(&self, scenario: &Scenario) -> Result<Run, ParamError> {
        match self {
            Engine::Native => run(scenario),
            #[cfg(feature = "fmu-engine")]
            Engine::Fmu(engine) => engine.run(scenario),
        }
    }
}
