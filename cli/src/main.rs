//! `agv`: runs the paper's AGV scenario and writes its log, summary and plots.

use agv::{output, plot, run, Scenario, Summary};
use agv_controller::limits::LimitMode;
use agv_controller::odometry::OdometryMethod;
use agv_controller::Pose;
use clap::{Parser, Subcommand, ValueEnum};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(name = "agv", version, about = "Lyapunov trajectory tracking of a differential-drive AGV")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run the closed loop (by default the paper's scenario, section 4.2) and write
    /// trajectory.csv, summary.json and PNG plots.
    Simulate(SimulateArgs),
    /// Run a slip-robustness matrix: a spec (TOML) of axes over any scenario field, pass criteria and a
    /// boundary search; writes results.jsonl, cases.csv, summary.json, report.md and heatmaps. Run the same
    /// command again to resume.
    Matrix(MatrixArgs),
}

#[derive(Clone, Copy, ValueEnum)]
enum Keep {
    None,
    Failing,
    All,
}

#[derive(clap::Args)]
#[command(args_conflicts_with_subcommands = true)]
struct MatrixArgs {
    /// One step of the matrix, for a scheduler to drive; without one, all of them on this machine.
    #[command(subcommand)]
    step: Option<MatrixStep>,
    /// The spec (TOML); without it, the built-in default matrix (see --print-default).
    spec: Option<PathBuf>,
    /// Output folder.
    #[arg(long, default_value = "matrix")]
    out: PathBuf,
    /// Worker threads (0: one per core).
    #[arg(long, default_value_t = 0)]
    jobs: usize,
    /// Run in a folder that holds the results of another spec (its ledger's cases are reused where equal).
    #[arg(long)]
    force: bool,
    /// Write the trajectories of these cases to OUT/trajectories/ID.csv.
    #[arg(long, value_enum, default_value = "none")]
    keep_trajectories: Keep,
    /// Print the built-in default spec and exit.
    #[arg(long)]
    print_default: bool,
    /// Run each case natively (in process) or through the FMUs (a build with `--features fmu-engine`).
    #[arg(long, value_enum, default_value = "native")]
    engine: EngineArg,
    /// FMI version of the FMUs the fmu engine loads.
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u8).range(2..=3))]
    fmi_version: u8,
    /// Folder of this project's FMUs (as `cargo xtask fmu` writes them), for the fmu engine.
    #[arg(long, default_value = "target/fmu")]
    fmu_dir: PathBuf,
    /// A controller FMU with our controller's interface (encoderLeft, encoderRight in; wheelSpeedRightCmd,
    /// wheelSpeedLeftCmd out) to run instead of AgvController; its parameters come from the spec's
    /// [controller_fmu] table. Implies --engine fmu.
    #[arg(long)]
    controller_fmu: Option<PathBuf>,
}

#[derive(Subcommand)]
enum MatrixStep {
    /// Print the cases still to run as JSON lines (id, hash, scenario). With --out DIR: record the spec in DIR
    /// (another spec there is refused unless --force) and print only what its ledger DIR/results.jsonl lacks:
    /// the design's missing cases, then round by round the boundary search's; nothing once complete.
    Plan {
        /// The spec (TOML).
        spec: PathBuf,
        /// The matrix folder whose ledger is consulted.
        #[arg(long)]
        out: Option<PathBuf>,
        /// Use a folder that holds another spec's results.
        #[arg(long)]
        force: bool,
    },
    /// Run case lines (from FILE, or stdin when FILE is absent or `-`) and print one ledger line per case as
    /// each finishes: append them to DIR/results.jsonl.
    Run {
        /// The case lines.
        cases: Option<PathBuf>,
        /// Worker threads (0: one per core).
        #[arg(long, default_value_t = 0)]
        jobs: usize,
    },
    /// Write the report of DIR (cases.csv, summary.json, report.md, heatmaps) from DIR/spec.toml and
    /// DIR/results.jsonl.
    Report {
        /// The matrix folder.
        dir: PathBuf,
    },
}

#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
enum EngineArg {
    /// The native closed loop, in process.
    Native,
    /// A controller FMU and the plant FMU through the `fmi` crate.
    Fmu,
}

#[derive(Clone, Copy, ValueEnum)]
enum Odometry {
    Euler,
    Midpoint,
    ExactArc,
}

#[derive(Clone, Copy, ValueEnum)]
enum PlantChoice {
    /// The paper's ideal robot (no slip).
    Ideal,
    /// The rapier2d physics robot (default).
    Physics,
}

#[derive(Clone, Copy, ValueEnum)]
enum Limit {
    Clip,
    Scale,
}

#[derive(clap::Args)]
struct SimulateArgs {
    /// Output folder.
    #[arg(long, default_value = "out")]
    out: PathBuf,
    /// Scenario file (TOML); every field optional. Command-line options override it.
    #[arg(long)]
    scenario: Option<PathBuf>,
    /// Plant: the physics robot (default) or the paper's ideal one.
    #[arg(long, value_enum)]
    plant: Option<PlantChoice>,
    /// Gain k1 (1/s).
    #[arg(long)]
    k1: Option<f64>,
    /// Gain k2 (1/m^2).
    #[arg(long)]
    k2: Option<f64>,
    /// Gain k3 (1/s).
    #[arg(long)]
    k3: Option<f64>,
    /// Reference speed v_r (m/s).
    #[arg(long)]
    vr: Option<f64>,
    /// Speed limit v_max (m/s).
    #[arg(long)]
    v_max: Option<f64>,
    /// Turn-rate limit w_max (rad/s).
    #[arg(long)]
    w_max: Option<f64>,
    /// Initial pose of the robot and of the estimate, "x,y,theta" (m, m, rad).
    #[arg(long, value_parser = parse_pose, allow_hyphen_values = true)]
    initial_pose: Option<Pose>,
    /// Odometry update rule.
    #[arg(long, value_enum)]
    odometry: Option<Odometry>,
    /// How the limits are applied.
    #[arg(long, value_enum)]
    limit_mode: Option<Limit>,
    /// Samples before a command acts (0: the paper's timing; 1: from the next sample, with the pose predicted a
    /// sample ahead: for a Jacobi coupling or a bus that sends the command with the next exchange).
    #[arg(long)]
    command_delay_samples: Option<u32>,
    /// Stop time (s); default: trajectory duration + 5 s.
    #[arg(long)]
    stop_time: Option<f64>,
    /// Skip the PNG plots.
    #[arg(long)]
    no_plots: bool,
}

fn parse_pose(text: &str) -> Result<Pose, String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    if parts.len() != 3 {
        return Err(format!("expected x,y,theta, got {text:?}"));
    }
    let mut v = [0.0; 3];
    for (slot, part) in v.iter_mut().zip(&parts) {
        *slot = part.parse::<f64>().map_err(|e| format!("{part:?}: {e}"))?;
    }
    Ok(Pose::new(v[0], v[1], v[2]))
}

fn scenario(args: &SimulateArgs) -> Result<Scenario, String> {
    let mut s = match &args.scenario {
        Some(file) => {
            let text = std::fs::read_to_string(file).map_err(|e| format!("cannot read {}: {e}", file.display()))?;
            Scenario::from_toml(&text).map_err(|e| format!("{}: {e}", file.display()))?
        }
        None => Scenario::default(),
    };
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
            PlantChoice::Ideal => agv::scenario::PlantKind::Ideal,
            PlantChoice::Physics => agv::scenario::PlantKind::Physics,
        };
    }
    if args.initial_pose.is_some() {
        s.initial_pose = args.initial_pose;
    }
    if args.stop_time.is_some() {
        s.stop_time = args.stop_time;
    }
    Ok(s)
}

fn simulate(args: &SimulateArgs) -> Result<(), (u8, String)> {
    let scenario = scenario(args).map_err(|e| (2, e))?;
    let run = run(&scenario).map_err(|e| (2, e.to_string()))?;
    let summary = Summary::of(&run);
    output::write(&args.out, &run, &summary)
        .map_err(|e| (1, format!("cannot write to {}: {e}", args.out.display())))?;
    if !args.no_plots {
        plot::write_all(&args.out, &run).map_err(|e| (1, format!("cannot draw plots: {e}")))?;
    }
    print!("{}", summary.table());
    println!("wrote {}", args.out.display());
    match &run.diverged {
        Some(why) => Err((1, format!("the run diverged ({why}); the files hold it up to there"))),
        None => Ok(()),
    }
}

/// The exit code and message of a matrix error: 2 for bad input, 1 for a failure to run or write.
fn matrix_error(e: agv::matrix::MatrixError) -> (u8, String) {
    match e {
        agv::matrix::MatrixError::Input(m) => (2, m),
        agv::matrix::MatrixError::Run(m) => (1, m),
    }
}

fn matrix_step(step: &MatrixStep) -> Result<(), (u8, String)> {
    use agv::matrix::{driver, ledger, steps, Spec};
    let stdout = std::io::stdout();
    match step {
        MatrixStep::Plan { spec, out, force } => {
            let text =
                std::fs::read_to_string(spec).map_err(|e| (2, format!("cannot read {}: {e}", spec.display())))?;
            let parsed = Spec::from_toml(&text).map_err(|e| (2, format!("{}: {e}", spec.display())))?;
            let cases = match out {
                None => agv::matrix::plan(&parsed).map_err(|e| (2, e))?,
                Some(dir) => {
                    driver::prepare(dir, *force, &text).map_err(matrix_error)?;
                    let known = ledger::load(&dir.join("results.jsonl")).map_err(|e| (1, e))?;
                    steps::pending(&parsed, &known).map_err(|e| (2, e))?
                }
            };
            steps::write_plan(&cases, &mut stdout.lock()).map_err(|e| (1, e))
        }
        MatrixStep::Run { cases, jobs } => {
            let parsed = match cases.as_deref().filter(|p| p.as_os_str() != "-") {
                Some(file) => {
                    let f =
                        std::fs::File::open(file).map_err(|e| (2, format!("cannot read {}: {e}", file.display())))?;
                    steps::read_cases(std::io::BufReader::new(f))
                }
                None => steps::read_cases(std::io::stdin().lock()),
            }
            .map_err(matrix_error)?;
            steps::run_cases(&parsed, *jobs, &mut std::io::stdout()).map_err(matrix_error)
        }
        MatrixStep::Report { dir } => {
            steps::report_dir(dir).map_err(matrix_error)?;
            println!("wrote {}", dir.display());
            Ok(())
        }
    }
}

fn matrix(args: &MatrixArgs) -> Result<(), (u8, String)> {
    use agv::matrix::{run_matrix, spec::DEFAULT_SPEC, Options, Spec};
    if let Some(step) = &args.step {
        return matrix_step(step);
    }
    if args.print_default {
        print!("{DEFAULT_SPEC}");
        return Ok(());
    }
    let (text, origin) = match &args.spec {
        Some(file) => (
            std::fs::read_to_string(file).map_err(|e| (2, format!("cannot read {}: {e}", file.display())))?,
            file.display().to_string(),
        ),
        None => (DEFAULT_SPEC.to_string(), "the default spec".to_string()),
    };
    let spec = Spec::from_toml(&text).map_err(|e| (2, format!("{origin}: {e}")))?;
    let keep = match args.keep_trajectories {
        Keep::None => agv::matrix::runner::KeepTrajectories::None,
        Keep::Failing => agv::matrix::runner::KeepTrajectories::Failing,
        Keep::All => agv::matrix::runner::KeepTrajectories::All,
    };
    let engine = if args.engine == EngineArg::Fmu || args.controller_fmu.is_some() {
        agv::matrix::engine::EngineChoice::Fmu {
            fmu_dir: args.fmu_dir.clone(),
            fmi_version: args.fmi_version,
            controller_fmu: args.controller_fmu.clone(),
        }
    } else {
        agv::matrix::engine::EngineChoice::Native
    };
    let options = Options { out: args.out.clone(), jobs: args.jobs, force: args.force, keep, engine };
    run_matrix(&spec, &text, &options).map_err(matrix_error)?;
    let summary = std::fs::read_to_string(args.out.join("report.md")).unwrap_or_default();
    println!("{}", summary.lines().nth(2).unwrap_or_default());
    println!("wrote {}", args.out.display());
    Ok(())
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Simulate(args) => simulate(args),
        Command::Matrix(args) => matrix(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err((code, message)) => {
            eprintln!("agv: error: {message}");
            ExitCode::from(code)
        }
    }
}
