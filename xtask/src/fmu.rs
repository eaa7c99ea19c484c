//! `cargo xtask fmu`: release binaries, model descriptions from the variable tables, and the zipped FMUs
//! target/fmu/{2.0,3.0}/<Model>.fmu.

use crate::{root, run};
use agv_fmu::description::{self, FmiVersion};
use agv_fmu::ModelInfo;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use zip::write::SimpleFileOptions;

/// The exported models: Cargo feature of agv-fmu that selects each, and its facts.
pub fn models() -> Vec<(&'static str, &'static ModelInfo)> {
    vec![("controller", &agv_fmu::models::controller::INFO), ("plant", &*agv_fmu::models::plant::INFO)]
}

/// Where the shipped model description of `info` for `version` lives.
pub fn shipped_description(info: &ModelInfo, version: FmiVersion) -> PathBuf {
    let suffix = match version {
        FmiVersion::V2 => "fmi2",
        FmiVersion::V3 => "fmi3",
    };
    root().join("modelDescription").join(format!("{}.{suffix}.xml", info.name))
}

fn write_fmu(path: &Path, info: &ModelInfo, version: FmiVersion, library: &[u8]) -> Result<(), String> {
    std::fs::create_dir_all(path.parent().unwrap()).map_err(|e| e.to_string())?;
    let file = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated).unix_permissions(0o644);
    let platform = match version {
        FmiVersion::V2 => "linux64",
        FmiVersion::V3 => "x86_64-linux",
    };
    let entries: [(String, Vec<u8>); 3] = [
        ("modelDescription.xml".into(), description::model_description(info, version).into_bytes()),
        (format!("binaries/{platform}/{}.so", info.name), library.to_vec()),
        ("documentation/index.html".into(), description::documentation(info).into_bytes()),
    ];
    for (name, bytes) in entries {
        zip.start_file(name, options).map_err(|e| e.to_string())?;
        zip.write_all(&bytes).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(())
}

/// Builds every model's release library and writes its model descriptions and FMUs.
pub fn build() -> Result<(), String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let target = std::env::var("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|_| root().join("target"));
    for (feature, info) in models() {
        run(Command::new(&cargo).current_dir(root()).args(["build", "--release", "--quiet", "-p", "agv-fmu", "--features", feature]))?;
        let library_path = target.join("release/libagv_fmu.so");
        let library = std::fs::read(&library_path).map_err(|e| format!("{}: {e}", library_path.display()))?;
        for (version, folder) in [(FmiVersion::V2, "2.0"), (FmiVersion::V3, "3.0")] {
            let xml = description::model_description(info, version);
            let shipped = shipped_description(info, version);
            std::fs::create_dir_all(shipped.parent().unwrap()).map_err(|e| e.to_string())?;
            if std::fs::read_to_string(&shipped).ok().as_deref() != Some(xml.as_str()) {
                std::fs::write(&shipped, &xml).map_err(|e| e.to_string())?;
                eprintln!("xtask: updated {} (commit it)", shipped.display());
            }
            let fmu = target.join("fmu").join(folder).join(format!("{}.fmu", info.name));
            write_fmu(&fmu, info, version, &library)?;
            eprintln!("xtask: wrote {}", fmu.display());
        }
    }
    // The system structure of the closed loop, for libcosim, beside the FMI 2 FMUs it names.
    let structure = root().join("cosim/OspSystemStructure.xml");
    std::fs::copy(&structure, target.join("fmu/2.0/OspSystemStructure.xml")).map_err(|e| format!("{}: {e}", structure.display()))?;
    Ok(())
}
