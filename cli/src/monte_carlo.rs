//! `agv simulate --monte-carlo N`: the EKF's consistency over N draws of one scenario. Draw 0 is the scenario
//! as written; draw r >= 1 is the matrix's replicate r (a start offset within +-5 um and every noise source's
//! seed drawn: `agv_matrix::replicate`). Writes consistency.csv (the mean NEES and NIS per sample with their
//! 95 % bands), consistency.json and consistency.png, and prints the table.

use crate::args::SimulateArgs;
use crate::exit::Failure;
use agv_controller::estimator::Estimator;
use agv_matrix::replicate::{Replicates, DEFAULT_OFFSET};
use agv_report::run_plots;
use agv_sim::consistency::Consistency;
use agv_sim::ensemble::Ensemble;
use agv_sim::Scenario;

/// Most draws: a bound that keeps a mistyped count from running for hours.
const MAX_DRAWS: usize = 10_000;

/// Runs the `draws` draws of `scenario` on all cores (the result does not depend on their number) and writes
/// and prints their consistency.
pub fn monte_carlo(args: &SimulateArgs, scenario: &Scenario, draws: usize) -> Result<(), Failure> {
    if !(2..=MAX_DRAWS).contains(&draws) {
        return Err(Failure::input(format!("--monte-carlo: must be in [2, {MAX_DRAWS}], got {draws}")));
    }
    if scenario.controller.estimator != Estimator::Ekf {
        return Err(Failure::input(
            "--monte-carlo: controller.estimator must be \"ekf\": the consistency is the EKF's".to_string(),
        ));
    }
    let replicates = Replicates { count: draws, offset: DEFAULT_OFFSET, seed: 0 };
    let runs = replicates.run_all(scenario).map_err(|e| Failure::input(e.to_string()))?;
    let ensemble = Ensemble::of(&runs).expect("EKF runs");
    let figures = Consistency::of(&ensemble, &runs);
    write(args, &ensemble, &figures)?;
    print!("{}", figures.table(ensemble.runs));
    println!("wrote {}", args.out.display());
    Ok(())
}

fn write(args: &SimulateArgs, ensemble: &Ensemble, figures: &Consistency) -> Result<(), Failure> {
    let failed = |e: std::io::Error| Failure::run(format!("cannot write to {}: {e}", args.out.display()));
    std::fs::create_dir_all(&args.out).map_err(failed)?;
    std::fs::write(args.out.join("consistency.csv"), ensemble.csv()).map_err(failed)?;
    std::fs::write(args.out.join("consistency.json"), figures.json(ensemble.runs)).map_err(failed)?;
    if !args.no_plots {
        run_plots::consistency(&args.out.join("consistency.png"), ensemble)
            .map_err(|e| Failure::run(format!("cannot draw plots: {e}")))?;
    }
    Ok(())
}
