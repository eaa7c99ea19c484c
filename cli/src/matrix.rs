//! `agv matrix`: the whole matrix on this machine, or one of its steps (plan, run, report) for a scheduler.

use crate::args::{EngineArg, EngineArgs, Keep, MatrixArgs, MatrixStep};
use crate::exit::Failure;
use agv_matrix::runner::KeepTrajectories;
use agv_matrix::spec::{DEFAULT_SPEC, PRESETS};
use agv_matrix::{driver, run_matrix, steps, Engine, NativeEngine, Options, Spec};
use std::path::Path;

/// The engine the options ask for; `controller_parameters` is the spec's `[controller_fmu]`.
pub fn load_engine(args: &EngineArgs, controller_parameters: &toml::Table) -> Result<Box<dyn Engine>, Failure> {
    if args.engine == EngineArg::Native && args.controller_fmu.is_none() {
        if !controller_parameters.is_empty() {
            return Err(Failure::input("[controller_fmu] is for --engine fmu with --controller-fmu"));
        }
        return Ok(Box::new(NativeEngine));
    }
    fmu_engine(args, controller_parameters)
}

#[cfg(feature = "fmu-engine")]
fn fmu_engine(args: &EngineArgs, controller_parameters: &toml::Table) -> Result<Box<dyn Engine>, Failure> {
    let options = agv_fmu_engine::FmuEngineOptions {
        fmu_dir: args.fmu_dir.clone(),
        fmi_version: args.fmi_version,
        controller_fmu: args.controller_fmu.clone(),
        controller_parameters: controller_parameters.clone(),
    };
    Ok(Box::new(agv_fmu_engine::FmuEngine::new(&options).map_err(|e| Failure::input(e.to_string()))?))
}

#[cfg(not(feature = "fmu-engine"))]
fn fmu_engine(_: &EngineArgs, _: &toml::Table) -> Result<Box<dyn Engine>, Failure> {
    Err(Failure::input(
        "this agv was built without the fmu engine: build it with `--features fmu-engine` (its FMI bindings need \
            libclang)",
    ))
}

/// A spec file's text and its parsed spec.
fn read_spec(file: &Path) -> Result<(String, Spec), Failure> {
    let text = crate::input::read(file)?;
    let spec = Spec::from_toml(&text).map_err(|e| Failure::input(format!("{}: {e}", file.display())))?;
    Ok((text, spec))
}

/// The spec of `file`, or the built-in default.
fn spec_or_default(file: Option<&Path>) -> Result<(String, Spec), Failure> {
    match file {
        Some(file) => read_spec(file),
        None => {
            let spec = Spec::from_toml(DEFAULT_SPEC).map_err(|e| Failure::input(format!("the default spec: {e}")))?;
            Ok((DEFAULT_SPEC.to_string(), spec))
        }
    }
}

/// `agv matrix plan`: the cases still to run, as JSON lines on stdout.
fn plan(
    spec_file: &Path,
    out: Option<&Path>,
    force: bool,
    engine: &EngineArgs,
    max_cases: usize,
) -> Result<(), Failure> {
    let (text, spec) = read_spec(spec_file)?;
    let engine = load_engine(engine, &spec.controller_fmu)?;
    let spec = Spec { max_cases, ..spec.for_engine(engine.as_ref()) };
    let ledger = out.map(|dir| dir.join("results.jsonl"));
    if let Some(dir) = out {
        driver::prepare(dir, force, &text)?;
    }
    steps::write_pending(&spec, ledger.as_deref(), &mut std::io::BufWriter::new(std::io::stdout().lock()))?;
    Ok(())
}

/// `agv matrix run`: case lines in, ledger lines out.
fn run(cases: Option<&Path>, jobs: usize, engine: &EngineArgs) -> Result<(), Failure> {
    let engine = load_engine(engine, &toml::Table::new())?;
    let input: Box<dyn std::io::BufRead> = match cases.filter(|p| p.as_os_str() != "-") {
        Some(file) => Box::new(crate::input::open(file)?),
        None => Box::new(std::io::stdin().lock()),
    };
    steps::run_cases(steps::case_lines(input, engine.tag()), engine.as_ref(), jobs, &mut std::io::stdout())?;
    Ok(())
}

fn step(step: &MatrixStep) -> Result<(), Failure> {
    match step {
        MatrixStep::Plan { spec, out, force, engine, max_cases } => {
            plan(spec, out.as_deref(), *force, engine, *max_cases)
        }
        MatrixStep::Run { cases, jobs, engine } => run(cases.as_deref(), *jobs, engine),
        MatrixStep::Record { dir, results } => {
            let appended = match results.as_deref().filter(|p| p.as_os_str() != "-") {
                Some(file) => steps::record(dir, crate::input::open(file)?),
                None => steps::record(dir, std::io::stdin().lock()),
            }?;
            eprintln!("agv matrix: recorded {appended} cases in {}", dir.join("results.jsonl").display());
            Ok(())
        }
        MatrixStep::Report { dir, page_rows } => {
            steps::report_dir(dir, *page_rows)?;
            println!("wrote {}", dir.display());
            Ok(())
        }
        MatrixStep::Verify { spec, out, jobs, force } => {
            let (text, spec) = spec_or_default(spec.as_deref())?;
            let options =
                Options { out: out.clone(), jobs: *jobs, force: *force, keep: KeepTrajectories::None, mcap: false };
            print!("{}", agv_matrix::verify::verify(&spec, &text, &options, &NativeEngine)?);
            println!("wrote {}", out.display());
            Ok(())
        }
        MatrixStep::Case { dir, id } => {
            print!("{}", steps::case_scenario(dir, id)?);
            Ok(())
        }
    }
}

/// `agv matrix [SPEC]`: every step on this machine, resumable.
pub fn matrix(args: &MatrixArgs) -> Result<(), Failure> {
    if let Some(s) = &args.step {
        return step(s);
    }
    if args.print_default {
        print!("{DEFAULT_SPEC}");
        return Ok(());
    }
    if let Some(name) = &args.print_preset {
        let (_, text) = PRESETS.iter().find(|(n, _)| n == name).expect("clap takes only the presets' names");
        print!("{text}");
        return Ok(());
    }
    let (text, spec) = spec_or_default(args.spec.as_deref())?;
    let keep = match args.keep_trajectories {
        Keep::None => KeepTrajectories::None,
        Keep::Failing => KeepTrajectories::Failing,
        Keep::All => KeepTrajectories::All,
    };
    let spec = Spec { max_cases: args.max_cases, ..spec };
    let engine = load_engine(&args.engine, &spec.controller_fmu)?;
    let options = Options { out: args.out.clone(), jobs: args.jobs, force: args.force, keep, mcap: args.mcap };
    run_matrix(&spec, &text, &options, engine.as_ref())?;
    let summary = std::fs::read_to_string(args.out.join("report.md")).unwrap_or_default();
    println!("{}", summary.lines().nth(2).unwrap_or_default());
    println!("wrote {}", args.out.display());
    Ok(())
}
