//! System packages the build needs: libclang, for fmi-sys's bindgen.

use crate::run;
use std::path::Path;
use std::process::Command;

/// True when a libclang shared library is where clang-sys looks (or LIBCLANG_PATH is set).
fn has_libclang() -> bool {
    if std::env::var_os("LIBCLANG_PATH").is_some() {
        return true;
    }
    let mut dirs: Vec<std::path::PathBuf> = vec!["/usr/lib/x86_64-linux-gnu".into(), "/usr/lib/aarch64-linux-gnu".into(), "/usr/lib".into(), "/usr/local/lib".into()];
    if let Ok(entries) = std::fs::read_dir("/usr/lib") {
        dirs.extend(entries.flatten().map(|e| e.path()).filter(|p| p.file_name().is_some_and(|n| n.to_string_lossy().starts_with("llvm-"))).map(|p| p.join("lib")));
    }
    dirs.iter().filter_map(|d| std::fs::read_dir(d).ok()).flatten().flatten().any(|e| {
        let name = e.file_name().to_string_lossy().into_owned();
        name.starts_with("libclang") && !name.starts_with("libclang-cpp") && name.contains(".so")
    })
}

/// Makes sure libclang is there: on a Debian machine where we are root, installs libclang-dev; elsewhere says
/// what to install.
pub fn ensure() -> Result<(), String> {
    if has_libclang() {
        return Ok(());
    }
    let root = Command::new("id").arg("-u").output().map(|o| String::from_utf8_lossy(&o.stdout).trim() == "0").unwrap_or(false);
    if root && Path::new("/usr/bin/apt-get").exists() {
        eprintln!("xtask: installing libclang-dev (fmi-sys runs bindgen)");
        run(Command::new("apt-get").args(["update", "-qq"]))?;
        run(Command::new("apt-get").args(["install", "-y", "-qq", "--no-install-recommends", "libclang-dev"]).env("DEBIAN_FRONTEND", "noninteractive"))?;
        return Ok(());
    }
    Err("fmi-sys needs libclang for bindgen: install libclang-dev (Debian/Ubuntu) or set LIBCLANG_PATH".into())
}
