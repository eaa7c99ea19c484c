//! The matrix spec (TOML): a base scenario in the schema of `agv simulate --scenario`, axes that name any
//! scenario field by its dotted key, a design, pass criteria and an optional boundary search. Everything is
//! checked here, before any case runs.

use super::criteria::Criteria;
use super::keys;
use crate::error::SpecError;
use crate::replicate::Replicates;
use serde::Deserialize;

/// The built-in matrix (`agv matrix --print-default`).
pub const DEFAULT_SPEC: &str = include_str!("default.toml");

/// The built-in specs by name (`agv matrix --print-preset NAME`): `default`; `estimators`, the default matrix
/// times the estimator and the gain schedule; `gyro_budget`, the gyro's error sources one at a time;
/// `gyro_grades`, the gyro grade against the estimator.
pub const PRESETS: &[(&str, &str)] = &[
    ("default", DEFAULT_SPEC),
    ("estimators", include_str!("estimators.toml")),
    ("motion", include_str!("motion.toml")),
    ("gyro_budget", include_str!("gyro_budget.toml")),
    ("gyro_grades", include_str!("gyro_grades.toml")),
];

/// How the cases are drawn from the axes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Design {
    /// Every combination of every axis' values (the first axis varies slowest).
    #[default]
    Full,
    /// The base case, then each axis' values with every other field at the base.
    OneAtATime,
    /// `samples` cases, each axis cut into `samples` strata each hit once (seeded).
    LatinHypercube,
    /// `samples` points of an Owen-scrambled Sobol sequence (seeded).
    Sobol,
}

/// An interval sampled by a sampled design, or cut into `num` values by a full or one-at-a-time one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Continuous {
    /// First value.
    pub start: f64,
    /// Last value.
    pub stop: f64,
    /// Evenly spaced in log(value) instead of value.
    pub log: bool,
}

impl Continuous {
    /// The value at `u` in [0, 1]: start at 0, stop at 1.
    pub fn at(&self, u: f64) -> f64 {
        if u >= 1.0 {
            return self.stop;
        }
        if self.log {
            (self.start.ln() + u * (self.stop.ln() - self.start.ln())).exp()
        } else {
            self.start + u * (self.stop - self.start)
        }
    }
}

/// One axis: one or more scenario keys that vary together, one tuple of values per level.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// Dotted scenario keys (`physics_plant.tire.mu_adhesion`).
    pub keys: Vec<String>,
    /// The levels: one value per key each.
    pub levels: Vec<Vec<toml::Value>>,
    /// For a `range` or `log_range` axis: the interval, which sampled designs draw from.
    pub continuous: Option<Continuous>,
}

impl Axis {
    /// The axis' name: its keys joined by `+`.
    pub fn name(&self) -> String {
        self.keys.join("+")
    }
}

/// The boundary search: for each cell of the other axes, bisection on one key between `lo` and `hi`.
#[derive(Clone, Debug, PartialEq)]
pub struct Boundary {
    /// The key searched.
    pub axis: String,
    /// Keys set to a factor times the searched value (e.g. the sliding friction at 0.75 of the adhesion).
    pub follow: Vec<(String, f64)>,
    /// Lower end of the bracket.
    pub lo: f64,
    /// Upper end of the bracket.
    pub hi: f64,
    /// Bisection stops when the bracket is this narrow.
    pub tolerance: f64,
    /// A value passes when at least this share of its replicates pass (0 < p <= 1; default 0.5). With one
    /// replicate any level is the case's own verdict.
    pub probability: f64,
}

/// A checked spec.
#[derive(Clone, Debug, PartialEq)]
pub struct Spec {
    /// The design.
    pub design: Design,
    /// Cases of a sampled design.
    pub samples: usize,
    /// Seed of a sampled design.
    pub seed: u64,
    /// The base scenario as a TOML table (every field optional).
    pub base: toml::Table,
    /// The axes: `[axes]` in order, then `[[linked]]` in order.
    pub axes: Vec<Axis>,
    /// Pass criteria.
    pub criteria: Criteria,
    /// The boundary search, if any.
    pub boundary: Option<Boundary>,
    /// The metric that the heatmaps colour.
    pub heatmap_metric: String,
    /// Parameters of a controller FMU by FMU variable name (`--engine fmu`).
    pub controller_fmu: toml::Table,
    /// Stop a case once a criterion on a running maximum (`max_lateral_error`, `peak_motor_current`, ...) is
    /// broken: its outcome is decided. The case is recorded as `stopped`, never as a pass, and its hash says so.
    /// Default false. `agv matrix plan` refuses it (its cases run whole).
    pub stop_early: bool,
    /// The engine's tag that case hashes carry: set by the driver once the engine is loaded ("" native).
    pub engine_tag: String,
    /// Every case's physics step is divided by this (default 1): `agv matrix verify` runs the spec at 2 and 4.
    pub physics_step_divisor: u32,
    /// Runs per cell and their perturbations (`replicates`, `replicate_offset`, `seed`).
    pub replicates: Replicates,
    /// Most cases the design may have ([`crate::design::DEFAULT_MAX_CASES`] unless `--max-cases` says more).
    pub max_cases: usize,
}

/// Most values one `range` or `log_range` axis may have: an axis is made when the spec is read.
pub const MAX_RANGE_VALUES: usize = 1_000_000;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSpec {
    #[serde(default)]
    design: Design,
    #[serde(alias = "n")]
    samples: Option<usize>,
    seed: Option<u64>,
    #[serde(default)]
    base: toml::Table,
    #[serde(default)]
    axes: toml::Table,
    #[serde(default)]
    linked: Vec<RawLinked>,
    #[serde(default)]
    criteria: toml::Table,
    boundary: Option<RawBoundary>,
    heatmap_metric: Option<String>,
    #[serde(default)]
    controller_fmu: toml::Table,
    #[serde(default)]
    stop_early: bool,
    replicates: Option<usize>,
    replicate_offset: Option<f64>,
    physics_step_divisor: Option<u32>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawAxis {
    values: Option<Vec<toml::Value>>,
    range: Option<RawRange>,
    log_range: Option<RawRange>,
}

#[derive(Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawRange {
    start: f64,
    stop: f64,
    num: usize,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawLinked {
    keys: Vec<String>,
    values: Vec<Vec<toml::Value>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawBoundary {
    axis: String,
    #[serde(default)]
    follow: toml::Table,
    lo: f64,
    hi: f64,
    tolerance: f64,
    probability: Option<f64>,
}

/// Values of a range: `num` evenly spaced, both ends exact.
fn range_levels(name: &str, range: RawRange, log: bool) -> Result<(Vec<f64>, Continuous), SpecError> {
    let RawRange { start, stop, num } = range;
    let refuse = |reason: String| SpecError::field(format!("axis `{name}`"), reason);
    if num == 0 {
        return Err(refuse("num = 0 gives an empty range".into()));
    }
    if num > MAX_RANGE_VALUES {
        return Err(refuse(format!("num = {num} is more than the {MAX_RANGE_VALUES} values an axis may have")));
    }
    if !start.is_finite() || !stop.is_finite() {
        return Err(refuse(format!("start and stop must be finite, got {start} and {stop}")));
    }
    if num > 1 && start == stop {
        return Err(refuse(format!("start = stop = {start} with num = {num}: an empty range")));
    }
    if log && (start <= 0.0 || stop <= 0.0) {
        return Err(refuse(format!("log_range needs start and stop > 0, got {start} and {stop}")));
    }
    let continuous = Continuous { start, stop, log };
    let levels = (0..num).map(|i| if num == 1 { start } else { continuous.at(i as f64 / (num - 1) as f64) }).collect();
    Ok((levels, continuous))
}

fn parse_axis(name: &str, value: &toml::Value) -> Result<Axis, SpecError> {
    let refuse = |reason: &str| SpecError::field(format!("axis `{name}`"), reason);
    let raw = RawAxis::deserialize(value.clone()).map_err(|e| refuse(e.message()))?;
    let (levels, continuous) = match (raw.values, raw.range, raw.log_range) {
        (Some(values), None, None) => {
            if values.is_empty() {
                return Err(refuse("values is empty"));
            }
            (values.into_iter().map(|v| vec![v]).collect(), None)
        }
        (None, Some(range), None) => float_levels(range_levels(name, range, false)?),
        (None, None, Some(range)) => float_levels(range_levels(name, range, true)?),
        _ => return Err(refuse("give exactly one of values, range, log_range")),
    };
    Ok(Axis { keys: vec![name.to_string()], levels, continuous })
}

fn float_levels((levels, continuous): (Vec<f64>, Continuous)) -> (Vec<Vec<toml::Value>>, Option<Continuous>) {
    (levels.into_iter().map(|v| vec![toml::Value::Float(v)]).collect(), Some(continuous))
}

fn parse_linked(i: usize, raw: RawLinked) -> Result<Axis, SpecError> {
    let name = format!("linked[{i}]");
    if raw.keys.is_empty() {
        return Err(SpecError::field(name, "keys is empty"));
    }
    if raw.values.is_empty() {
        return Err(SpecError::field(format!("{name} ({})", raw.keys.join(", ")), "values is empty"));
    }
    for (j, tuple) in raw.values.iter().enumerate() {
        if tuple.len() != raw.keys.len() {
            return Err(SpecError::field(
                format!("{name} ({})", raw.keys.join(", ")),
                format!("values[{j}] has {} values for {} keys", tuple.len(), raw.keys.len()),
            ));
        }
    }
    Ok(Axis { keys: raw.keys, levels: raw.values, continuous: None })
}

fn parse_boundary(raw: RawBoundary) -> Result<Boundary, SpecError> {
    let name = format!("boundary (axis `{}`)", raw.axis);
    let refuse = |reason: String| SpecError::field(name.clone(), reason);
    if !(raw.lo.is_finite() && raw.hi.is_finite() && raw.lo < raw.hi) {
        return Err(refuse(format!("needs finite lo < hi, got lo = {} and hi = {}", raw.lo, raw.hi)));
    }
    if !(raw.tolerance > 0.0 && raw.tolerance < raw.hi - raw.lo) {
        return Err(refuse(format!("tolerance must be > 0 and < hi - lo, got {}", raw.tolerance)));
    }
    let mut follow = Vec::new();
    for (key, factor) in raw.follow {
        let factor = factor
            .as_float()
            .or(factor.as_integer().map(|i| i as f64))
            .filter(|f| f.is_finite())
            .ok_or_else(|| refuse(format!("follow `{key}` must be a finite number")))?;
        follow.push((key, factor));
    }
    let probability = raw.probability.unwrap_or(0.5);
    if !(probability > 0.0 && probability <= 1.0) {
        return Err(refuse(format!("probability must be > 0 and <= 1, got {probability}")));
    }
    Ok(Boundary { axis: raw.axis, follow, lo: raw.lo, hi: raw.hi, tolerance: raw.tolerance, probability })
}

impl Spec {
    /// Reads and checks a spec: every axis value and boundary key is tried on the base scenario, so that an
    /// unknown key, a wrong type or a NaN is refused here with the axis and key named.
    pub fn from_toml(text: &str) -> Result<Spec, SpecError> {
        let raw: RawSpec = toml::from_str(text)?;
        keys::scenario_of(&raw.base).map_err(|source| SpecError::Key { field: "[base]".into(), source })?;
        let mut axes = Vec::new();
        for (name, value) in &raw.axes {
            axes.push(parse_axis(name, value)?);
        }
        for (i, linked) in raw.linked.into_iter().enumerate() {
            axes.push(parse_linked(i, linked)?);
        }
        for axis in &axes {
            check_axis(&raw.base, axis)?;
        }
        let mut all_keys: Vec<&String> = axes.iter().flat_map(|a| &a.keys).collect();
        all_keys.sort();
        if let Some(w) = all_keys.windows(2).find(|w| w[0] == w[1]) {
            return Err(SpecError::field(format!("key `{}`", w[0]), "is on more than one axis"));
        }
        let (samples, seed) = match (raw.design, raw.samples) {
            (Design::LatinHypercube | Design::Sobol, Some(n)) if n > 0 => (n, raw.seed.unwrap_or(0)),
            (Design::LatinHypercube | Design::Sobol, _) => {
                return Err(SpecError::field("samples", "design latin_hypercube and sobol need samples = N > 0"))
            }
            (_, Some(_)) => {
                return Err(SpecError::field("samples", "is for the latin_hypercube and sobol designs only"))
            }
            (_, None) => (0, 0),
        };
        if matches!(raw.design, Design::Sobol) && axes.len() > 256 {
            return Err(SpecError::field("design", "sobol takes at most 256 axes"));
        }
        let replicates = replicates_of(raw.replicates, raw.replicate_offset, raw.seed)?;
        let physics_step_divisor = raw.physics_step_divisor.unwrap_or(1);
        if !(1..=1024).contains(&physics_step_divisor) {
            return Err(SpecError::field(
                "physics_step_divisor",
                format!("must be 1 to 1024, got {physics_step_divisor}"),
            ));
        }
        let criteria = Criteria::from_table(&raw.criteria)?;
        let boundary = raw.boundary.map(parse_boundary).transpose()?;
        if let Some(b) = &boundary {
            let mut probe = raw.base.clone();
            let at_axis = |source| SpecError::Key { field: format!("boundary axis `{}`", b.axis), source };
            keys::set(&mut probe, &b.axis, toml::Value::Float(b.lo)).map_err(at_axis)?;
            for (key, factor) in &b.follow {
                keys::set(&mut probe, key, toml::Value::Float(factor * b.lo))
                    .map_err(|source| SpecError::Key { field: format!("boundary follow `{key}`"), source })?;
            }
            keys::scenario_of(&probe).map_err(at_axis)?;
        }
        let heatmap_metric = raw.heatmap_metric.unwrap_or_else(|| "final_goal_distance".into());
        if !agv_sim::Metrics::names().contains(&heatmap_metric.as_str()) {
            return Err(SpecError::field(
                format!("heatmap_metric `{heatmap_metric}`"),
                format!("is not a metric; metrics: {}", agv_sim::Metrics::names().join(", ")),
            ));
        }
        Ok(Spec {
            design: raw.design,
            samples,
            seed,
            base: raw.base,
            axes,
            criteria,
            boundary,
            heatmap_metric,
            controller_fmu: raw.controller_fmu,
            stop_early: raw.stop_early,
            replicates,
            physics_step_divisor,
            engine_tag: String::new(),
            max_cases: crate::design::DEFAULT_MAX_CASES,
        })
    }

    /// This spec for `engine`: its cases' hashes carry the engine's tag, and `stop-early` when cases stop early
    /// (a stopped case's record is not a whole run's).
    pub fn for_engine(&self, engine: &dyn crate::engine::Engine) -> Spec {
        Spec { engine_tag: engine_tag(engine.tag(), self.stop_early), ..self.clone() }
    }

    /// The built-in default matrix.
    pub fn default_spec() -> Spec {
        Spec::from_toml(DEFAULT_SPEC).expect("the built-in spec is valid")
    }
}

/// Most runs a cell may have.
pub const MAX_REPLICATES: usize = 100_000;

/// The replicates of a spec, checked: 1 to [`MAX_REPLICATES`] runs, an offset of 0 to 1 mm.
fn replicates_of(count: Option<usize>, offset: Option<f64>, seed: Option<u64>) -> Result<Replicates, SpecError> {
    let count = count.unwrap_or(1);
    if !(1..=MAX_REPLICATES).contains(&count) {
        return Err(SpecError::field("replicates", format!("must be 1 to {MAX_REPLICATES}, got {count}")));
    }
    let offset = offset.unwrap_or(crate::replicate::DEFAULT_OFFSET);
    if !(0.0..=1e-3).contains(&offset) {
        return Err(SpecError::field("replicate_offset", format!("must be 0 to 0.001 m, got {offset}")));
    }
    Ok(Replicates { count, offset, seed: seed.unwrap_or(0) })
}

/// Tries every level of `axis` on the base scenario.
fn check_axis(base: &toml::Table, axis: &Axis) -> Result<(), SpecError> {
    for level in &axis.levels {
        let mut probe = base.clone();
        for (key, value) in axis.keys.iter().zip(level) {
            if keys::has_nan(value) {
                return Err(SpecError::field(format!("axis `{}`: key `{key}`", axis.name()), "NaN is not a value"));
            }
            keys::set(&mut probe, key, value.clone())
                .map_err(|source| SpecError::Key { field: format!("axis `{}`: key `{key}`", axis.name()), source })?;
        }
        keys::scenario_of(&probe)
            .map_err(|source| SpecError::Key { field: format!("axis `{}`", axis.name()), source })?;
    }
    Ok(())
}

/// What a case's hash carries of how it runs: the engine's tag, and `stop-early` when it stops early.
pub fn engine_tag(tag: &str, stop_early: bool) -> String {
    match (stop_early, tag.is_empty()) {
        (false, _) => tag.to_string(),
        (true, true) => "stop-early".to_string(),
        (true, false) => format!("{tag}\nstop-early"),
    }
}
