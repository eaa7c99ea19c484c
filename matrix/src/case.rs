//! One case of a matrix: its id, what it assigns, the scenario it makes and that scenario's content hash.

use super::design::Assignments;
use super::keys;
use crate::error::SpecError;
use crate::replicate::Replicates;
use agv_sim::Scenario;
use sha2::{Digest, Sha256};

/// The program version that every hash and ledger line carries: results of another version are not reused.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// One case.
#[derive(Clone, Debug, PartialEq)]
pub struct Case {
    /// `c0042` for the design's cases, `b003-05` for step 5 of the boundary search in cell 3.
    pub id: String,
    /// The keys this case sets on the base scenario.
    pub assignments: Assignments,
    /// The scenario it runs.
    pub scenario: Scenario,
    /// SHA-256 (hex) of the program version, the engine (when not native) and the normalised scenario (its
    /// JSON form): two cases that run the same scenario on the same engine share it, however their specs wrote it.
    pub hash: String,
}

/// The content hash of `scenario` under this program version and the engine's `tag` ("" for native).
pub fn hash(scenario: &Scenario, tag: &str) -> String {
    let json = serde_json::to_string(scenario).expect("scenarios serialize");
    let engine = if tag.is_empty() { String::new() } else { format!("{tag}\n") };
    let digest = Sha256::digest(format!("agv {VERSION}\n{engine}{json}").as_bytes());
    digest.iter().map(|b| format!("{b:02x}")).collect()
}

impl Case {
    /// The case that sets `assignments` on `base`, for the engine of `tag`.
    pub fn new(id: String, base: &toml::Table, assignments: Assignments, tag: &str) -> Result<Case, SpecError> {
        let mut table = base.clone();
        for (key, value) in &assignments {
            keys::set(&mut table, key, value.clone())
                .map_err(|source| SpecError::Key { field: format!("case {id}"), source })?;
        }
        let scenario =
            keys::scenario_of(&table).map_err(|source| SpecError::Key { field: format!("case {id}"), source })?;
        Ok(Case { hash: hash(&scenario, tag), id, assignments, scenario })
    }

    /// The case of `spec` that sets `assignments` on its base: [`Case::new`], then the physics step divided by the
    /// spec's `physics_step_divisor` (the solution verification's finer runs, `agv matrix verify`).
    pub fn of_spec(id: String, spec: &crate::Spec, assignments: Assignments) -> Result<Case, SpecError> {
        let mut case = Case::new(id, &spec.base, assignments, &spec.engine_tag)?;
        if spec.physics_step_divisor > 1 {
            case.scenario.physics_plant.physics_step /= spec.physics_step_divisor as f64;
            case.hash = hash(&case.scenario, &spec.engine_tag);
        }
        Ok(case)
    }

    /// Replicate `r` of this case (see [`crate::replicate`]): its id, its perturbed scenario and their hash.
    pub fn replicate(mut self, r: usize, replicates: &Replicates, tag: &str) -> Case {
        if r == 0 {
            return self;
        }
        self.id = crate::replicate::id(&self.id, r, replicates.count);
        replicates.perturb(&mut self.scenario, r);
        self.hash = hash(&self.scenario, tag);
        self
    }

    /// The values the case's scenario has at `keys` (as written to cases.csv), "" where the scenario leaves
    /// one unset. The scenario is turned into a table once, only when a key is not among the assignments.
    pub fn values_text(&self, keys: &[String]) -> Vec<String> {
        let mut table: Option<toml::Table> = None;
        keys.iter()
            .map(|key| match self.assignments.iter().find(|(k, _)| k == key) {
                Some((_, v)) => keys::display(v),
                None => {
                    let table = table.get_or_insert_with(|| toml::Table::try_from(&self.scenario).unwrap_or_default());
                    keys::get(table, key).map(keys::display).unwrap_or_default()
                }
            })
            .collect()
    }
}

/// The id of design case `index` of `count`, zero-padded so that ids sort as numbers.
pub fn design_id(index: usize, count: usize) -> String {
    let width = count.saturating_sub(1).to_string().len().max(4);
    format!("c{index:0width$}")
}
