//! The command line of `agv`, as clap reads it.

use agv_core::Pose;
use agv_matrix::spec::PRESETS;
use clap::builder::PossibleValuesParser;
use clap::{Parser, Subcommand, ValueEnum};
use std::path::PathBuf;
use std::str::FromStr;

#[derive(Parser)]
#[command(name = "agv", version, about = "Lyapunov trajectory tracking of a differential-drive AGV")]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand)]
pub enum Command {
    /// Run the closed loop (by default the paper's scenario, section 4.2) and write
    /// trajectory.csv, summary.json and PNG plots.
    Simulate(SimulateArgs),
    /// Run a slip-robustness matrix: a spec (TOML) of axes over any scenario field, pass criteria and a
    /// boundary search; writes results.jsonl, cases.csv, summary.json, report.md and heatmaps. Run the same
    /// command again to resume.
    Matrix(MatrixArgs),
    /// Calibrate the odometry with Borenstein and Feng's UMBmark on the scenario's plant: drive the 4 m square both
    /// ways, measure the return errors against the ground truth, correct the wheel radii and the half track, and check
    /// the correction by running UMBmark again; writes calibration.json, calibrated.toml, report.html and umbmark.png.
    Calibrate(CalibrateArgs),
    /// Tune the controller's gains over a matrix with CMA-ES: SPEC is a matrix spec with a [tune] table (bounds, seed,
    /// budget) and an optional [holdout]; writes tune.json, tuned.toml, convergence.png, report.html and the ledger
    /// results.jsonl (run the same command again to resume).
    Tune(TuneArgs),
}

/// `agv tune`.
#[derive(clap::Args)]
pub struct TuneArgs {
    /// The tune spec (TOML).
    pub spec: PathBuf,
    /// Output folder.
    #[arg(long, default_value = "tune")]
    pub out: PathBuf,
    /// Evaluations (matrix runs, at least 1), overriding the spec's [tune] budget.
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..))]
    pub budget: Option<u64>,
    /// Worker threads (0: one per core); with --remote, the cases in flight.
    #[arg(long, default_value_t = 0)]
    pub jobs: usize,
    /// Run the cases elsewhere: write each case the ledger lacks to stdout as a plan line and read its ledger
    /// line from stdin (`python -m agv_matrix tune` drives this); the summary goes to stderr.
    #[arg(long)]
    pub remote: bool,
    /// The engine that runs the cases.
    #[command(flatten)]
    pub engine: EngineArgs,
}

/// `agv calibrate`.
#[derive(clap::Args)]
pub struct CalibrateArgs {
    /// Scenario file (TOML): its plant, floor, payload and controller; default: the paper's on the physics
    /// plant. Its path is replaced by the UMBmark squares.
    #[arg(long)]
    pub scenario: Option<PathBuf>,
    /// Output folder.
    #[arg(long, default_value = "calibration")]
    pub out: PathBuf,
    /// Runs in each direction (the procedure asks for 5).
    #[arg(long, default_value_t = 5, value_parser = clap::value_parser!(u32).range(1..=100))]
    pub runs: u32,
    /// Correction passes: 1, the published procedure; each more runs UMBmark on the corrected geometry and
    /// corrects again.
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..=10))]
    pub passes: u32,
}

#[derive(Clone, Copy, ValueEnum)]
pub enum Keep {
    None,
    Failing,
    All,
}

#[derive(clap::Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct MatrixArgs {
    /// One step of the matrix, for a scheduler to drive; without one, all of them on this machine.
    #[command(subcommand)]
    pub step: Option<MatrixStep>,
    /// The spec (TOML); without it, the built-in default matrix (see --print-default).
    pub spec: Option<PathBuf>,
    /// Output folder.
    #[arg(long, default_value = "matrix")]
    pub out: PathBuf,
    /// Worker threads (0: one per core).
    #[arg(long, default_value_t = 0)]
    pub jobs: usize,
    /// Run in a folder that holds the results of another spec (its ledger's cases are reused where equal).
    #[arg(long)]
    pub force: bool,
    /// Write the trajectories of these cases to OUT/trajectories/ID.csv.
    #[arg(long, value_enum, default_value = "none")]
    pub keep_trajectories: Keep,
    /// Write each kept trajectory as an MCAP file for Foxglove too (OUT/trajectories/ID.mcap).
    #[arg(long)]
    pub mcap: bool,
    /// Print the built-in default spec and exit.
    #[arg(long)]
    pub print_default: bool,
    /// Print a built-in spec and exit: the default, or a preset of the book's tables (estimators, gyro_budget,
    /// gyro_grades, motion, ...).
    #[arg(long, value_name = "NAME", value_parser = PossibleValuesParser::new(PRESETS.iter().map(|(n, _)| *n)))]
    pub print_preset: Option<String>,
    /// The engine that runs the cases.
    #[command(flatten)]
    pub engine: EngineArgs,
    /// Most cases the design may have: a larger one is refused before anything is made.
    #[arg(long, default_value_t = agv_matrix::design::DEFAULT_MAX_CASES)]
    pub max_cases: usize,
}

/// Which engine runs a matrix's cases (for `agv matrix`, `plan` and `run` alike: the engine is part of every
/// case's hash).
#[derive(clap::Args, Clone)]
pub struct EngineArgs {
    /// Run each case natively (in process) or through the FMUs (a build with `--features fmu-engine`).
    #[arg(long, value_enum, default_value = "native")]
    pub engine: EngineArg,
    /// FMI version of the FMUs the fmu engine loads.
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u8).range(2..=3))]
    pub fmi_version: u8,
    /// Folder of this project's FMUs (as `cargo xtask fmu` writes them), for the fmu engine.
    #[arg(long, default_value = "target/fmu")]
    pub fmu_dir: PathBuf,
    /// A controller FMU with our controller's interface (encoderLeft, encoderRight in; wheelSpeedRightCmd,
    /// wheelSpeedLeftCmd out) to run instead of AgvController; its parameters come from the spec's
    /// [controller_fmu] table. Implies --engine fmu.
    #[arg(long)]
    pub controller_fmu: Option<PathBuf>,
}

#[derive(Subcommand)]
pub enum MatrixStep {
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
        /// The engine the cases are hashed for.
        #[command(flatten)]
        engine: EngineArgs,
        /// Most cases the design may have: a larger one is refused before anything is made.
        #[arg(long, default_value_t = agv_matrix::design::DEFAULT_MAX_CASES)]
        max_cases: usize,
    },
    /// Run case lines (from FILE, or stdin when FILE is absent or `-`) and print one ledger line per case as
    /// each finishes: append them to DIR/results.jsonl.
    Run {
        /// The case lines.
        cases: Option<PathBuf>,
        /// Worker threads (0: one per core).
        #[arg(long, default_value_t = 0)]
        jobs: usize,
        /// The engine that runs them (the plan's).
        #[command(flatten)]
        engine: EngineArgs,
    },
    /// Append ledger lines (what `agv matrix run` printed, from FILE or stdin) to DIR/results.jsonl, each
    /// case once; lines of another agv version, or that are not ledger lines, are refused.
    Record {
        /// The matrix folder.
        dir: PathBuf,
        /// The ledger lines (stdin when absent or `-`).
        results: Option<PathBuf>,
    },
    /// Write the report of DIR (cases.csv, summary.json, report.md, report.html, heatmaps) from DIR/spec.toml and
    /// DIR/results.jsonl.
    Report {
        /// The matrix folder.
        dir: PathBuf,
        /// The most cases report.html holds (its table, scatter and sliced heatmaps); a larger matrix gets a
        /// page of its summary and its heatmaps over all of the other axes.
        #[arg(long, default_value_t = agv_matrix::report::PAGE_ROWS)]
        page_rows: usize,
    },
    /// Solution verification: run the spec (default: the built-in one) at its physics step and at a half and a
    /// quarter of it, into OUT/step-1, OUT/step-2 and OUT/step-4, and compare each case's criteria metrics and
    /// verdict (and, with replicates, each cell's pass probability and medians): OUT/verify.csv, verify.md.
    Verify {
        /// The spec (TOML).
        spec: Option<PathBuf>,
        /// Output folder.
        #[arg(long, default_value = "verify")]
        out: PathBuf,
        /// Worker threads (0: one per core).
        #[arg(long, default_value_t = 0)]
        jobs: usize,
        /// Run in folders that hold another spec's results.
        #[arg(long)]
        force: bool,
    },
    /// Print the scenario file of one case of a finished matrix (a design or a boundary case, by its id as
    /// cases.csv and report.html give it): `agv matrix case DIR ID > ID.toml && agv simulate --scenario ID.toml`
    /// runs it again.
    Case {
        /// The matrix folder.
        dir: PathBuf,
        /// The case's id, `c0042` or `b003-05`.
        id: String,
    },
}

#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum EngineArg {
    /// The native closed loop, in process.
    Native,
    /// A controller FMU and the plant FMU through the `fmi` crate.
    Fmu,
}

#[derive(Clone, Copy, ValueEnum)]
pub enum Odometry {
    Euler,
    Midpoint,
    ExactArc,
}

#[derive(Clone, Copy, ValueEnum)]
pub enum PlantChoice {
    /// The paper's ideal robot (no slip).
    Ideal,
    /// The rapier2d physics robot (default).
    Physics,
}

#[derive(Clone, Copy, ValueEnum)]
pub enum Limit {
    Clip,
    Scale,
}

#[derive(clap::Args)]
pub struct SimulateArgs {
    /// Output folder.
    #[arg(long, default_value = "out")]
    pub out: PathBuf,
    /// Scenario file (TOML); every field optional. Command-line options override it.
    #[arg(long)]
    pub scenario: Option<PathBuf>,
    /// Plant: the physics robot (default) or the paper's ideal one.
    #[arg(long, value_enum)]
    pub plant: Option<PlantChoice>,
    /// Gain k1 (1/s).
    #[arg(long)]
    pub k1: Option<f64>,
    /// Gain k2 (1/m^2).
    #[arg(long)]
    pub k2: Option<f64>,
    /// Gain k3 (1/s).
    #[arg(long)]
    pub k3: Option<f64>,
    /// Reference speed v_r (m/s).
    #[arg(long)]
    pub vr: Option<f64>,
    /// Speed limit v_max (m/s).
    #[arg(long)]
    pub v_max: Option<f64>,
    /// Turn-rate limit w_max (rad/s).
    #[arg(long)]
    pub w_max: Option<f64>,
    /// Initial pose of the robot and of the estimate, "x,y,theta" (m, m, rad).
    #[arg(long, value_parser = Pose::from_str, allow_hyphen_values = true)]
    pub initial_pose: Option<Pose>,
    /// Odometry update rule.
    #[arg(long, value_enum)]
    pub odometry: Option<Odometry>,
    /// How the limits are applied.
    #[arg(long, value_enum)]
    pub limit_mode: Option<Limit>,
    /// Samples before a command acts (0: the paper's timing; 1: from the next sample, with the pose predicted a
    /// sample ahead: for a Jacobi coupling or a bus that sends the command with the next exchange).
    #[arg(long)]
    pub command_delay_samples: Option<u32>,
    /// Stop time (s); default: trajectory duration + 5 s.
    #[arg(long)]
    pub stop_time: Option<f64>,
    /// Skip the PNG plots.
    #[arg(long)]
    pub no_plots: bool,
    /// Run the scenario once with each estimator (encoders, gyrodometry, ekf) into OUT/ESTIMATOR/, and plot their
    /// position drift together in OUT/estimators_drift.png.
    #[arg(long, conflicts_with = "compare_profiles")]
    pub compare_estimators: bool,
    /// Run the scenario once with each speed profile (step, limited) into OUT/PROFILE/, and plot their position
    /// drift together in OUT/profiles_drift.png.
    #[arg(long, conflicts_with = "monte_carlo")]
    pub compare_profiles: bool,
    /// Run the scenario with the encoders alone, the EKF, the EKF with the scenario's beacons and with its floor
    /// markers into OUT/encoders/, ekf/, ekf_beacons/ and ekf_markers/; plot their drift in OUT/fixes_drift.png.
    #[arg(long, conflicts_with_all = ["compare_estimators", "compare_profiles", "monte_carlo"])]
    pub compare_fixes: bool,
    /// Run N draws of the scenario (draw 0 as written, the others a start offset within +-5 um and the noise
    /// seeds drawn) with the EKF, and write the mean NEES and NIS per sample against their chi-square 95 %
    /// bands: OUT/consistency.csv, consistency.json, consistency.png.
    #[arg(long, value_name = "N", conflicts_with = "compare_estimators")]
    pub monte_carlo: Option<usize>,
    /// Write the run as an MCAP file for Foxglove too: poses, the reference path, wheel speeds, slip, errors
    /// and the estimator's states on typed topics.
    #[arg(long, value_name = "FILE", conflicts_with_all = ["compare_estimators", "compare_profiles", "compare_fixes"])]
    pub mcap: Option<PathBuf>,
}
