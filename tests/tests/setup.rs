//! The fresh-machine set-up: `cargo xtask` must build before libclang is installed, because it is what installs
//! it; so nothing in xtask's dependency tree may run bindgen. Nor in the default build of `agv` (the book's
//! first command): its fmu engine, which needs the `fmi` crate, is behind the feature `fmu-engine`.

use std::process::Command;

/// Fails when the dependency tree of `package` (default features) holds anything that runs bindgen.
fn builds_without_libclang(package: &str, some_dependency: &str) {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
    let out = Command::new(cargo)
        .current_dir(root)
        .args(["tree", "--offline", "-p", package, "-e", "normal,build", "--prefix", "none"])
        .output()
        .expect("cargo tree runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let tree = String::from_utf8_lossy(&out.stdout);
    assert!(tree.contains(some_dependency), "cargo tree printed no dependency of {package}: {tree}");
    for needs_libclang in ["bindgen", "clang-sys", "fmi-sys", "agv-fmu"] {
        assert!(
            !tree.lines().any(|l| l.starts_with(&format!("{needs_libclang} "))),
            "{package} depends on {needs_libclang}:\n{tree}"
        );
    }
}

#[test]
fn xtask_builds_without_libclang() {
    builds_without_libclang("xtask", "zip");
}

#[test]
fn agv_builds_without_libclang() {
    builds_without_libclang("agv", "rapier2d");
}
