//! The search: CMA-ES over the unit cube of the bounds (a decade or more on a log scale), each point one run of
//! the matrix's design cases (or, racing, of as many as it takes to drop it: [`crate::race`]) through the
//! ledger, so that a case already run (by this tune, a killed one, or another) is read back, not run again.
//! The objective is the failure rate, ties broken by the worst final goal distance: (1 - pass rate) + 1e-4
//! min(worst, 10 m) / 1 m, which no pass-rate step of a matrix under 1000 cases can overturn. With
//! `objective = "duration"` a point that passes every case scores its slowest case's mission time,
//! min(t, 10^4 s) / 10^4 s, in [0, 1], and any other point 1 plus the failure objective: every passing point
//! ranks before every failing one, and among passing points the quickest wins (CMA-ES ranks, so the scale
//! does not matter). A point outside the cube is evaluated at its clip, plus its squared distance.

use crate::error::TuneError;
use crate::race::{self, Tally};
use crate::spec::{Bound, Objective, TuneSpec};
use agv_matrix::case::Case;
use agv_matrix::engine::Engine;
use agv_matrix::keys;
use agv_matrix::ledger::Status;
use agv_matrix::planning::design_cases;
use agv_matrix::runner::{failed_criteria, Evaluator, KeepTrajectories, RecordSource};
use agv_matrix::{MatrixError, Spec};
use cmaes::{CMAESOptions, DVector};
use rayon::prelude::*;
use serde::Serialize;
use std::path::Path;

/// One evaluation: a point and how the matrix did with it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Evaluation {
    /// The searched keys' values, in the bounds' order; tune.json writes them as an object by scenario key.
    #[serde(serialize_with = "by_key")]
    pub point: Vec<(String, f64)>,
    /// Cases of the matrix that ran: all of them, unless the race dropped the point (`raced`).
    pub cases: usize,
    /// Share of them that pass.
    pub pass_rate: f64,
    /// The largest final goal distance (m); a case that did not run to the end counts as infinite.
    pub worst_final_goal_distance: f64,
    /// The longest mission time (s, the `mission_time` metric); a case that did not run counts as infinite.
    pub worst_mission_time: f64,
    /// The objective CMA-ES minimised; for a point the race dropped, the lowest it could still have reached,
    /// no better than the incumbent's.
    pub objective: f64,
    /// True when the race dropped the point before its last case (`[tune] race`; see [`crate::race`]).
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub raced: bool,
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

/// What a raced candidate must beat: the incumbent's objective and failed cases.
#[derive(Clone, Copy)]
struct Incumbent {
    objective: f64,
    failures: usize,
}

impl Incumbent {
    fn of(evaluation: &Evaluation) -> Self {
        let failures = ((1.0 - evaluation.pass_rate) * evaluation.cases as f64).round() as usize;
        Incumbent { objective: evaluation.objective, failures }
    }
}

/// Where an evaluation runs: the engine, the ledger at `ledger` in the tune's folder `out`, and the threads.
struct Runner<'a> {
    objective: Objective,
    /// The race's confidence: below 1, a pass-rate candidate is also dropped on its chance to match.
    confidence: f64,
    engine: &'a dyn Engine,
    ledger: &'a Path,
    out: &'a Path,
    pool: &'a rayon::ThreadPool,
    /// Where the cases run when not here (`agv tune --remote`).
    remote: Option<&'a dyn RecordSource>,
}

impl Runner<'_> {
    /// Runs the matrix `spec` with `point` set on its base, scored by the objective. With `incumbent` (when
    /// racing), the cases run in the race's batches and the point is dropped once it cannot beat it; without
    /// it, every case runs.
    fn evaluate(
        &self,
        spec: &Spec,
        point: &[(String, f64)],
        incumbent: Option<Incumbent>,
    ) -> Result<Evaluation, MatrixError> {
        let mut spec = spec.for_engine(self.engine);
        for (key, value) in point {
            keys::set(&mut spec.base, key, toml::Value::Float(*value))?;
        }
        let evaluator =
            Evaluator::new(&spec, self.engine, self.ledger, KeepTrajectories::None, self.out)?.with_remote(self.remote);
        let cases: Vec<Case> = design_cases(&spec)?.collect::<Result<_, _>>()?;
        evaluator.progress().add(cases.len() as u64);
        let (order, ends) = match incumbent {
            Some(_) => (race::order(cases.len()), race::batch_ends(cases.len())),
            None => ((0..cases.len()).collect(), vec![cases.len()]),
        };
        let mut tally = Tally::default();
        let mut start = 0;
        for end in ends {
            let batch = &order[start..end];
            let outcomes = self.pool.install(|| {
                batch.par_iter().map(|&i| outcome(&spec, &evaluator, &cases[i])).collect::<Result<Vec<_>, _>>()
            })?;
            for (pass, distance, mission) in outcomes {
                tally.add(pass, distance, mission);
            }
            start = end;
            let bound = tally.bound(self.objective, cases.len());
            if end < cases.len() && incumbent.is_some_and(|best| self.drops(&tally, bound, cases.len(), best)) {
                return Ok(self.evaluation(point, &tally, bound, true));
            }
        }
        Ok(self.evaluation(point, &tally, tally.objective(self.objective), false))
    }

    /// True when a candidate with `tally` of `total` cases (its objective at least `bound`) cannot beat `best`:
    /// certainly, or, for the pass-rate objective below confidence 1, at the race's confidence.
    fn drops(&self, tally: &Tally, bound: f64, total: usize, best: Incumbent) -> bool {
        let failed = tally.cases - tally.passed;
        let chance = || race::chance_to_match(failed, tally.cases, total, best.failures);
        let unlikely = self.objective == Objective::PassRate && self.confidence < 1.0;
        bound >= best.objective || (unlikely && chance() < 1.0 - self.confidence)
    }

    fn evaluation(&self, point: &[(String, f64)], tally: &Tally, objective: f64, raced: bool) -> Evaluation {
        Evaluation {
            point: point.to_vec(),
            cases: tally.cases,
            pass_rate: tally.passed as f64 / tally.cases.max(1) as f64,
            worst_final_goal_distance: tally.worst_distance,
            worst_mission_time: tally.worst_mission,
            objective,
            raced,
        }
    }
}

/// The best evaluation of every case among `history`, the given gains' `paper` when none beats it; ties go to
/// the earliest. A raced point's objective is a bound no better than the incumbent's then, so it is left out:
/// the incumbent of a race and the tune's best are this one.
fn best_so_far<'a>(paper: &'a Evaluation, history: &'a [Evaluation]) -> &'a Evaluation {
    let full = history.iter().filter(|e| !e.raced);
    full.fold(paper, |best, e| if e.objective < best.objective { e } else { best })
}

/// One case's record, from the ledger or run now: whether it passes, its final goal distance and mission time
/// (infinite for a case that did not run to the end).
fn outcome(spec: &Spec, evaluator: &Evaluator, case: &Case) -> Result<(bool, f64, f64), MatrixError> {
    let record = evaluator.evaluate(case)?;
    let (distance, mission) = match (&record.status, &record.metrics) {
        (Status::Ok, Some(m)) => (m.final_goal_distance, m.mission_time),
        _ => (f64::INFINITY, f64::INFINITY),
    };
    Ok((failed_criteria(spec, &record).is_empty(), distance, mission))
}

/// The point of unit coordinates `z` (clipped into the cube) and the squared distance clipped away.
fn point_of(bounds: &[Bound], z: &DVector<f64>) -> (Vec<(String, f64)>, f64) {
    let outside: f64 = z.iter().map(|v| (v - v.clamp(0.0, 1.0)).powi(2)).sum();
    (bounds.iter().zip(z.iter()).map(|(b, v)| (b.key.clone(), b.at(*v))).collect(), outside)
}

/// Where a tune's cases run: on `engine` here, or (`remote`) on the workers of a scheduler, which make the same
/// records; `jobs` threads (0: one per core), each with one case in flight.
pub struct Workers<'a> {
    /// The engine the cases' hashes are for, and that runs them when there is no `remote`.
    pub engine: &'a dyn Engine,
    /// Threads, so cases in flight.
    pub jobs: usize,
    /// The scheduler that runs the cases instead (`python -m agv_matrix tune`).
    pub remote: Option<&'a dyn RecordSource>,
}

/// Tunes: the given gains first, then CMA-ES for `budget` evaluations from them, then the best and the given
/// gains on the held-out matrix. `on_evaluation` sees each evaluation as it ends (for a progress display). The
/// result does not depend on where the cases ran, nor on the number of threads.
pub fn tune(
    spec: &TuneSpec,
    workers: Workers,
    out: &Path,
    on_evaluation: &mut dyn FnMut(&Evaluation),
) -> Result<TuneReport, TuneError> {
    let Workers { engine, jobs, remote } = workers;
    std::fs::create_dir_all(out).map_err(MatrixError::io(out.display()))?;
    let ledger = out.join("results.jsonl");
    let pool = rayon::ThreadPoolBuilder::new().num_threads(jobs).build().map_err(MatrixError::from)?;
    let given: Vec<(String, f64)> = spec.bounds.iter().map(|b| b.key.clone()).zip(spec.given()?).collect();
    let runner = Runner {
        objective: spec.objective,
        confidence: spec.race_confidence,
        engine,
        ledger: &ledger,
        out,
        pool: &pool,
        remote,
    };
    let paper = runner.evaluate(&spec.matrix, &given, None)?;
    let mut history: Vec<Evaluation> = Vec::new();
    let mut failure: Option<MatrixError> = None;
    let start: Vec<f64> = spec.bounds.iter().zip(&given).map(|(b, (_, v))| b.unit(*v).clamp(0.05, 0.95)).collect();
    let objective = |z: &DVector<f64>| -> f64 {
        if failure.is_some() || history.len() >= spec.budget {
            return f64::MAX;
        }
        let (point, outside) = point_of(&spec.bounds, z);
        let incumbent = Incumbent::of(best_so_far(&paper, &history));
        match runner.evaluate(&spec.matrix, &point, spec.race.then_some(incumbent)) {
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
    let tuned = best_so_far(&paper, &history).clone();
    let holdout = match &spec.holdout {
        Some(held) => Some((runner.evaluate(held, &given, None)?, runner.evaluate(held, &tuned.point, None)?)),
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
