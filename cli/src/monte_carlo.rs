//! `agv simulate --monte-carlo N`: the EKF's consistency over N draws of one scenario. Draw 0 is the scenario
//! as written; draw r >= 1 is the matrix's replicate r (a start offset within +-5 um and every noise source's
//! seed drawn: `agv_matrix::replicate`). Writes consistency.csv (the mean NEES and NIS per sample with their
//! 95 % bands), consistency.json and consistency.png, and prints the table.

use crate::args::SimulateArgs;
use crate::exit::Failure;
use agv_controller::estimator::Estimator;
use agv_matrix::replicate::{Replicates, DEFAULT_OFFSET};
use agv_report::run_plots;
use agv_sim::ensemble::Ensemble;
use agv_sim::{run, Metrics, Run, Scenario, SimError};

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
    let runs = run_draws(scenario, draws)?;
    let ensemble = Ensemble::of(&runs).expect("EKF runs");
    let figures = Figures::of(&ensemble, &runs);
    write(args, &ensemble, &figures)?;
    print!("{}", figures.table(ensemble.runs));
    println!("wrote {}", args.out.display());
    Ok(())
}

/// The draws' runs, in draw order.
fn run_draws(scenario: &Scenario, draws: usize) -> Result<Vec<Run>, Failure> {
    let replicates = Replicates { count: draws, offset: DEFAULT_OFFSET, seed: 0 };
    let workers = std::thread::available_parallelism().map_or(1, |n| n.get()).min(draws);
    let results: Vec<Result<Run, SimError>> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..workers)
            .map(|w| {
                scope.spawn(move || {
                    (w..draws)
                        .step_by(workers)
                        .map(|r| {
                            let mut s = scenario.clone();
                            replicates.perturb(&mut s, r);
                            run(&s)
                        })
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        let per_worker: Vec<Vec<_>> = handles.into_iter().map(|h| h.join().expect("a draw panicked")).collect();
        (0..draws).map(|r| per_worker[r % workers][r / workers].clone()).collect()
    });
    results.into_iter().collect::<Result<Vec<_>, _>>().map_err(|e| Failure::input(e.to_string()))
}

/// What the draws give, computed once for the JSON and the table.
struct Figures {
    nees_band: (f64, f64),
    nis_band: (f64, f64),
    /// Time averages of the mean NEES and NIS.
    means: (f64, f64),
    /// Shares of the samples in band, NEES and NIS.
    in_band: (f64, f64),
    slip_gated_share: f64,
    /// Final position drift (m): median, 5 % and 95 %.
    drift: (f64, f64, f64),
}

impl Figures {
    fn of(ensemble: &Ensemble, runs: &[Run]) -> Figures {
        let (nees_band, nis_band) = ensemble.bands();
        let mut drifts: Vec<f64> = runs.iter().map(|r| Metrics::of(r).final_position_drift).collect();
        drifts.sort_by(f64::total_cmp);
        let samples = ensemble.samples.len().max(1) as f64;
        Figures {
            nees_band,
            nis_band,
            means: ensemble.time_averages(),
            in_band: ensemble.in_band_shares(),
            slip_gated_share: ensemble.samples.iter().map(|s| s.slip_gated_share).sum::<f64>() / samples,
            drift: (percentile(&drifts, 0.5), percentile(&drifts, 0.05), percentile(&drifts, 0.95)),
        }
    }

    fn json(&self, draws: usize) -> String {
        let json = serde_json::json!({
            "draws": draws,
            "mean_nees": self.means.0, "nees_band": [self.nees_band.0, self.nees_band.1],
            "nees_in_band_share": self.in_band.0,
            "mean_nis": self.means.1, "nis_band": [self.nis_band.0, self.nis_band.1],
            "nis_in_band_share": self.in_band.1,
            "slip_gated_share": self.slip_gated_share,
            "final_position_drift": { "median": self.drift.0, "p05": self.drift.1, "p95": self.drift.2 },
        });
        serde_json::to_string_pretty(&json).expect("JSON of numbers") + "\n"
    }

    fn table(&self, draws: usize) -> String {
        let (f, (nees_lo, nees_hi), (nis_lo, nis_hi)) = (self, self.nees_band, self.nis_band);
        format!(
            "draws                      {draws}\n\
             mean NEES (3 dof)          {:.2} on the path; 95 % band of the mean [{nees_lo:.2}, {nees_hi:.2}], \
             in it at {:.0} % of the samples\n\
             mean NIS (1 dof)           {:.2} on the path; 95 % band of the mean [{nis_lo:.2}, {nis_hi:.2}], \
             in it at {:.0} % of the samples\n\
             slip-gated samples         {:.1} %\n\
             final position drift       median {:.2} mm [5-95 %: {:.2}, {:.2}]\n",
            f.means.0,
            100.0 * f.in_band.0,
            f.means.1,
            100.0 * f.in_band.1,
            100.0 * f.slip_gated_share,
            1e3 * f.drift.0,
            1e3 * f.drift.1,
            1e3 * f.drift.2,
        )
    }
}

fn write(args: &SimulateArgs, ensemble: &Ensemble, figures: &Figures) -> Result<(), Failure> {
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

/// The `p` quantile of sorted `values`, linear between order statistics.
fn percentile(values: &[f64], p: f64) -> f64 {
    let at = p * (values.len() - 1) as f64;
    let (i, f) = (at.floor() as usize, at.fract());
    values[i] + f * (values[(i + 1).min(values.len() - 1)] - values[i])
}
