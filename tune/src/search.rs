//! The search: CMA-ES over the unit cube of the bounds (a decade or more on a log scale), each point one run of
//! the matrix's design cases through the ledger, so that a case already run (by this tune, a killed one, or
//! another) is read back, not run again. The objective is the failure rate, ties broken by the worst final goal
//! distance: (1 - pass rate) + 1e-4 min(worst, 10 m) / 1 m, which no pass-rate step of a matrix under 1000
//! cases can overturn. With `objective = "duration"` a point that passes every case scores its slowest case's
//! mission time, min(t, 10^4 s) / 10^4 s, in [0, 1], and any other point 1 plus the failure objective: every
//! passing point ranks before every failing one, and among passing points the quickest wins (CMA-ES ranks,
//! so the scale does not matter). A point outside the cube is evaluated at its clip, plus its squared distance.

use crate::error::TuneError;
use crate::spec::{Bound, Objective, TuneSpec};
use agv_matrix::case::Case;
use agv_matrix::engine::Engine;
use agv_matrix::keys;
use agv_matrix::ledger::Status;
use agv_matrix::planning::design_cases;
use agv_matrix::runner::{failed_criteria, Evaluator, KeepTrajectories};
use agv_matrix::{MatrixError, Spec};
use cmaes::{CMAESOptions, DVector};
use rayon::prelude::*;
use serde::Serialize;
use std::path::Path;

/// Worst final goal distance (m) that the objective counts: a run that went 10 m off is as bad as any.
const WORST_CAP: f64 = 10.0;

/// Mission time (s) that the duration objective counts.
const MISSION_CAP: f64 = 1e4;

/// One evaluation: a point and how the matrix did with it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Evaluation {
    /// The searched keys' values, in the bounds' order; tune.json writes them as an object by scenario key.
    #[serde(serialize_with = "by_key")]
    pub point: Vec<(String, f64)>,
    /// Cases of the matrix.
    pub cases: usize,
    /// Share of them that pass.
    pub pass_rate: f64,
    /// The largest final goal distance (m); a case that did not run to the end counts as infinite.
    pub worst_final_goal_distance: f64,
    /// The longest mission time (s, the `mission_time` metric); a case that did not run counts as infinite.
    pub worst_mission_time: f64,
    /// The objective CMA-ES minimised.
    pub objective: f64,
}

/// A point as an object of its values by scenario key (`{"controller.k2": 4000.0, ...}`), in the bounds' order.
fn by_key<S: serde::Serializer>(point: &[(String, f64)], serializer: S) -> Result<S::Ok, S::Error> {
    serializer.collect_map(point.iter().map(|(key, value)| (key, value)))
}

/// What `agv tune` reports (tune.json).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TuneReport {
    /// The best point by scenario key, in the bounds' order; tune.json writes it as an object.
    #[serde(serialize_with = "by_key")]
    pub best: Vec<(String, f64)>,
    /// The matrix with its base's own gains (the paper's, unless the spec sets others).
    pub paper: Evaluation,
    /// The matrix with the best point.
    pub tuned: Evaluation,
    /// Pass rates of the given gains on the matrix.
    pub paper_pass_rate: f64,
    /// Pass rate of the best point on the matrix.
    pub tuned_pass_rate: f64,
    /// The held-out matrix with the given and with the best gains, if the spec has one.
    pub holdout: Option<(Evaluation, Evaluation)>,
    /// What the search minimised.
    pub objective: Objective,
    /// CMA-ES seed.
    pub seed: u64,
    /// Evaluations asked for.
    pub budget: usize,
    /// Every evaluation of the search, in order.
    pub history: Vec<Evaluation>,
}

/// The value CMA-ES minimises for a point with `pass_rate` and the worst final goal distance and mission time.
fn objective_value(objective: Objective, pass_rate: f64, worst_distance: f64, worst_mission: f64) -> f64 {
    let failure = (1.0 - pass_rate) + 1e-4 * worst_distance.min(WORST_CAP);
    match objective {
        Objective::PassRate => failure,
        Objective::Duration if pass_rate == 1.0 => worst_mission.min(MISSION_CAP) / MISSION_CAP,
        Objective::Duration => 1.0 + failure,
    }
}

/// Runs the matrix `spec` with `point` set on its base through the ledger at `ledger` on `pool`, scored by
/// `objective`.
fn evaluate(
    objective: Objective,
    spec: &Spec,
    point: &[(String, f64)],
    engine: &dyn Engine,
    ledger: &Path,
    out: &Path,
    pool: &rayon::ThreadPool,
) -> Result<Evaluation, MatrixError> {
    let mut spec = spec.for_engine(engine);
    for (key, value) in point {
        keys::set(&mut spec.base, key, toml::Value::Float(*value))?;
    }
    let evaluator = Evaluator::new(&spec, engine, ledger, KeepTrajectories::None, out)?;
    evaluator.progress().add(agv_matrix::design::case_count(&spec).min(u64::MAX as u128) as u64);
    let outcomes: Vec<(bool, f64, f64)> = pool.install(|| {
        design_cases(&spec)?
            .par_bridge()
            .map(|case| -> Result<(bool, f64, f64), MatrixError> {
                let case: Case = case?;
                let record = evaluator.evaluate(&case)?;
                let (distance, mission) = match (&record.status, &record.metrics) {
                    (Status::Ok, Some(m)) => (m.final_goal_distance, m.mission_time),
                    _ => (f64::INFINITY, f64::INFINITY),
                };
                Ok((failed_criteria(&spec, &record).is_empty(), distance, mission))
            })
            .collect::<Result<Vec<_>, _>>()
    })?;
    let cases = outcomes.len();
    let passed = outcomes.iter().filter(|(pass, ..)| *pass).count();
    let pass_rate = passed as f64 / cases.max(1) as f64;
    let worst = outcomes.iter().map(|(_, d, _)| *d).fold(0.0, f64::max);
    let mission = outcomes.iter().map(|(.., t)| *t).fold(0.0, f64::max);
    Ok(Evaluation {
        point: point.to_vec(),
        cases,
        pass_rate,
        worst_final_goal_distance: worst,
        worst_mission_time: mission,
        objective: objective_value(objective, pass_rate, worst, mission),
    })
}

/// The point of unit coordinates `z` (clipped into the cube) and the squared distance clipped away.
fn point_of(bounds: &[Bound], z: &DVector<f64>) -> (Vec<(String, f64)>, f64) {
    let outside: f64 = z.iter().map(|v| (v - v.clamp(0.0, 1.0)).powi(2)).sum();
    (bounds.iter().zip(z.iter()).map(|(b, v)| (b.key.clone(), b.at(*v))).collect(), outside)
}

/// Tunes: the given gains first, then CMA-ES for `budget` evaluations from them, then the best and the given
/// gains on the held-out matrix. `on_evaluation` sees each evaluation as it ends (for a progress display).
pub fn tune(
    spec: &TuneSpec,
    engine: &dyn Engine,
    out: &Path,
    jobs: usize,
    on_evaluation: &mut dyn FnMut(&Evaluation),
) -> Result<TuneReport, TuneError> {
    std::fs::create_dir_all(out).map_err(MatrixError::io(out.display()))?;
    let ledger = out.join("results.jsonl");
    let pool = rayon::ThreadPoolBuilder::new().num_threads(jobs).build().map_err(MatrixError::from)?;
    let given: Vec<(String, f64)> = spec.bounds.iter().map(|b| b.key.clone()).zip(spec.given()?).collect();
    let paper = evaluate(spec.objective, &spec.matrix, &given, engine, &ledger, out, &pool)?;
    let mut history: Vec<Evaluation> = Vec::new();
    let mut failure: Option<MatrixError> = None;
    let start: Vec<f64> = spec.bounds.iter().zip(&given).map(|(b, (_, v))| b.unit(*v).clamp(0.05, 0.95)).collect();
    let objective = |z: &DVector<f64>| -> f64 {
        if failure.is_some() || history.len() >= spec.budget {
            return f64::MAX;
        }
        let (point, outside) = point_of(&spec.bounds, z);
        match evaluate(spec.objective, &spec.matrix, &point, engine, &ledger, out, &pool) {
            Ok(evaluation) => {
                on_evaluation(&evaluation);
                let value = evaluation.objective + outside;
                history.push(evaluation);
                value
            }
            Err(e) => {
                failure = Some(e);
                f64::MAX
            }
        }
    };
    let mut options = CMAESOptions::new(start, 0.25).seed(spec.seed).max_function_evals(spec.budget);
    if let Some(population) = spec.population {
        options = options.population_size(population);
    }
    let mut search = options.build(objective).map_err(TuneError::Optimiser)?;
    while search.next().is_none() {}
    drop(search);
    if let Some(e) = failure {
        return Err(e.into());
    }
    // The best evaluation; the given gains when none beats them. Ties go to the earliest.
    let best =
        history.iter().chain(std::iter::once(&paper)).fold(
            &paper,
            |best, e| {
                if e.objective < best.objective {
                    e
                } else {
                    best
                }
            },
        );
    let tuned = best.clone();
    let holdout = match &spec.holdout {
        Some(held) => Some((
            evaluate(spec.objective, held, &given, engine, &ledger, out, &pool)?,
            evaluate(spec.objective, held, &tuned.point, engine, &ledger, out, &pool)?,
        )),
        None => None,
    };
    Ok(TuneReport {
        best: tuned.point.clone(),
        paper_pass_rate: paper.pass_rate,
        tuned_pass_rate: tuned.pass_rate,
        paper,
        tuned,
        holdout,
        objective: spec.objective,
        seed: spec.seed,
        budget: spec.budget,
        history,
    })
}
