//! System packages the build and the tests need, installed on a fresh Debian or Ubuntu machine when we are
//! root: libclang (fmi-sys runs bindgen), Python's venv module (the venv of the pinned FMI tools), Chromium
//! and a font for the report page's browser test.

use crate::run;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// True when a libclang shared library is where clang-sys looks (or LIBCLANG_PATH is set).
fn has_libclang() -> bool {
    if std::env::var_os("LIBCLANG_PATH").is_some() {
        return true;
    }
    let mut dirs: Vec<PathBuf> = vec![
        "/usr/lib/x86_64-linux-gnu".into(),
        "/usr/lib/aarch64-linux-gnu".into(),
        "/usr/lib".into(),
        "/usr/local/lib".into(),
    ];
    if let Ok(entries) = std::fs::read_dir("/usr/lib") {
        dirs.extend(
            entries
                .flatten()
                .map(|e| e.path())
                .filter(|p| p.file_name().is_some_and(|n| n.to_string_lossy().starts_with("llvm-")))
                .map(|p| p.join("lib")),
        );
    }
    dirs.iter().filter_map(|d| std::fs::read_dir(d).ok()).flatten().flatten().any(|e| {
        let name = e.file_name().to_string_lossy().into_owned();
        name.starts_with("libclang") && !name.starts_with("libclang-cpp") && name.contains(".so")
    })
}

/// True when `python3 -m venv` can make a venv with pip (Debian splits ensurepip into python3-venv).
fn has_python_venv() -> bool {
    Command::new("python3")
        .args(["-c", "import venv, ensurepip"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

/// Debian's Chromium, which the report page's browser test drives (Playwright cannot fetch its own here).
pub const CHROMIUM: &str = "/usr/bin/chromium";

fn has_chromium() -> bool {
    Path::new(CHROMIUM).exists()
}

/// The font the report page's stylesheet names first, so that its screenshots look the same on every machine.
fn has_dejavu() -> bool {
    Path::new("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf").exists()
}

/// Each needed thing: is it there, and the Debian package that brings it.
fn missing() -> Vec<&'static str> {
    type Check = (fn() -> bool, &'static str);
    let checks: [Check; 4] = [
        (has_libclang, "libclang-dev"),
        (has_python_venv, "python3-venv"),
        (has_chromium, "chromium"),
        (has_dejavu, "fonts-dejavu-core"),
    ];
    checks.iter().filter(|(present, _)| !present()).map(|(_, package)| *package).collect()
}

fn is_root() -> bool {
    Command::new("id").arg("-u").output().map(|o| String::from_utf8_lossy(&o.stdout).trim() == "0").unwrap_or(false)
}

/// Makes sure the packages are there: as root on Debian or Ubuntu, installs what is missing; elsewhere one
/// message names it.
pub fn ensure() -> Result<(), String> {
    let packages = missing();
    if packages.is_empty() {
        return Ok(());
    }
    if is_root() && Path::new("/usr/bin/apt-get").exists() {
        eprintln!("xtask: installing {}", packages.join(" "));
        run(Command::new("apt-get").args(["update", "-qq"]))?;
        run(Command::new("apt-get")
            .args(["install", "-y", "-qq", "--no-install-recommends"])
            .args(&packages)
            .env("DEBIAN_FRONTEND", "noninteractive")
            .stdout(Stdio::null()))?;
        let still = missing();
        return if still.is_empty() {
            Ok(())
        } else {
            Err(format!("still missing after apt-get install: {}", still.join(" ")))
        };
    }
    Err(format!(
        "the build and tests need {}: install it (Debian/Ubuntu: `sudo apt-get install {}`; for libclang elsewhere \
            set LIBCLANG_PATH)",
        packages.join(" and "),
        packages.join(" ")
    ))
}
