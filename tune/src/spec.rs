//! A tune spec: a matrix spec with a `[tune]` table (the keys searched and their bounds, the seed, the budget)
//! and an optional `[holdout]` table whose keys replace the matrix's own for a second matrix that the search
//! never sees, on which the tuned and the given gains are compared.

use agv_matrix::{keys, Spec, SpecError};

/// Keys whose values must stay positive: eq. 10's Lyapunov conditions k1, k2, k3 > 0, and the damping schedule's
/// omega_n and zeta, from which it makes k2 and k3.
const POSITIVE: [&str; 5] =
    ["controller.k1", "controller.k2", "controller.k3", "controller.natural_frequency", "controller.damping_ratio"];

/// What the search minimises (`[tune] objective`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Deserialize, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Objective {
    /// The failure rate, ties broken by the worst final goal distance. The default.
    #[default]
    PassRate,
    /// The shortest mission: among points that pass every case, the one whose slowest case finishes first
    /// (the `mission_time` metric); a point that fails a case ranks after every point that passes all, by
    /// pass rate first.
    Duration,
}

/// One searched key and its interval.
#[derive(Clone, Debug, PartialEq)]
pub struct Bound {
    /// The scenario key (`controller.k2`).
    pub key: String,
    /// Its lower and upper bound.
    pub lo: f64,
    /// The upper bound.
    pub hi: f64,
}

impl Bound {
    /// True when the interval spans a decade or more of positive values: searched on a log scale.
    pub fn logarithmic(&self) -> bool {
        self.lo > 0.0 && self.hi / self.lo >= 10.0
    }

    /// The value at `z` in [0, 1] (clipped).
    pub fn at(&self, z: f64) -> f64 {
        let z = z.clamp(0.0, 1.0);
        if self.logarithmic() {
            self.lo * (self.hi / self.lo).powf(z)
        } else {
            self.lo + (self.hi - self.lo) * z
        }
    }

    /// Where `value` lies in [0, 1].
    pub fn unit(&self, value: f64) -> f64 {
        let z = if self.logarithmic() {
            (value / self.lo).ln() / (self.hi / self.lo).ln()
        } else {
            (value - self.lo) / (self.hi - self.lo)
        };
        z.clamp(0.0, 1.0)
    }
}

/// A parsed tune spec.
#[derive(Clone, Debug)]
pub struct TuneSpec {
    /// The matrix each evaluation runs.
    pub matrix: Spec,
    /// Its text (without `[tune]` and `[holdout]`).
    pub matrix_text: String,
    /// The searched keys.
    pub bounds: Vec<Bound>,
    /// CMA-ES seed.
    pub seed: u64,
    /// Evaluations (matrix runs) of the search.
    pub budget: usize,
    /// CMA-ES population per generation; `None`: its default, 4 + 3 ln n.
    pub population: Option<usize>,
    /// The held-out matrix, if any.
    pub holdout: Option<Spec>,
    /// What the search minimises.
    pub objective: Objective,
    /// Race the candidates (`[tune] race`, default false): each runs its cases in growing batches and is
    /// dropped once it cannot beat the incumbent whatever its remaining cases give (see [`crate::race`]).
    pub race: bool,
    /// With `race`, the confidence at which a candidate is dropped on the chance of matching the incumbent's
    /// failures (`[tune] race_confidence`, 0.5 to 1; default 1: only on the bound, which is certain).
    pub race_confidence: f64,
}

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct RawTune {
    bounds: toml::Table,
    #[serde(default)]
    seed: u64,
    #[serde(default = "default_budget")]
    budget: usize,
    population: Option<usize>,
    #[serde(default)]
    objective: Objective,
    #[serde(default)]
    race: bool,
    race_confidence: Option<f64>,
}

fn default_budget() -> usize {
    40
}

impl TuneSpec {
    /// Parses a tune spec; refuses a missing `[tune]`, an empty or inverted bound, a key that is no scenario
    /// field, a gain bound that reaches zero, and whatever the matrix spec refuses.
    pub fn from_toml(text: &str) -> Result<TuneSpec, SpecError> {
        let mut table: toml::Table = toml::from_str(text)?;
        let tune =
            table.remove("tune").ok_or_else(|| SpecError::field("[tune]", "a tune spec needs a [tune] table"))?;
        let raw: RawTune = tune.try_into().map_err(|e| SpecError::from(e).in_part("[tune]"))?;
        let holdout = table.remove("holdout");
        let matrix_text = toml::to_string(&table)?;
        let matrix = Spec::from_toml(&matrix_text)?;
        let bounds = raw.bounds.iter().map(|(key, value)| bound(&matrix, key, value)).collect::<Result<Vec<_>, _>>()?;
        if bounds.is_empty() {
            return Err(SpecError::field("[tune] bounds", "name at least one key"));
        }
        if raw.budget == 0 || raw.budget > 100_000 {
            return Err(SpecError::field(
                "[tune] budget",
                format!("must be 1 to 100000 evaluations, got {}", raw.budget),
            ));
        }
        let race_confidence = raw.race_confidence.unwrap_or(1.0);
        if !(0.5..=1.0).contains(&race_confidence) {
            return Err(SpecError::field("[tune] race_confidence", format!("must be 0.5 to 1, got {race_confidence}")));
        }
        if raw.population.is_some_and(|p| !(2..=1000).contains(&p)) {
            return Err(SpecError::field("[tune] population", "must be 2 to 1000"));
        }
        let holdout = match holdout {
            None => None,
            Some(toml::Value::Table(replace)) => {
                let mut held = table.clone();
                held.extend(replace);
                let text = toml::to_string(&held)?;
                Some(Spec::from_toml(&text).map_err(|e| e.in_part("[holdout]"))?)
            }
            Some(_) => return Err(SpecError::field("[holdout]", "must be a table")),
        };
        Ok(TuneSpec {
            matrix,
            matrix_text,
            bounds,
            seed: raw.seed,
            budget: raw.budget,
            population: raw.population,
            holdout,
            objective: raw.objective,
            race: raw.race,
            race_confidence,
        })
    }

    /// The value each searched key has in the matrix's base scenario (or the scenario's default).
    pub fn given(&self) -> Result<Vec<f64>, SpecError> {
        let scenario =
            keys::scenario_of(&self.matrix.base).map_err(|source| SpecError::Key { field: "[base]".into(), source })?;
        let table = toml::Table::try_from(&scenario)?;
        self.bounds
            .iter()
            .map(|b| {
                keys::get(&table, &b.key).and_then(keys::number).ok_or_else(|| {
                    SpecError::field("[tune] bounds", format!("{} has no number in the base scenario", b.key))
                })
            })
            .collect()
    }
}

impl TuneSpec {
    /// The matrix's base scenario with `point` (scenario key, value) set: what `tuned.toml` holds.
    pub fn tuned_scenario(&self, point: &[(String, f64)]) -> Result<agv_sim::Scenario, SpecError> {
        let tuned = |source| SpecError::Key { field: "the tuned scenario".into(), source };
        let mut base = self.matrix.base.clone();
        for (key, value) in point {
            keys::set(&mut base, key, toml::Value::Float(*value)).map_err(tuned)?;
        }
        keys::scenario_of(&base).map_err(tuned)
    }
}

/// One `[tune] bounds` entry, checked.
fn bound(matrix: &Spec, key: &str, value: &toml::Value) -> Result<Bound, SpecError> {
    let refuse = |why: String| SpecError::field(format!("[tune] bounds `{key}`"), why);
    let pair = value.as_array().filter(|a| a.len() == 2).ok_or_else(|| refuse("must be [lo, hi]".into()))?;
    let number = |v: &toml::Value| keys::number(v).filter(|x| x.is_finite());
    let (Some(lo), Some(hi)) = (number(&pair[0]), number(&pair[1])) else {
        return Err(refuse("lo and hi must be finite numbers".into()));
    };
    if lo >= hi {
        return Err(refuse(format!("lo {lo} must be below hi {hi}")));
    }
    if POSITIVE.contains(&key) && lo <= 0.0 {
        return Err(refuse(format!("must stay above 0 (the Lyapunov conditions k1, k2, k3 > 0), got lo = {lo}")));
    }
    let mut probe = matrix.base.clone();
    let at_key = |source| SpecError::Key { field: format!("[tune] bounds `{key}`"), source };
    keys::set(&mut probe, key, toml::Value::Float(lo)).map_err(at_key)?;
    keys::scenario_of(&probe).map_err(at_key)?;
    Ok(Bound { key: key.to_string(), lo, hi })
}
