//! `agv`: runs the paper's AGV scenario and the slip-robustness matrix. A thin shell: the work is done by
//! `agv-sim` and `agv-matrix`.

mod args;
mod calibrate;
mod exit;
mod input;
mod matrix;
mod monte_carlo;
mod simulate;
mod tune;

use args::{Cli, Command};
use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Simulate(args) => simulate::simulate(args),
        Command::Matrix(args) => matrix::matrix(args),
        Command::Calibrate(args) => calibrate::calibrate(args),
        Command::Tune(args) => tune::tune(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => failure.report(),
    }
}
