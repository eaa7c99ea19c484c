//! The fresh-machine set-up: `cargo xtask` must build before libclang is installed, because it is what installs
//! it; so nothing in xtask's dependency tree may run bindgen.

use std::process::Command;

#[test]
fn xtask_builds_without_libclang() {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
    let out = Command::new(cargo).current_dir(root).args(["tree", "--offline", "-p", "xtask", "-e", "normal,build", "--prefix", "none"]).output().expect("cargo tree runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let tree = String::from_utf8_lossy(&out.stdout);
    assert!(tree.contains("zip"), "cargo tree printed no dependency of xtask: {tree}");
    for needs_libclang in ["bindgen", "clang-sys", "fmi-sys", "agv-fmu"] {
        assert!(!tree.lines().any(|l| l.starts_with(&format!("{needs_libclang} "))), "xtask depends on {needs_libclang}:\n{tree}");
    }
}
