//! The matrix as three steps that any scheduler can drive (a Dask cluster, a SLURM job array, GNU parallel):
//! `plan` lists the cases still to run as JSON lines, `run` turns case lines into ledger lines, `report` turns
//! a folder's spec and ledger into the report. `agv matrix SPEC --out DIR` is the same steps on one machine.

use super::boundary;
use super::case::{self, Case, VERSION};
use super::driver::{plan, MatrixError};
use super::engine::Engine;
use super::ledger::{self, Record};
use super::report;
use super::runner::execute;
use super::spec::Spec;
use agv_sim::Scenario;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::io::{BufRead, Write};
use std::path::Path;
use std::sync::Mutex;

/// One line of `agv matrix plan`: a case as a scheduler hands it to `agv matrix run`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlannedCase {
    /// The case's id (`c0042`, `b003-05`).
    pub id: String,
    /// Its content hash: the ledger's key.
    pub hash: String,
    /// The whole scenario it runs.
    pub scenario: Scenario,
}

impl PlannedCase {
    /// The line of `case`.
    pub fn of(case: &Case) -> Self {
        PlannedCase { id: case.id.clone(), hash: case.hash.clone(), scenario: case.scenario.clone() }
    }
}

/// The cases of `spec` still to run given the ledger's records `known`: the design's missing cases; once the
/// design is complete, the boundary search's next round (one step of every unfinished cell). Empty when the
/// matrix is complete.
pub fn pending(spec: &Spec, known: &HashMap<String, Record>) -> Result<Vec<Case>, String> {
    let design = plan(spec)?;
    let missing: Vec<Case> = design.iter().filter(|c| !known.contains_key(&c.hash)).cloned().collect();
    if !missing.is_empty() {
        return Ok(missing);
    }
    boundary::pending(spec, &design, known)
}

/// Writes each case of `cases` as a JSON line.
pub fn write_plan(cases: &[Case], out: &mut impl Write) -> Result<(), String> {
    for case in cases {
        let line = serde_json::to_string(&PlannedCase::of(case)).map_err(|e| e.to_string())?;
        writeln!(out, "{line}").map_err(|e| e.to_string())?;
    }
    out.flush().map_err(|e| e.to_string())
}

/// Reads case lines, checking each hash against this program's for the engine of `engine_tag`: a plan made by
/// another `agv` version, for another engine, or with an edited scenario is refused, naming the case, rather
/// than run under the wrong key.
pub fn read_cases(input: impl BufRead, engine_tag: &str) -> Result<Vec<Case>, MatrixError> {
    let mut cases = Vec::new();
    for (n, line) in input.lines().enumerate() {
        let line = line.map_err(|e| MatrixError::Run(format!("reading the cases: {e}")))?;
        if line.trim().is_empty() {
            continue;
        }
        let planned: PlannedCase =
            serde_json::from_str(&line).map_err(|e| MatrixError::Input(format!("case line {}: {e}", n + 1)))?;
        let hash = case::hash(&planned.scenario, engine_tag);
        if hash != planned.hash {
            return Err(MatrixError::Input(format!(
                "case {} (line {}): its hash is {} but this agv {VERSION} computes {hash}: the plan was made by another agv version or for another engine, or its scenario was changed",
                planned.id,
                n + 1,
                planned.hash
            )));
        }
        cases.push(Case { id: planned.id, assignments: Vec::new(), scenario: planned.scenario, hash });
    }
    Ok(cases)
}

/// Runs `cases` on `engine` on `jobs` threads (0: one per core), writing one ledger line per case to `out` as each
/// finishes (order of finishing). A case that fails or diverges is a line too.
pub fn run_cases(
    cases: &[Case],
    engine: &dyn Engine,
    jobs: usize,
    out: &mut (impl Write + Send),
) -> Result<(), MatrixError> {
    let pool =
        rayon::ThreadPoolBuilder::new().num_threads(jobs).build().map_err(|e| MatrixError::Run(e.to_string()))?;
    let out = Mutex::new(out);
    pool.install(|| {
        cases.par_iter().try_for_each(|case| {
            let (record, _) = execute(case, engine);
            let line = serde_json::to_string(&record).map_err(|e| e.to_string())?;
            let mut out = out.lock().expect("output lock");
            writeln!(out, "{line}").and_then(|()| out.flush()).map_err(|e| format!("writing a result: {e}"))
        })
    })
    .map_err(MatrixError::Run)
}

/// Writes the report of the matrix in `dir` from its `spec.toml` and `results.jsonl`; refuses when the ledger
/// still lacks cases (run `plan` and `run` until `plan` prints nothing).
pub fn report_dir(dir: &Path) -> Result<(), MatrixError> {
    let spec_path = dir.join("spec.toml");
    let text =
        std::fs::read_to_string(&spec_path).map_err(|e| MatrixError::Input(format!("{}: {e}", spec_path.display())))?;
    let spec = Spec::from_toml(&text).map_err(|e| MatrixError::Input(format!("{}: {e}", spec_path.display())))?;
    let known = ledger::load(&dir.join("results.jsonl")).map_err(MatrixError::Run)?;
    let still = pending(&spec, &known).map_err(MatrixError::Input)?;
    if !still.is_empty() {
        return Err(MatrixError::Input(format!(
            "{}: {} cases are not in the ledger yet (the first: {}); `agv matrix plan` lists them",
            dir.display(),
            still.len(),
            still[0].id
        )));
    }
    let cases = plan(&spec).map_err(MatrixError::Input)?;
    let lookup =
        |case: &Case| known.get(&case.hash).cloned().ok_or_else(|| format!("case {} is not in the ledger", case.id));
    let boundary = boundary::search(&spec, &cases, &lookup).map_err(MatrixError::Run)?;
    report::write(dir, &spec, &text, &cases, &boundary, &known).map_err(MatrixError::Run)
}
