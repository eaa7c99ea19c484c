//! `agv matrix SPEC --out DIR` on one machine: plan the cases, run those the ledger lacks, search the
//! boundary, write the report. Run it again and it resumes; a different spec in the same folder is refused.

use super::boundary;
use super::case::Case;
use super::engine::Engine;
use super::planning::{cases_of, held_design};
use super::report;
use super::runner::{Evaluator, KeepTrajectories};
use super::spec::Spec;
use crate::error::MatrixError;
use rayon::prelude::*;
use std::path::PathBuf;

/// How to run a matrix.
#[derive(Clone, Debug)]
pub struct Options {
    /// The output folder.
    pub out: PathBuf,
    /// Worker threads (0: one per core).
    pub jobs: usize,
    /// Run in a folder that holds another spec's results.
    pub force: bool,
    /// Which trajectories to keep.
    pub keep: KeepTrajectories,
    /// Write each kept trajectory as an MCAP file too (DIR/trajectories/ID.mcap, for Foxglove).
    pub mcap: bool,
}

/// Makes the folder `dir` and records the spec in it; refuses a folder of another spec unless `force`.
pub fn prepare(dir: &std::path::Path, force: bool, spec_text: &str) -> Result<(), MatrixError> {
    std::fs::create_dir_all(dir).map_err(MatrixError::io(dir.display()))?;
    let recorded = dir.join("spec.toml");
    if let Ok(previous) = std::fs::read_to_string(&recorded) {
        let same = toml::from_str::<toml::Table>(&previous).ok() == toml::from_str::<toml::Table>(spec_text).ok();
        if !same && !force {
            return Err(MatrixError::input(
                dir.display(),
                format!(
                    "holds the results of another spec ({}): use another --out, or --force to run this spec there",
                    recorded.display()
                ),
            ));
        }
    }
    std::fs::write(&recorded, spec_text).map_err(MatrixError::io(recorded.display()))
}

/// About how many cases the boundary search runs (for the progress bar; those in the ledger are not run).
fn boundary_estimate(spec: &Spec, design: Option<&[Case]>) -> usize {
    let (Some(b), Some(design)) = (&spec.boundary, design) else { return 0 };
    let probes = boundary::cells(b, design).len() * (2 + ((b.hi - b.lo) / b.tolerance).log2().ceil() as usize);
    probes * spec.replicates.count
}

/// Wall time (s) of one physics step and of one ideal-plant sample as measured by `cargo xtask bench` on this
/// project's 2-core machine (1.41 us and about 2 us): what the estimate before a run assumes.
const PHYSICS_STEP_SECONDS: f64 = 1.41e-6;
const IDEAL_SAMPLE_SECONDS: f64 = 2e-6;

/// About how long (s) `case` takes on one thread, from its simulated time and its plant.
fn case_seconds(case: &Case) -> f64 {
    let s = &case.scenario;
    let stop = s.stop_time.unwrap_or_else(|| {
        agv_controller::SampledController::new(s.controller.clone())
            .map_or(0.0, |c| c.params().path_delay() + c.trajectory().duration() + 5.0)
    });
    match s.plant {
        agv_sim::PlantKind::Physics => stop / s.physics_plant.physics_step * PHYSICS_STEP_SECONDS,
        agv_sim::PlantKind::Ideal => stop / s.controller.sample_time * IDEAL_SAMPLE_SECONDS,
    }
}

/// "about 3 min" for `seconds`.
fn about(seconds: f64) -> String {
    match seconds {
        s if s < 90.0 => format!("about {s:.0} s"),
        s if s < 5400.0 => format!("about {:.0} min", s / 60.0),
        s => format!("about {:.1} h", s / 3600.0),
    }
}

/// Runs the matrix of `spec` (whose text is `spec_text`) as `options` say, and writes its report. The design
/// streams through twice (counting what the ledger lacks, then running it) and once more for the report, made
/// case by case, unless a boundary search needs it whole; records are read back from the ledger.
pub fn run_matrix(spec: &Spec, spec_text: &str, options: &Options, engine: &dyn Engine) -> Result<(), MatrixError> {
    let spec = &spec.for_engine(engine);
    let design = held_design(spec)?;
    prepare(&options.out, options.force, spec_text)?;
    let ledger = options.out.join("results.jsonl");
    let evaluator = Evaluator::new(spec, engine, &ledger, options.keep, &options.out)?.with_mcap(options.mcap);
    let (mut total, mut missing, mut first) = (0usize, 0usize, None);
    for case in cases_of(spec, design.as_deref())? {
        let case = case?;
        total += 1;
        if !evaluator.knows(&case) {
            missing += 1;
            first.get_or_insert_with(|| case_seconds(&case));
        }
    }
    evaluator.progress().add((missing + boundary_estimate(spec, design.as_deref())) as u64);
    let pool = rayon::ThreadPoolBuilder::new().num_threads(options.jobs).build()?;
    // The first case to run stands for all: designs vary parameters, rarely the simulated time.
    let estimate = first.unwrap_or(0.0) * missing as f64;
    eprintln!(
        "agv matrix: {total} cases, {missing} to run ({} on {} threads){}",
        about(estimate / pool.current_num_threads() as f64),
        pool.current_num_threads(),
        if spec.boundary.is_some() { ", then the boundary search" } else { "" }
    );
    let evaluate = |case: &Case| evaluator.evaluate(case);
    let boundary = pool.install(|| -> Result<_, MatrixError> {
        cases_of(spec, design.as_deref())?.par_bridge().try_for_each(|case| evaluate(&case?).map(|_| ()))?;
        match &design {
            Some(design) => boundary::search(spec, design, &evaluate),
            None => Ok(Vec::new()),
        }
    })?;
    evaluator.finish();
    let cases = cases_of(spec, design.as_deref())?;
    report::write(&options.out, spec, spec_text, cases, &boundary, &evaluate, report::PAGE_ROWS)?;
    eprintln!("agv matrix: wrote {}", options.out.display());
    Ok(())
}
