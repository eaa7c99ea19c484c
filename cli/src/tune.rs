//! `agv tune`: the tune spec read, the search run with a line per evaluation, its files written.

use crate::args::TuneArgs;
use crate::exit::Failure;
use crate::matrix::load_engine;
use agv_matrix::tune::{self, TuneReport, TuneSpec};
use agv_report::convergence::convergence;
use agv_report::page::{self, Kind};

/// Reads the spec, tunes, writes tune.json, tuned.toml, report.html and convergence.png.
pub fn tune(args: &TuneArgs) -> Result<(), Failure> {
    let text = std::fs::read_to_string(&args.spec)
        .map_err(|e| Failure::input(format!("cannot read {}: {e}", args.spec.display())))?;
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
    let mut on_evaluation = |e: &tune::Evaluation| {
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
    let report = tune::tune(&spec, engine.as_ref(), &args.out, args.jobs, &mut on_evaluation)?;
    write(args, &spec, &report)?;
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

fn write(args: &TuneArgs, spec: &TuneSpec, report: &TuneReport) -> Result<(), Failure> {
    let out = &args.out;
    let io = |e: std::io::Error| Failure::run(format!("cannot write to {}: {e}", out.display()));
    let json = serde_json::to_string_pretty(report).map_err(|e| Failure::run(e.to_string()))? + "\n";
    std::fs::write(out.join("tune.json"), json).map_err(io)?;
    let tuned = spec.tuned_scenario(&report.best).map_err(|e| Failure::run(e.to_string()))?;
    let body = toml::to_string(&tuned).map_err(|e| Failure::run(e.to_string()))?;
    std::fs::write(
        out.join("tuned.toml"),
        format!("# The matrix's base scenario with the gains agv tune found.\n{body}"),
    )
    .map_err(io)?;
    let title =
        format!("agv tune: {:.1} % to {:.1} % pass", 100.0 * report.paper_pass_rate, 100.0 * report.tuned_pass_rate);
    page::write(&out.join("report.html"), Kind::Tune, &title, |w| Ok(serde_json::to_writer(w, report)?)).map_err(io)?;
    let pass_rates: Vec<f64> = report.history.iter().map(|e| e.pass_rate).collect();
    convergence(&out.join("convergence.png"), &pass_rates, report.paper_pass_rate)
        .map_err(|e| Failure::run(format!("cannot draw convergence.png: {e}")))
}
