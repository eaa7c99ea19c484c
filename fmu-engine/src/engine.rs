//! The fmu engine: the FMUs loaded once, instantiated and run per case.

use crate::error::FmuError;
use crate::parameters;
use crate::slave::{Import, Kind, Slave, Variables};
use crate::wrappers::{FmuController, FmuPlant};
use agv_controller::SampledController;
use agv_core::ParamError;
use agv_fmi::variable::Value;
use agv_matrix::Engine;
use agv_sim::{run_loop_watched, PlantKind, Run, Scenario, SimError, Watch};
use sha2::{Digest, Sha256};
use std::path::{Path, PathBuf};

/// Where the FMUs are and which FMI version to load.
#[derive(Clone, Debug)]
pub struct FmuEngineOptions {
    /// Folder of this project's FMUs, as `cargo xtask fmu` writes them (`2.0/`, `3.0/`).
    pub fmu_dir: PathBuf,
    /// 2 or 3.
    pub fmi_version: u8,
    /// A controller FMU to run instead of AgvController.
    pub controller_fmu: Option<PathBuf>,
    /// Parameters of that controller FMU by variable name (the spec's `[controller_fmu]`).
    pub controller_parameters: toml::Table,
}

/// The loaded FMUs.
pub struct FmuEngine {
    controller: Import,
    controller_variables: Variables,
    /// The controller FMU is not AgvController: the scenario's controller parameters are not set on it.
    foreign: bool,
    controller_parameters: Vec<(u32, Value)>,
    plant: Import,
    plant_variables: Variables,
    tag: String,
}

/// SHA-256 (hex) of a file.
fn file_hash(path: &Path) -> Result<String, FmuError> {
    let bytes = std::fs::read(path).map_err(|e| FmuError::File { path: path.to_path_buf(), source: e.into() })?;
    Ok(Sha256::digest(&bytes).iter().map(|b| format!("{b:02x}")).collect())
}

/// A `[controller_fmu]` value as the FMU variable's kind wants it.
fn fmu_value(name: &str, value: &toml::Value, kind: Kind) -> Result<Value, FmuError> {
    match (kind, value) {
        (Kind::Real, toml::Value::Float(f)) => Ok(Value::Real(*f)),
        (Kind::Real, toml::Value::Integer(i)) => Ok(Value::Real(*i as f64)),
        (Kind::Integer, toml::Value::Integer(i)) => i32::try_from(*i)
            .map(Value::Integer)
            .map_err(|_| FmuError::ControllerTable(format!("{name} = {i} does not fit an Int32"))),
        (Kind::Boolean, toml::Value::Boolean(b)) => Ok(Value::Boolean(*b)),
        (kind, value) => Err(FmuError::ControllerTable(format!("{name} = {value}: the FMU's variable is {kind:?}"))),
    }
}

/// Sets `values` on `slave`, one call per kind.
fn set_all(slave: &mut Slave, values: &[(u32, Value)]) -> Result<(), FmuError> {
    for (vr, value) in values {
        match value {
            Value::Real(v) => slave.set_real(&[*vr], &[*v])?,
            Value::Integer(v) => slave.set_integer(&[*vr], &[*v])?,
            Value::Boolean(v) => slave.set_boolean(&[*vr], &[*v])?,
        }
    }
    Ok(())
}

/// Named values as (value reference, value) of `variables`.
fn by_reference(
    values: Vec<(&'static str, Value)>,
    variables: &Variables,
    model: &str,
) -> Result<Vec<(u32, Value)>, FmuError> {
    values
        .into_iter()
        .map(|(name, value)| {
            variables
                .get(name)
                .map(|&(vr, _)| (vr, value))
                .ok_or_else(|| FmuError::Variable { model: model.into(), reason: format!("has no parameter {name}") })
        })
        .collect()
}

impl FmuEngine {
    /// Loads the FMUs; refuses a controller FMU without the loop's interface or a `[controller_fmu]` value
    /// that does not fit it.
    pub fn new(options: &FmuEngineOptions) -> Result<Self, FmuError> {
        let version = match options.fmi_version {
            2 => "2.0",
            3 => "3.0",
            other => return Err(FmuError::Version { what: "--fmi-version", version: other }),
        };
        let ours = |model: &str| options.fmu_dir.join(version).join(format!("{model}.fmu"));
        let controller_path = options.controller_fmu.clone().unwrap_or_else(|| ours("AgvController"));
        let plant_path = ours("AgvPlant");
        for path in [&controller_path, &plant_path] {
            if !path.exists() {
                return Err(FmuError::Missing(path.clone()));
            }
        }
        let controller = Import::load(&controller_path, options.fmi_version)?;
        let controller_variables = controller.variables();
        let foreign = options.controller_fmu.is_some();
        if !foreign && !options.controller_parameters.is_empty() {
            return Err(FmuError::ControllerTable(
                "sets the parameters of a controller FMU given with --controller-fmu; AgvController takes the \
                 scenario's controller parameters"
                    .into(),
            ));
        }
        let mut controller_parameters = Vec::new();
        for (name, value) in &options.controller_parameters {
            let &(vr, kind) = controller_variables.get(name).ok_or_else(|| {
                FmuError::ControllerTable(format!("{name}: {} has no such variable", controller_path.display()))
            })?;
            controller_parameters.push((vr, fmu_value(name, value, kind)?));
        }
        let plant = Import::load(&plant_path, options.fmi_version)?;
        let plant_variables = plant.variables();
        let tag = format!(
            "engine fmu {version} controller {} plant {} parameters {}",
            file_hash(&controller_path)?,
            file_hash(&plant_path)?,
            toml::to_string(&options.controller_parameters).unwrap_or_default().replace('\n', "; ")
        );
        Ok(FmuEngine { controller, controller_variables, foreign, controller_parameters, plant, plant_variables, tag })
    }

    /// Runs `scenario` through the FMUs. Parameters the FMUs refuse, or cannot carry, are refusals; an FMU
    /// call that fails mid-run ends the run as diverged, with the FMU's message.
    fn run_case(&self, scenario: &Scenario, watch: Watch) -> Result<Run, ParamError> {
        let scenario = scenario.resolved()?;
        if scenario.plant != PlantKind::Physics {
            return Err(ParamError::new("plant", "--engine fmu runs the physics plant FMU: set plant = \"physics\""));
        }
        // The observer: this project's controller with the scenario's parameters, for the reference.
        let observer = SampledController::new(scenario.controller.clone())?;
        let trajectory = observer.trajectory().clone();
        let refuse = |what: &'static str| move |m: FmuError| ParamError::new(what, m.to_string());
        let mut controller = self.controller.instantiate("controller").map_err(refuse("controller_fmu"))?;
        let controller_values = if self.foreign {
            self.controller_parameters.clone()
        } else {
            by_reference(parameters::controller(&scenario.controller)?, &self.controller_variables, "AgvController")
                .map_err(refuse("controller"))?
        };
        set_all(&mut controller, &controller_values).map_err(refuse("controller"))?;
        controller.initialize(0.0).map_err(refuse("controller"))?;
        let mut plant = self.plant.instantiate("plant").map_err(refuse("physics_plant"))?;
        let plant_values = by_reference(parameters::plant(&scenario.physics_plant)?, &self.plant_variables, "AgvPlant")
            .map_err(refuse("physics_plant"))?;
        set_all(&mut plant, &plant_values).map_err(refuse("physics_plant"))?;
        plant.initialize(0.0).map_err(refuse("physics_plant"))?;
        let controller =
            FmuController::new(controller, observer, &self.controller_variables).map_err(refuse("controller_fmu"))?;
        let plant = FmuPlant::new(plant, &self.plant_variables, 0.0).map_err(refuse("physics_plant"))?;
        Ok(run_loop_watched(scenario, &trajectory, controller, plant, watch))
    }
}

impl Engine for FmuEngine {
    /// What identifies this engine in case hashes: the FMI version, the FMUs' contents and the controller
    /// FMU's parameters, so that results of other FMUs are not reused.
    fn tag(&self) -> &str {
        &self.tag
    }

    fn run(&self, scenario: &Scenario) -> Result<Run, SimError> {
        Ok(self.run_case(scenario, &mut |_| None)?)
    }

    fn run_watched(&self, scenario: &Scenario, watch: Watch) -> Result<Run, SimError> {
        Ok(self.run_case(scenario, watch)?)
    }
}
