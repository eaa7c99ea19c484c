//! `cargo xtask`: project tasks that need more than cargo.
//!
//! - `cargo xtask test`: installs libclang-dev, Chromium and a font if missing (as root on Debian), checks that
//!   the tree is rustfmt-formatted, 120 columns wide at most and clippy-clean (`-D warnings`, every target and
//!   feature), that the embedded plotly.js is the locked package (with npm), makes the Python venv with the
//!   pinned FMI and Dask tools (if missing), builds the FMUs and the agv-matrix wheel (installed into the
//!   venv), builds the Compliance Checker and OMSimulator from `../shared/tools` into ~/.cache/agv-tools
//!   (once), checks the shipped model descriptions against their tables, and runs every test of the workspace.
//! - `cargo xtask fmu`: builds the release FMUs into target/fmu/ and fails if a shipped model description
//!   (modelDescription/) differs from its table; `cargo xtask fmu --bless` rewrites the ones that differ.
//! - `cargo xtask book`: builds the book (book/) into target/book with the pinned mdBook (installed into
//!   ~/.cache/agv-tools when missing) and fails on a broken internal link; `cargo xtask test` does it too.
//! - `cargo xtask bench`: runs the benchmarks and prints their table with real-time factors.
//! - `cargo xtask vendor`: installs report.html's charting library from its lockfile and copies its bundle.

mod bench;
mod book;
mod fmu;
mod memory;
mod page;
mod process;
mod system;
mod tools;
mod vendor;
mod venv;
mod wheel;
mod width;

use std::process::{Command, ExitCode};

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("fmu") => {
            let mode = match args.get(1).map(String::as_str) {
                None => Ok(fmu::Shipped::Check),
                Some("--bless") => Ok(fmu::Shipped::Bless),
                Some(other) => Err(format!("cargo xtask fmu takes --bless or nothing, not {other:?}")),
            };
            mode.and_then(|mode| system::ensure().and_then(|_| venv::ensure()).and_then(|p| fmu::build(&p, mode)))
        }
        Some("test") => test(&args[1..]),
        Some("book") => book::build(&std::env::var("CARGO").unwrap_or_else(|_| "cargo".into())),
        Some("bench") => bench::bench(),
        Some("vendor") => vendor::vendor(false),
        _ => Err("usage: cargo xtask fmu [--bless] | cargo xtask test [cargo test args] | cargo xtask book | \
                cargo xtask bench | cargo xtask vendor"
            .to_string()),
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

/// Cargo's target folder: $CARGO_TARGET_DIR, else target/ in the workspace.
pub fn target_dir() -> std::path::PathBuf {
    std::env::var_os("CARGO_TARGET_DIR").map(std::path::PathBuf::from).unwrap_or_else(|| root().join("target"))
}

/// The workspace root (the parent of xtask/).
pub fn root() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().to_path_buf()
}

/// The tree's habits, checked before anything is built: rustfmt-formatted and clippy-clean with every feature.
fn lint(cargo: &str) -> Result<(), String> {
    run(Command::new(cargo).current_dir(root()).args(["fmt", "--all", "--check"]))
        .map_err(|e| format!("{e}: the tree is not rustfmt-formatted; run `cargo fmt --all`"))?;
    width::check()?;
    run(Command::new(cargo).current_dir(root()).args([
        "clippy",
        "--workspace",
        "--all-targets",
        "--all-features",
        "--quiet",
        "--",
        "-D",
        "warnings",
    ]))
}

/// Runs `step`, then says how long it took (so that a slow CI run shows where its time went).
fn timed<T>(name: &str, step: impl FnOnce() -> Result<T, String>) -> Result<T, String> {
    let start = std::time::Instant::now();
    let result = step();
    eprintln!("xtask: {name}: {:.0} s", start.elapsed().as_secs_f64());
    result
}

fn test(extra: &[String]) -> Result<(), String> {
    // Under AGV_REQUIRE_TOOLS=1, a clone without the tools' sources fails now, not after the builds.
    tools::require_sources()?;
    timed("system packages", system::ensure)?;
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    timed("format, width and clippy", || lint(&cargo))?;
    if vendor::has_npm() {
        timed("plotly.js against its lockfile", || vendor::vendor(true))?;
    } else {
        eprintln!("xtask: npm not found: the embedded plotly.js is not checked against its lockfile");
    }
    timed("the book", || book::build(&cargo))?;
    let python = timed("the venv", venv::ensure)?;
    timed("the FMUs", || fmu::build(&python, fmu::Shipped::Check))?;
    timed("the wheel", || wheel::build_and_install(&python))?;
    let tools = timed("the external tools", tools::ensure)?;
    timed("cargo test", || {
        run(Command::new(cargo)
            .current_dir(root())
            .args(["test", "--workspace"])
            .args(extra)
            .env("AGV_PYTHON", &python)
            .env("AGV_FMU_DIR", target_dir().join("fmu"))
            .env("AGV_CHROMIUM", system::CHROMIUM)
            .envs(tools))
    })
}
