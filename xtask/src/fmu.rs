//! `cargo xtask fmu`: release binaries, model descriptions from the variable tables, and the zipped FMUs
//! `target/fmu/{2.0,3.0}/<Model>.fmu`.
//!
//! xtask does not link agv-fmu (its fmi-sys runs bindgen, which needs libclang, and xtask must build on a
//! fresh machine to install it): the descriptions come from agv-fmu's own `agv-fmu-files` program.
//!
//! The binaries are built against glibc 2.17 (the manylinux2014 baseline: Ubuntu 20.04, Debian 11, RHEL 7 to 9
//! load them) with cargo-zigbuild and the zig toolchain of the `ziglang` wheel, both pinned in the venv.

use crate::{root, run, target_dir};
use std::io::Write;
use std::path::{Path, PathBuf};

use std::process::Command;
use zip::write::SimpleFileOptions;

/// FMI versions: folder under target/fmu, suffix of the description files, binaries platform folder.
const VERSIONS: [(&str, &str, &str); 2] = [("2.0", "fmi2", "linux64"), ("3.0", "fmi3", "x86_64-linux")];

fn read(path: &Path) -> Result<Vec<u8>, String> {
    std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))
}

fn write_fmu(path: &Path, entries: &[(String, Vec<u8>)]) -> Result<(), String> {
    std::fs::create_dir_all(path.parent().unwrap()).map_err(|e| e.to_string())?;
    let file = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options =
        SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated).unix_permissions(0o644);
    for (name, bytes) in entries {
        zip.start_file(name.as_str(), options).map_err(|e| e.to_string())?;
        zip.write_all(bytes).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(())
}

/// Writes the descriptions of every model into target/fmu/files and returns (library package, model name) pairs.
fn generate_files(cargo: &str, files: &Path) -> Result<Vec<(String, String)>, String> {
    run(Command::new(cargo)
        .current_dir(root())
        .args(["run", "--release", "--quiet", "-p", "agv-fmu", "--bin", "agv-fmu-files", "--"])
        .arg(files))?;
    let manifest = String::from_utf8_lossy(&read(&files.join("models.tsv"))?).into_owned();
    manifest
        .lines()
        .map(|l| {
            l.split_once('\t').map(|(f, n)| (f.to_string(), n.to_string())).ok_or(format!("bad models.tsv line {l:?}"))
        })
        .collect()
}

/// What to do with the files committed beside the tables and generated from them:
/// `modelDescription/<name>.<suffix>.xml` and the book's `book/src/fmus/reference/<name>.md`.
#[derive(Clone, Copy, PartialEq)]
pub enum Shipped {
    /// Fail when one differs from what its table generates (`cargo xtask test`, `cargo xtask fmu`).
    Check,
    /// Rewrite the ones that differ (`cargo xtask fmu --bless`).
    Bless,
}

/// Checks (or, blessing, rewrites) the committed file at `path` (under the root) against what its table
/// generates; returns the file's path when it differs and is left as it is.
fn shipped(path: &str, generated: &[u8], mode: Shipped) -> Result<Option<PathBuf>, String> {
    let path = root().join(path);
    let old = std::fs::read(&path).ok();
    if old.as_deref() == Some(generated) {
        return Ok(None);
    }
    if mode == Shipped::Check {
        return Ok(Some(path));
    }
    if let Some(old) = old {
        let moved = moved_references(&String::from_utf8_lossy(&old), &String::from_utf8_lossy(generated));
        if !moved.is_empty() {
            return Err(format!(
                "{}: the table moves or drops value references, which would rewire every SSP file, OSP structure and \
                 script that names them: {}; append new rows at the end of their table instead (to renumber on \
                 purpose, delete the file and bless again)",
                path.display(),
                moved.join(", ")
            ));
        }
    }
    std::fs::write(&path, generated).map_err(|e| format!("{}: {e}", path.display()))?;
    eprintln!("xtask: blessed {} (commit it)", path.display());
    Ok(None)
}

/// The variables of model description `old` whose value reference `new` changes or lacks, as "name: 12 -> 13"
/// (or "name: 12 -> none"). Other files have no variables, so nothing moves in them.
fn moved_references(old: &str, new: &str) -> Vec<String> {
    let references = |xml: &str| -> Vec<(String, String)> {
        xml.split(" name=\"")
            .skip(1)
            .filter_map(|rest| {
                let (name, rest) = rest.split_once('"')?;
                let vr = rest.strip_prefix(" valueReference=\"")?.split_once('"')?.0;
                Some((name.to_string(), vr.to_string()))
            })
            .collect()
    };
    let now: std::collections::HashMap<String, String> = references(new).into_iter().collect();
    references(old)
        .into_iter()
        .filter(|(name, vr)| now.get(name) != Some(vr))
        .map(|(name, vr)| format!("{name}: {vr} -> {}", now.get(&name).map_or("none", String::as_str)))
        .collect()
}

/// The target triple with the glibc version cargo-zigbuild links against.
const BASELINE: &str = "x86_64-unknown-linux-gnu.2.17";

/// zig's own C headers, in the `ziglang` package of the venv whose python is `python`.
fn zig_include(python: &Path) -> Result<PathBuf, String> {
    let lib = python.parent().and_then(Path::parent).ok_or("the venv has no lib folder")?.join("lib");
    let found = std::fs::read_dir(&lib)
        .map_err(|e| format!("{}: {e}", lib.display()))?
        .filter_map(|e| e.ok())
        .map(|e| e.path().join("site-packages/ziglang/lib/include"))
        .find(|p| p.is_dir());
    found.ok_or(format!("no ziglang in {}: the venv lacks the pinned ziglang", lib.display()))
}

/// `cargo zigbuild` of the models' libraries (`packages`) against glibc 2.17, in one build.
fn zigbuild(python: &Path, packages: &[&str]) -> Result<(), String> {
    let bin = python.parent().ok_or("the venv's python has no folder")?;
    let path = format!("{}:{}", bin.display(), std::env::var("PATH").unwrap_or_default());
    // bindgen (fmi-sys's types) runs on this machine's headers; zig's sysroot hides them from it.
    let bindgen = format!("-I{} -I/usr/include/x86_64-linux-gnu -I/usr/include", zig_include(python)?.display());
    run(Command::new(bin.join("cargo-zigbuild"))
        .current_dir(root())
        .env("PATH", path)
        .env("BINDGEN_EXTRA_CLANG_ARGS_x86_64-unknown-linux-gnu", bindgen)
        .args(["zigbuild", "--release", "--quiet", "--lib", "--target", BASELINE])
        .args(packages.iter().flat_map(|p| ["-p", p])))
}

/// Builds every model's release library (against glibc 2.17, with the venv of `python`) and writes its model
/// descriptions and FMUs; then fails if a shipped description differs from its table, unless `mode` blesses it.
pub fn build(python: &Path, mode: Shipped) -> Result<(), String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let target = target_dir();
    let files = target.join("fmu/files");
    let models = generate_files(&cargo, &files)?;
    let mut stale = Vec::new();
    zigbuild(python, &models.iter().map(|(package, _)| package.as_str()).collect::<Vec<_>>())?;
    for (package, name) in &models {
        let library = format!("lib{}.so", package.replace('-', "_"));
        let library = read(&target.join("x86_64-unknown-linux-gnu/release").join(library))?;
        let documentation = read(&files.join(format!("{name}.html")))?;
        let page = read(&files.join(format!("{name}.md")))?;
        stale.extend(shipped(&format!("book/src/fmus/reference/{name}.md"), &page, mode)?);
        for (folder, suffix, platform) in VERSIONS {
            let xml = read(&files.join(format!("{name}.{suffix}.xml")))?;
            stale.extend(shipped(&format!("modelDescription/{name}.{suffix}.xml"), &xml, mode)?);
            let fmu = target.join("fmu").join(folder).join(format!("{name}.fmu"));
            let entries = [
                ("modelDescription.xml".to_string(), xml),
                (format!("binaries/{platform}/{name}.so"), library.clone()),
                ("documentation/index.html".to_string(), documentation.clone()),
            ];
            write_fmu(&fmu, &entries)?;
            eprintln!("xtask: wrote {}", fmu.display());
        }
    }
    write_ssp(&target, &files)?;
    // The system structure of the closed loop, for libcosim, beside the FMI 2 FMUs it names, and its copy in
    // cosim/.
    let structure = read(&files.join("OspSystemStructure.xml"))?;
    stale.extend(shipped("cosim/OspSystemStructure.xml", &structure, mode)?);
    let beside = target.join("fmu/2.0/OspSystemStructure.xml");
    std::fs::write(&beside, &structure).map_err(|e| format!("{}: {e}", beside.display()))?;
    if stale.is_empty() {
        return Ok(());
    }
    let list: Vec<String> = stale.iter().map(|p| p.display().to_string()).collect();
    Err(format!(
        "the shipped model descriptions or reference pages differ from their tables: {}; \
         if the table's change is meant, run `cargo xtask fmu --bless` and commit them",
        list.join(", ")
    ))
}

/// Every file under `dir` as (path under `prefix`, bytes).
fn collect(dir: &Path, prefix: &str, entries: &mut Vec<(String, Vec<u8>)>) -> Result<(), String> {
    for entry in std::fs::read_dir(dir).map_err(|e| format!("{}: {e}", dir.display()))? {
        let path = entry.map_err(|e| e.to_string())?.path();
        let name =
            format!("{prefix}{}", path.file_name().and_then(|n| n.to_str()).ok_or("a file name that is not UTF-8")?);
        if path.is_dir() {
            collect(&path, &format!("{name}/"), entries)?;
        } else {
            entries.push((name, read(&path)?));
        }
    }
    Ok(())
}

/// target/fmu/2.0/AgvClosedLoop.ssp from the FMI 2 FMUs just written.
fn write_ssp(target: &Path, files: &Path) -> Result<(), String> {
    let folder = target.join("fmu/2.0");
    // agv-fmu-files wrote the text files from the tables; the package holds the FMUs that its SSD names.
    let mut entries = Vec::new();
    collect(&files.join("ssp"), "", &mut entries)?;
    let ssd = String::from_utf8_lossy(&read(&files.join("ssp/SystemStructure.ssd"))?).into_owned();
    for entry in std::fs::read_dir(&folder).map_err(|e| format!("{}: {e}", folder.display()))? {
        let name = entry.map_err(|e| e.to_string())?.file_name().to_string_lossy().into_owned();
        let resource = format!("resources/{name}");
        if name.ends_with(".fmu") && ssd.contains(&format!("source=\"{resource}\"")) {
            entries.push((resource, read(&folder.join(&name))?));
        }
    }
    entries.sort();
    let ssp = folder.join("AgvClosedLoop.ssp");
    write_fmu(&ssp, &entries)?;
    eprintln!("xtask: wrote {}", ssp.display());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::moved_references;

    #[test]
    fn a_bless_may_append_variables_but_not_move_them() {
        let old = r#"<ScalarVariable name="a" valueReference="0" causality="output"/>
            <Float64 name="b" valueReference="1"/><Unit name="m">"#;
        let appended = format!("{old}<Boolean name=\"c\" valueReference=\"2\"/>");
        assert!(moved_references(old, &appended).is_empty());
        let inserted = r#"<ScalarVariable name="c" valueReference="0"/><ScalarVariable name="a" valueReference="1"/>
            <Float64 name="b" valueReference="2"/>"#;
        assert_eq!(moved_references(old, inserted), vec!["a: 0 -> 1", "b: 1 -> 2"]);
        assert_eq!(moved_references(old, r#"<Float64 name="b" valueReference="1"/>"#), vec!["a: 0 -> none"]);
    }
}
