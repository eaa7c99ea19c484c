//! The matrix as three steps that any scheduler can drive (a Dask cluster, a SLURM job array, GNU parallel):
//! `plan` lists the cases still to run as JSON lines, `run` turns case lines into ledger lines, `report` turns
//! a folder's spec and ledger into the report. `agv matrix SPEC --out DIR` is the same steps on one machine.

use super::boundary;
use super::case::{self, Case, VERSION};
use super::criteria::Criteria;
use super::engine::Engine;
use super::error::MatrixError;
use super::ledger::{Ledger, Record};
use super::planning::{cases_of, design_cases, held_design};
use super::report;
use super::runner::execute;
use super::spec::Spec;
use agv_sim::Scenario;
use serde::{Deserialize, Serialize};
use std::collections::HashSet;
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
    /// The criteria to stop it on once one is broken for good (a `stop_early` spec's, as `agv tune --remote`
    /// plans them); absent: it runs whole.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stop_on: Option<Vec<(String, f64)>>,
}

impl PlannedCase {
    /// The line of `case`, to run whole.
    pub fn of(case: &Case) -> Self {
        PlannedCase { id: case.id.clone(), hash: case.hash.clone(), scenario: case.scenario.clone(), stop_on: None }
    }

    /// The line of a case of `spec` (for its engine: [`Spec::for_engine`]), stopped early when the spec says so.
    pub fn of_spec_case(spec: &Spec, case: &Case) -> Self {
        PlannedCase { stop_on: spec.stop_early.then(|| spec.criteria.0.clone()), ..PlannedCase::of(case) }
    }
}

/// A case read from a plan line, with the criteria it stops on, if any.
pub type CaseLine = (Case, Option<Criteria>);

/// The record of `case` in `ledger`, none when it lacks it.
fn known_in(ledger: &Mutex<Ledger>) -> impl Fn(&Case) -> Result<Option<Record>, MatrixError> + Sync + '_ {
    |case| Ok(ledger.lock().expect("ledger lock").get(&case.hash)?)
}

/// Hands the cases of `spec` still to run given `ledger` (none: an empty one) to `take`, in order: the design's
/// missing cases; once the design is complete, the boundary search's next round (one step of every unfinished
/// cell). `design` is [`held_design`]'s. Returns how many it handed over: none when the matrix is complete.
pub fn each_pending(
    spec: &Spec,
    design: Option<&[Case]>,
    ledger: Option<&Mutex<Ledger>>,
    take: &mut dyn FnMut(&Case) -> Result<(), MatrixError>,
) -> Result<usize, MatrixError> {
    let known = |case: &Case| ledger.is_some_and(|l| l.lock().expect("ledger lock").contains(&case.hash));
    let mut handed = 0;
    let Some(design) = design else {
        for case in design_cases(spec)? {
            let case = case?;
            if !known(&case) {
                take(&case)?;
                handed += 1;
            }
        }
        return Ok(handed);
    };
    for case in design.iter().filter(|c| !known(c)) {
        take(case)?;
        handed += 1;
    }
    if handed > 0 {
        return Ok(handed);
    }
    let Some(ledger) = ledger else { return Ok(0) };
    for case in boundary::pending(spec, design, &known_in(ledger))? {
        take(&case)?;
        handed += 1;
    }
    Ok(handed)
}

/// Writes the cases of `spec` still to run as JSON lines (see [`each_pending`]), given the ledger at `ledger`
/// (none: every case). The design streams through case by case and only the ledger's index is held, unless a
/// boundary search needs the design whole. Returns how many cases it wrote.
pub fn write_pending(spec: &Spec, ledger: Option<&Path>, out: &mut impl Write) -> Result<usize, MatrixError> {
    if spec.stop_early {
        return Err(MatrixError::input(
            "stop_early",
            "is for agv matrix SPEC and agv tune: cases planned for agv matrix run run whole",
        ));
    }
    let ledger = ledger.map(Ledger::open).transpose()?.map(Mutex::new);
    let design = held_design(spec)?;
    let written = each_pending(spec, design.as_deref(), ledger.as_ref(), &mut |case| {
        write_line(case, out).map_err(MatrixError::io("writing the cases"))
    })?;
    out.flush().map_err(MatrixError::io("writing the cases"))?;
    Ok(written)
}

/// Writes `case` as a JSON line.
fn write_line(case: &Case, out: &mut impl Write) -> std::io::Result<()> {
    // A planned case is plain data: serde_json's writer fails only as its output does.
    serde_json::to_writer(&mut *out, &PlannedCase::of(case))?;
    writeln!(out)
}

/// The case of one plan line, checked against this program's hash for the engine of `engine_tag`: a plan made
/// by another `agv` version, for another engine, or with an edited scenario is refused, naming the case,
/// rather than run under the wrong key.
fn case_of(line: &str, number: usize, engine_tag: &str) -> Result<CaseLine, MatrixError> {
    let planned: PlannedCase =
        serde_json::from_str(line).map_err(|e| MatrixError::input(format!("case line {number}"), e.to_string()))?;
    let stop_on = planned.stop_on.map(Criteria);
    let tag = crate::spec::engine_tag(engine_tag, stop_on.is_some());
    let hash = case::hash(&planned.scenario, &tag);
    if hash != planned.hash {
        return Err(MatrixError::input(
            format!("case {} (line {number})", planned.id),
            format!(
                "its hash is {} but this agv {VERSION} computes {hash}: the plan was made by another agv version or \
                 for another engine, or its scenario was changed",
                planned.hash
            ),
        ));
    }
    Ok((Case { id: planned.id, assignments: Vec::new(), scenario: planned.scenario, hash }, stop_on))
}

/// The cases of plan lines, read and checked one at a time as they are taken (see [`case_of`]).
pub fn case_lines<'a>(
    input: impl BufRead + 'a,
    engine_tag: &'a str,
) -> impl Iterator<Item = Result<CaseLine, MatrixError>> + 'a {
    input.lines().enumerate().filter_map(move |(n, line)| match line {
        Err(e) => Some(Err(MatrixError::io("reading the cases")(e))),
        Ok(line) if line.trim().is_empty() => None,
        Ok(line) => Some(case_of(&line, n + 1, engine_tag)),
    })
}

/// Reads every case line at once (see [`case_lines`]).
pub fn read_cases(input: impl BufRead, engine_tag: &str) -> Result<Vec<CaseLine>, MatrixError> {
    case_lines(input, engine_tag).collect()
}

/// Cases read ahead per thread: enough that a thread never waits for the reader on cases of a millisecond,
/// few enough that memory stays flat (a case line is a few kB).
const QUEUED_PER_JOB: usize = 64;

/// Runs `cases` on `engine` on `jobs` threads (0: one per core) as they arrive, writing one ledger line per
/// case to `out` as each finishes (order of finishing); a case that fails or diverges is a line too. At most
/// [`QUEUED_PER_JOB`] cases a thread wait between the reader and the threads, so memory does not grow with the
/// number of cases. A
/// bad case line stops the reading: the cases before it still finish and are written, then it is refused.
pub fn run_cases(
    cases: impl Iterator<Item = Result<CaseLine, MatrixError>>,
    engine: &dyn Engine,
    jobs: usize,
    out: &mut (impl Write + Send),
) -> Result<usize, MatrixError> {
    let jobs = if jobs == 0 { std::thread::available_parallelism().map_or(1, |n| n.get()) } else { jobs };
    let (send, receive) = std::sync::mpsc::sync_channel::<CaseLine>(QUEUED_PER_JOB * jobs);
    let receive = Mutex::new(receive);
    let out = Mutex::new(out);
    let mut failure = None::<MatrixError>;
    let mut done = 0;
    std::thread::scope(|scope| {
        let workers: Vec<_> = (0..jobs)
            .map(|_| {
                scope.spawn(|| -> Result<usize, MatrixError> {
                    let mut ran = 0;
                    loop {
                        // The queue's lock is held for the receiving only, not through the case.
                        let next = receive.lock().expect("queue lock").recv();
                        let Ok((case, stop_on)) = next else { break };
                        let (record, _) = execute(&case, engine, stop_on.as_ref());
                        let line = serde_json::to_string(&record).map_err(MatrixError::io("a result"))?;
                        let mut out = out.lock().expect("output lock");
                        writeln!(out, "{line}")
                            .and_then(|()| out.flush())
                            .map_err(MatrixError::io("writing a result"))?;
                        ran += 1;
                    }
                    Ok(ran)
                })
            })
            .collect();
        for case in cases {
            match case {
                Ok(case) => {
                    // A send fails only when every worker stopped on a write error, which they report.
                    if send.send(case).is_err() {
                        break;
                    }
                }
                Err(e) => {
                    failure = Some(e);
                    break;
                }
            }
        }
        drop(send);
        for worker in workers {
            match worker.join().expect("a worker panicked outside a case") {
                Ok(ran) => done += ran,
                Err(e) => failure = Some(e),
            }
        }
    });
    match failure {
        Some(e) => Err(e),
        None => Ok(done),
    }
}

/// A matrix folder whose ledger holds every case: its spec (and text), its design, the ledger.
struct Finished {
    text: String,
    spec: Spec,
    design: Option<Vec<Case>>,
    ledger: Mutex<Ledger>,
}

impl Finished {
    /// Opens `dir`, refusing a folder whose ledger still lacks cases.
    fn open(dir: &Path) -> Result<Finished, MatrixError> {
        let spec_path = dir.join("spec.toml");
        let text =
            std::fs::read_to_string(&spec_path).map_err(|e| MatrixError::input(spec_path.display(), e.to_string()))?;
        let spec = Spec::from_toml(&text).map_err(|e| e.in_part(spec_path.display().to_string()))?;
        let ledger = Mutex::new(Ledger::open(&dir.join("results.jsonl"))?);
        let design = held_design(&spec)?;
        let mut first = None;
        let still = each_pending(&spec, design.as_deref(), Some(&ledger), &mut |case| {
            first.get_or_insert_with(|| case.id.clone());
            Ok(())
        })?;
        if let Some(first) = first {
            return Err(MatrixError::input(
                dir.display(),
                format!("{still} cases are not in the ledger yet (the first: {first}); `agv matrix plan` lists them"),
            ));
        }
        Ok(Finished { text, spec, design, ledger })
    }

    /// The ledger's record of `case`, which a finished matrix has.
    fn record(&self, case: &Case) -> Result<Record, MatrixError> {
        known_in(&self.ledger)(case)?.ok_or_else(|| MatrixError::MissingCase(case.id.clone()))
    }

    /// The boundary search, replayed from the ledger.
    fn boundary(&self, lookup: &boundary::Evaluate) -> Result<Vec<boundary::CellBoundary>, MatrixError> {
        match &self.design {
            Some(design) => boundary::search(&self.spec, design, lookup),
            None => Ok(Vec::new()),
        }
    }
}

/// Writes the report of the matrix in `dir` from its `spec.toml` and `results.jsonl`, report.html holding at most
/// `page_rows` cases ([`report::PAGE_ROWS`] by default); refuses when the ledger still lacks cases (run `plan`
/// and `run` until `plan` prints nothing).
pub fn report_dir(dir: &Path, page_rows: usize) -> Result<(), MatrixError> {
    let finished = Finished::open(dir)?;
    let lookup = |case: &Case| finished.record(case);
    let boundary = finished.boundary(&lookup)?;
    let cases = cases_of(&finished.spec, finished.design.as_deref())?;
    report::write(dir, &finished.spec, &finished.text, cases, &boundary, &lookup, page_rows)
}

/// The scenario file (TOML, with the command that runs it) of case `id` of the finished matrix in `dir`, a
/// design case or a boundary search's, as the report writes it for the failing ones.
pub fn case_scenario(dir: &Path, id: &str) -> Result<String, MatrixError> {
    let finished = Finished::open(dir)?;
    for case in cases_of(&finished.spec, finished.design.as_deref())? {
        let case = case?;
        if case.id == id {
            return report::scenario_text(&case);
        }
    }
    let lookup = |case: &Case| finished.record(case);
    let boundary = finished.boundary(&lookup)?;
    match boundary.iter().flat_map(|b| &b.cases).find(|c| c.id == id) {
        Some(case) => report::scenario_text(case),
        None => Err(MatrixError::input(dir.display(), format!("the matrix has no case {id}"))),
    }
}

/// Appends the ledger lines of `input` (what `agv matrix run` printed, here or on a worker) to the ledger of
/// the matrix in `dir`, each case once: a line whose case is recorded already is left out. Returns how many
/// were appended. A line that is not a ledger line of this agv version is refused, naming it, before any line
/// is written, so that the ledger stays one implementation's.
pub fn record(dir: &Path, input: impl BufRead) -> Result<usize, MatrixError> {
    let path = dir.join("results.jsonl");
    if !dir.join("spec.toml").exists() {
        return Err(MatrixError::input(dir.display(), "holds no matrix: run `agv matrix plan SPEC --out DIR` first"));
    }
    let mut ledger = Ledger::open(&path)?;
    let mut fresh = Vec::new();
    let mut seen = HashSet::new();
    for (n, line) in input.lines().enumerate() {
        let line = line.map_err(|e| MatrixError::input(format!("result line {}", n + 1), e.to_string()))?;
        if line.trim().is_empty() {
            continue;
        }
        let record: Record = serde_json::from_str(&line)
            .map_err(|e| MatrixError::input(format!("result line {}", n + 1), format!("not a ledger line: {e}")))?;
        if record.version != VERSION {
            return Err(MatrixError::input(
                format!("result line {}", n + 1),
                format!("case {} was run by agv {}, this is agv {VERSION}", record.id, record.version),
            ));
        }
        if !ledger.contains(&record.hash) && seen.insert(record.hash.clone()) {
            fresh.push(record);
        }
    }
    for record in &fresh {
        ledger.append(record)?;
    }
    Ok(fresh.len())
}
