//! `cargo xtask fmu`: release binaries, model descriptions from the variable tables, and the zipped FMUs
//! target/fmu/{2.0,3.0}/<Model>.fmu.
//!
//! xtask does not link agv-fmu (its fmi-sys runs bindgen, which needs libclang, and xtask must build on a
//! fresh machine to install it): the descriptions come from agv-fmu's own `agv-fmu-files` program.

use crate::{root, run};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use zip::write::SimpleFileOptions;

/// FMI versions: folder under target/fmu, suffix of the description files, binaries platform folder.
const VERSIONS: [(&str, &str, &str); 2] = [("2.0", "fmi2", "linux64"), ("3.0", "fmi3", "x86_64-linux")];

fn target_dir() -> PathBuf {
    std::env::var("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|_| root().join("target"))
}

fn read(path: &Path) -> Result<Vec<u8>, String> {
    std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))
}

fn write_fmu(path: &Path, entries: &[(String, Vec<u8>)]) -> Result<(), String> {
    std::fs::create_dir_all(path.parent().unwrap()).map_err(|e| e.to_string())?;
    let file = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated).unix_permissions(0o644);
    for (name, bytes) in entries {
        zip.start_file(name.as_str(), options).map_err(|e| e.to_string())?;
        zip.write_all(bytes).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(())
}

/// Writes the descriptions of every model into target/fmu/files and returns (feature, model name) pairs.
fn generate_files(cargo: &str, files: &Path) -> Result<Vec<(String, String)>, String> {
    run(Command::new(cargo).current_dir(root()).args(["run", "--release", "--quiet", "-p", "agv-fmu", "--bin", "agv-fmu-files", "--"]).arg(files))?;
    let manifest = String::from_utf8_lossy(&read(&files.join("models.tsv"))?).into_owned();
    manifest.lines().map(|l| l.split_once('\t').map(|(f, n)| (f.to_string(), n.to_string())).ok_or(format!("bad models.tsv line {l:?}"))).collect()
}

/// Updates modelDescription/<name>.<suffix>.xml when the table changed.
fn update_shipped(name: &str, suffix: &str, xml: &[u8]) -> Result<(), String> {
    let shipped = root().join("modelDescription").join(format!("{name}.{suffix}.xml"));
    if std::fs::read(&shipped).ok().as_deref() != Some(xml) {
        std::fs::write(&shipped, xml).map_err(|e| e.to_string())?;
        eprintln!("xtask: updated {} (commit it)", shipped.display());
    }
    Ok(())
}

/// Builds every model's release library and writes its model descriptions and FMUs.
pub fn build() -> Result<(), String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let target = target_dir();
    let files = target.join("fmu/files");
    for (feature, name) in generate_files(&cargo, &files)? {
        run(Command::new(&cargo).current_dir(root()).args(["build", "--release", "--quiet", "-p", "agv-fmu", "--lib", "--features", &feature]))?;
        let library = read(&target.join("release/libagv_fmu.so"))?;
        let documentation = read(&files.join(format!("{name}.html")))?;
        for (folder, suffix, platform) in VERSIONS {
            let xml = read(&files.join(format!("{name}.{suffix}.xml")))?;
            update_shipped(&name, suffix, &xml)?;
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
    // The system structure of the closed loop, for libcosim, beside the FMI 2 FMUs it names.
    let structure = root().join("cosim/OspSystemStructure.xml");
    std::fs::copy(&structure, target.join("fmu/2.0/OspSystemStructure.xml")).map_err(|e| format!("{}: {e}", structure.display()))?;
    Ok(())
}
