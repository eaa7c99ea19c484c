//! The charting library that report.html embeds: plotly.js's cartesian bundle, pinned by
//! `report/assets/vendor/package-lock.json`. `cargo xtask vendor` installs it with npm from that lockfile (its
//! integrity hash checked by npm) and copies the bundle and its licence beside the lockfile; `cargo xtask test`
//! checks that the committed copy is byte for byte what the lockfile names.

use crate::{root, run};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The files copied from the package.
const FILES: [&str; 2] = ["plotly-cartesian.min.js", "LICENSE"];
const PACKAGE: &str = "node_modules/plotly.js-cartesian-dist-min";

fn vendor_dir() -> PathBuf {
    root().join("report/assets/vendor")
}

/// Installs the locked package into a fresh folder and returns it.
fn install() -> Result<PathBuf, String> {
    let work = std::env::temp_dir().join(format!("agv-vendor-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&work);
    std::fs::create_dir_all(&work).map_err(|e| e.to_string())?;
    for file in ["package.json", "package-lock.json"] {
        std::fs::copy(vendor_dir().join(file), work.join(file)).map_err(|e| format!("{file}: {e}"))?;
    }
    run(Command::new("npm").current_dir(&work).args([
        "ci",
        "--ignore-scripts",
        "--no-audit",
        "--no-fund",
        "--silent",
    ]))?;
    Ok(work)
}

fn read(path: &Path) -> Result<Vec<u8>, String> {
    std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))
}

/// Copies the locked bundle into report/assets/vendor (`check`: only compares, failing on a difference).
pub fn vendor(check: bool) -> Result<(), String> {
    let work = install()?;
    let mut differ = Vec::new();
    for file in FILES {
        let fresh = read(&work.join(PACKAGE).join(file))?;
        let committed = vendor_dir().join(file);
        if check {
            if read(&committed)? != fresh {
                differ.push(file);
            }
        } else {
            std::fs::write(&committed, fresh).map_err(|e| format!("{}: {e}", committed.display()))?;
        }
    }
    let _ = std::fs::remove_dir_all(&work);
    if differ.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "report/assets/vendor: {} differ from the locked package; run `cargo xtask vendor`",
            differ.join(", ")
        ))
    }
}

/// True when npm can be run.
pub fn has_npm() -> bool {
    Command::new("npm").arg("--version").output().is_ok_and(|o| o.status.success())
}
