//! `agv tune`: the tune spec read, the search run with a line per evaluation, its files written.

use crate::args::TuneArgs;
use crate::exit::Failure;
use crate::matrix::load_engine;
use agv_matrix::remote::LineSource;
use agv_tune::search::Workers;
use agv_tune::summary::Progress;
use agv_tune::{files, Evaluation, TuneError, TuneSpec};

/// Reads the spec, tunes, writes tune.json, tuned.toml, report.html and convergence.png.
pub fn tune(args: &TuneArgs) -> Result<(), Failure> {
    let text = crate::input::read(&args.spec)?;
    let mut spec = TuneSpec::from_toml(&text).map_err(|e| Failure::input(format!("{}: {e}", args.spec.display())))?;
    spec.budget = args.budget.map_or(spec.budget, |b| b as usize);
    let engine = load_engine(&args.engine, &spec.matrix.controller_fmu)?;
    let mut progress = Progress::new(spec.budget);
    let mut on_evaluation = |e: &Evaluation| eprintln!("{}", progress.line(e));
    let failed = |e: TuneError| if e.is_input() { Failure::input(e.to_string()) } else { Failure::run(e.to_string()) };
    let remote = args.remote.then(|| LineSource::new(std::io::stdout(), std::io::BufReader::new(std::io::stdin())));
    let workers = Workers { engine: engine.as_ref(), jobs: args.jobs, remote: remote.as_ref().map(|r| r as _) };
    let report = agv_tune::tune(&spec, workers, &args.out, &mut on_evaluation).map_err(failed)?;
    files::write(&args.out, &spec, &report).map_err(|e| Failure::run(e.to_string()))?;
    // With --remote, stdout carries the cases.
    let say = |line: String| if args.remote { eprintln!("{line}") } else { println!("{line}") };
    for line in report.summary_lines() {
        say(line);
    }
    say(format!("wrote {}", args.out.display()));
    Ok(())
}
