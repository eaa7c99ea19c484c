//! Running cases: each one on the engine (native in process, or through the FMUs), in parallel with rayon, each result
//! appended to the ledger as it finishes; cases already in the ledger are not run again.

use super::case::Case;
use super::criteria::Criteria;
use super::engine::Engine;
use super::ledger::{Ledger, Record, Status};
use super::progress::Progress;
use super::spec::Spec;
use crate::error::MatrixError;
use agv_sim::log;
use agv_sim::Metrics;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::Instant;

/// Which case trajectories to write to DIR/trajectories/ID.csv.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum KeepTrajectories {
    /// None (the default).
    #[default]
    None,
    /// Those of cases that do not pass.
    Failing,
    /// Every case's.
    All,
}

/// The criteria that a record fails: its status when it did not run to the end, else the criteria's names.
pub fn failed_criteria(spec: &Spec, record: &Record) -> Vec<String> {
    match (&record.status, &record.metrics) {
        (Status::Ok, Some(metrics)) => spec.criteria.failed(metrics),
        (status, _) => vec![status.as_str().to_string()],
    }
}

/// Runs one case on `engine`, stopped early once it breaks one of `stop_on` (if given) for good: its record,
/// and the run when there was one.
pub fn execute(case: &Case, engine: &dyn Engine, stop_on: Option<&Criteria>) -> (Record, Option<agv_sim::Run>) {
    let start = Instant::now();
    let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| match stop_on {
        Some(criteria) => engine.run_watched(&case.scenario, &mut |row| criteria.broken_at(row)),
        None => engine.run(&case.scenario),
    }));
    let wall = start.elapsed().as_secs_f64();
    let record = |status, message: String, metrics| {
        Record::new(case.hash.clone(), case.id.clone(), status, message, metrics, wall)
    };
    match outcome {
        Err(panic) => {
            let text = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_default();
            (record(Status::Diverged, format!("the simulation panicked: {text}"), None), None)
        }
        Ok(Err(refusal)) => (record(Status::Refused, refusal.to_string(), None), None),
        Ok(Ok(run)) => match (&run.diverged, &run.stopped) {
            (Some(why), _) => (record(Status::Diverged, why.clone(), None), Some(run)),
            (None, Some(why)) => (record(Status::Stopped, why.clone(), None), Some(run)),
            (None, None) => (record(Status::Ok, String::new(), Some(Metrics::of(&run))), Some(run)),
        },
    }
}

/// Where the cases the ledger lacks run when not on this process's engine: a scheduler that hands each case to a
/// worker (`agv matrix run` there) and returns its record (`agv tune --remote`). Called from many threads at
/// once, one case each.
pub trait RecordSource: Sync {
    /// The record of `case` of `spec` (whose `stop_early` it must honour), as a worker made it.
    fn record(&self, spec: &Spec, case: &Case) -> Result<Record, MatrixError>;
}

/// `record` if it is `case`'s: a worker that answered for another case is refused, naming both.
fn checked(case: &Case, record: Record) -> Result<Record, MatrixError> {
    if record.hash != case.hash {
        return Err(MatrixError::input(
            format!("the record of case {}", case.id),
            format!("its hash is {}, the case's {}", record.hash, case.hash),
        ));
    }
    Ok(record)
}

/// What a run shares between its threads: the ledger (the records known so far) and the progress.
pub struct Evaluator<'a> {
    spec: &'a Spec,
    engine: &'a dyn Engine,
    /// Runs the cases elsewhere instead of on `engine`, when set.
    remote: Option<&'a dyn RecordSource>,
    ledger: Mutex<Ledger>,
    progress: Progress,
    trajectories: Option<(PathBuf, KeepTrajectories)>,
    /// Write each kept trajectory as MCAP beside its CSV.
    mcap: bool,
}

impl<'a> Evaluator<'a> {
    /// An evaluator that knows the records of the ledger at `ledger` and appends to it.
    pub fn new(
        spec: &'a Spec,
        engine: &'a dyn Engine,
        ledger: &Path,
        keep: KeepTrajectories,
        out: &Path,
    ) -> Result<Self, MatrixError> {
        let trajectories = (keep != KeepTrajectories::None).then(|| (out.join("trajectories"), keep));
        if let Some((dir, _)) = &trajectories {
            std::fs::create_dir_all(dir).map_err(MatrixError::io(dir.display()))?;
        }
        Ok(Evaluator {
            spec,
            engine,
            ledger: Mutex::new(Ledger::open(ledger)?),
            progress: Progress::new(0),
            trajectories,
            mcap: false,
            remote: None,
        })
    }

    /// The evaluator, getting the records the ledger lacks from `remote` rather than running them here.
    pub fn with_remote(self, remote: Option<&'a dyn RecordSource>) -> Self {
        Evaluator { remote, ..self }
    }

    /// The evaluator, writing each kept trajectory as an MCAP file too (`ID.mcap` beside `ID.csv`) when `mcap`.
    pub fn with_mcap(self, mcap: bool) -> Self {
        Evaluator { mcap, ..self }
    }

    /// The progress display.
    pub fn progress(&self) -> &Progress {
        &self.progress
    }

    /// True when the ledger already holds `case`.
    pub fn knows(&self, case: &Case) -> bool {
        self.ledger.lock().expect("ledger lock").contains(&case.hash)
    }

    /// The record of `case`: from the ledger, or run now and appended to it.
    pub fn evaluate(&self, case: &Case) -> Result<Record, MatrixError> {
        if let Some(record) = self.ledger.lock().expect("ledger lock").get(&case.hash)? {
            return Ok(record);
        }
        let (record, run) = match self.remote {
            Some(remote) => (checked(case, remote.record(self.spec, case)?)?, None),
            None => execute(case, self.engine, self.spec.stop_early.then_some(&self.spec.criteria)),
        };
        let failing = !failed_criteria(self.spec, &record).is_empty();
        if let (Some((dir, keep)), Some(run)) = (&self.trajectories, &run) {
            if *keep == KeepTrajectories::All || failing {
                let file = dir.join(format!("{}.csv", case.id));
                std::fs::write(&file, log::csv(run)).map_err(MatrixError::io(file.display()))?;
                if self.mcap {
                    let file = dir.join(format!("{}.mcap", case.id));
                    agv_sim::foxglove::write(&file, run).map_err(MatrixError::io(file.display()))?;
                }
            }
        }
        self.ledger.lock().expect("ledger lock").append(&record)?;
        self.progress.finished(failing);
        Ok(record)
    }

    /// Ends the progress display.
    pub fn finish(&self) {
        self.progress.finish();
    }
}
