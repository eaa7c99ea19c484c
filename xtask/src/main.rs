//! `cargo xtask`: project tasks that need more than cargo.
//!
//! - `cargo xtask test`: installs libclang-dev if it is missing (as root on Debian), makes the Python venv with
//!   the pinned FMI and Dask tools (if missing), builds the FMUs and the agv-matrix wheel (installed into the
//!   venv), runs every test of the workspace.
//! - `cargo xtask fmu`: builds the release FMUs into target/fmu/.
//! - `cargo xtask bench`: runs the benchmarks and prints their table with real-time factors.

mod bench;
mod fmu;
mod system;
mod venv;
mod wheel;

use std::process::{Command, ExitCode};

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("fmu") => system::ensure().and_then(|_| venv::ensure()).and_then(|python| fmu::build(&python)),
        Some("test") => test(&args[1..]),
        Some("bench") => bench::bench(),
        _ => Err("usage: cargo xtask fmu | cargo xtask test [cargo test args] | cargo xtask bench".to_string()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e}");
            ExitCode::FAILURE
        }
    }
}

/// Runs a command, failing with its name when it fails.
pub fn run(command: &mut Command) -> Result<(), String> {
    let status = command.status().map_err(|e| format!("cannot start {command:?}: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{command:?} failed with {status}"))
    }
}

/// The workspace root (the parent of xtask/).
pub fn root() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().to_path_buf()
}

fn test(extra: &[String]) -> Result<(), String> {
    system::ensure()?;
    let python = venv::ensure()?;
    fmu::build(&python)?;
    wheel::build_and_install(&python)?;
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    run(Command::new(cargo)
        .current_dir(root())
        .args(["test", "--workspace"])
        .args(extra)
        .env("AGV_PYTHON", python)
        .env("AGV_FMU_DIR", root().join("target/fmu")))
}
