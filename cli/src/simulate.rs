//! `agv simulate`: a scenario from the file and the options, run natively, written out.

use crate::args::{Limit, Odometry, PlantChoice, SimulateArgs};
use crate::exit::Failure;
use agv_controller::limits::LimitMode;
use agv_core::dead_reckoning::OdometryMethod;
use agv_report::run_plots::{self, Against};
use agv_sim::compare::{Variant, ESTIMATORS, FIXES, PROFILES};
use agv_sim::{log, run, PlantKind, Scenario, Summary};

/// The scenario of the file (if any) with the command line's options over it.
fn scenario(args: &SimulateArgs) -> Result<Scenario, Failure> {
    let mut s = crate::input::scenario(args.scenario.as_deref())?;
    let c = &mut s.controller;
    let overrides = [
        (&mut c.k1, args.k1),
        (&mut c.k2, args.k2),
        (&mut c.k3, args.k3),
        (&mut c.reference_speed, args.vr),
        (&mut c.v_max, args.v_max),
        (&mut c.w_max, args.w_max),
    ];
    for (slot, value) in overrides {
        if let Some(v) = value {
            *slot = v;
        }
    }
    if let Some(o) = args.odometry {
        c.odometry_method = match o {
            Odometry::Euler => OdometryMethod::Euler,
            Odometry::Midpoint => OdometryMethod::Midpoint,
            Odometry::ExactArc => OdometryMethod::ExactArc,
        };
    }
    if let Some(d) = args.command_delay_samples {
        c.command_delay_samples = d;
    }
    if let Some(l) = args.limit_mode {
        c.limit_mode = match l {
            Limit::Clip => LimitMode::Clip,
            Limit::Scale => LimitMode::Scale,
        };
    }
    if let Some(p) = args.plant {
        s.plant = match p {
            PlantChoice::Ideal => PlantKind::Ideal,
            PlantChoice::Physics => PlantKind::Physics,
        };
    }
    s.initial_pose = args.initial_pose.or(s.initial_pose);
    s.stop_time = args.stop_time.or(s.stop_time);
    Ok(s)
}

const TIME: Against = Against::Time;

/// Runs the scenario once per variant and writes each run's files into OUT/NAME/ and the drift of all of them
/// into OUT/`plot` (titled `title`).
fn compare(
    args: &SimulateArgs,
    scenario: &Scenario,
    variants: &[Variant],
    (plot, title, against): (&str, &'static str, Against),
) -> Result<(), Failure> {
    let mut runs = Vec::new();
    for (name, change) in variants {
        let mut s = scenario.clone();
        change(&mut s);
        let run = run(&s).map_err(|e| Failure::input(e.to_string()))?;
        let dir = args.out.join(name);
        log::write_files(&dir, &run, &Summary::of(&run))
            .map_err(|e| Failure::run(format!("cannot write to {}: {e}", dir.display())))?;
        println!("{name}:");
        print!("{}", Summary::of(&run).table());
        runs.push((*name, run));
    }
    if !args.no_plots {
        run_plots::compared_drift(&args.out.join(plot), title, &runs, against)
            .map_err(|e| Failure::run(format!("cannot draw plots: {e}")))?;
    }
    println!("wrote {}", args.out.display());
    Ok(())
}

/// Runs the scenario and writes trajectory.csv, summary.json and the plots; a run that diverged is written up
/// to there and answers exit code 1.
pub fn simulate(args: &SimulateArgs) -> Result<(), Failure> {
    let scenario = scenario(args)?;
    if args.compare_estimators {
        return compare(args, &scenario, &ESTIMATORS, ("estimators_drift.png", "Position drift by estimator", TIME));
    }
    if args.compare_profiles {
        return compare(args, &scenario, &PROFILES, ("profiles_drift.png", "Position drift by speed profile", TIME));
    }
    if args.compare_fixes {
        let plot = ("fixes_drift.png", "Position drift: dead reckoning and marker fixes", Against::Distance);
        return compare(args, &scenario, &FIXES, plot);
    }
    if let Some(draws) = args.monte_carlo {
        return crate::monte_carlo::monte_carlo(args, &scenario, draws);
    }
    let run = run(&scenario).map_err(|e| Failure::input(e.to_string()))?;
    let summary = Summary::of(&run);
    log::write_files(&args.out, &run, &summary)
        .map_err(|e| Failure::run(format!("cannot write to {}: {e}", args.out.display())))?;
    if let Some(file) = &args.mcap {
        agv_sim::foxglove::write(file, &run).map_err(|e| Failure::run(format!("cannot write the MCAP log: {e}")))?;
    }
    if !args.no_plots {
        run_plots::write_all(&args.out, &run).map_err(|e| Failure::run(format!("cannot draw plots: {e}")))?;
    }
    print!("{}", summary.table());
    println!("wrote {}", args.out.display());
    match &run.diverged {
        Some(why) => Err(Failure::run(format!("the run diverged ({why}); the files hold it up to there"))),
        None => Ok(()),
    }
}
