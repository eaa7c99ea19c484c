//! `agv tune`: the tune spec read, the search run with a line per evaluation, its files written.

use crate::args::TuneArgs;
use crate::exit::Failure;
use crate::matrix::load_engine;
use agv_tune::{files, Evaluation, TuneError, TuneSpec};

/// Reads the spec, tunes, writes tune.json, tuned.toml, report.html and convergence.png.
pub fn tune(args: &TuneArgs) -> Result<(), Failure> {
    let text = crate::input::read(&args.spec)?;
    let mut spec = TuneSpec::from_toml(&text).map_err(|e| Failure::input(format!("{}: {e}", args.spec.display())))?;
    if let Some(budget) = args.budget {
        if budget == 0 {
            return Err(Failure::input("--budget must be at least 1"));
        }
        spec.budget = budget;
    }
    let engine = load_engine(&args.engine, &spec.matrix.controller_fmu)?;
    let mut best = f64::INFINITY;
    let mut count = 0;
    let mut on_evaluation = |e: &Evaluation| {
        count += 1;
        best = best.min(e.objective);
        let point: Vec<String> = e.point.iter().map(|(k, v)| format!("{k} = {v:.4}")).collect();
        eprintln!(
            "agv tune: evaluation {count}/{}: pass {:.1} %, worst goal distance {:.4} m, longest mission {:.2} s \
                ({}); best objective {best:.6}",
            spec.budget,
            100.0 * e.pass_rate,
            e.worst_final_goal_distance,
            e.worst_mission_time,
            point.join(", ")
        );
    };
    let failed = |e: TuneError| if e.is_input() { Failure::input(e.to_string()) } else { Failure::run(e.to_string()) };
    let report = agv_tune::tune(&spec, engine.as_ref(), &args.out, args.jobs, &mut on_evaluation).map_err(failed)?;
    files::write(&args.out, &spec, &report).map_err(|e| Failure::run(e.to_string()))?;
    println!(
        "given: {:.1} % pass, longest mission {:.2} s; tuned: {:.1} % pass, longest mission {:.2} s",
        100.0 * report.paper_pass_rate,
        report.paper.worst_mission_time,
        100.0 * report.tuned_pass_rate,
        report.tuned.worst_mission_time
    );
    if let Some((paper, tuned)) = &report.holdout {
        println!("held out: paper {:.1} %, tuned {:.1} %", 100.0 * paper.pass_rate, 100.0 * tuned.pass_rate);
    }
    println!("wrote {}", args.out.display());
    Ok(())
}
