//! `agv-fmu-files DIR`: writes every model's FMI 2 and 3 model description and documentation page into DIR,
//! the book's reference page of each (`NAME.md`, as `book/src/fmus/reference/` holds it), with `models.tsv`
//! (library package, model name per line) and OspSystemStructure.xml, and the text files of AgvClosedLoop.ssp
//! into DIR/ssp. `cargo xtask fmu` runs it after making sure libclang is there, so that xtask itself builds
//! without it (this crate's fmi-sys runs bindgen).

use agv_fmi::description::{self, FmiVersion};
use std::path::PathBuf;
use std::process::ExitCode;

fn write_all(dir: &std::path::Path) -> std::io::Result<()> {
    std::fs::create_dir_all(dir)?;
    let mut manifest = String::new();
    for (package, info) in agv_fmu::models::all() {
        for (version, suffix) in [(FmiVersion::V2, "fmi2"), (FmiVersion::V3, "fmi3")] {
            std::fs::write(
                dir.join(format!("{}.{suffix}.xml", info.name)),
                description::model_description(info, version),
            )?;
        }
        std::fs::write(dir.join(format!("{}.html", info.name)), description::documentation(info))?;
        std::fs::write(dir.join(format!("{}.md", info.name)), description::reference_page(info))?;
        manifest.push_str(&format!("{package}\t{}\n", info.name));
    }
    std::fs::write(dir.join("models.tsv"), manifest)?;
    std::fs::write(dir.join("OspSystemStructure.xml"), agv_fmu::osp::system_structure())?;
    // A fresh folder: the package takes every file in it.
    let ssp = dir.join("ssp");
    if ssp.exists() {
        std::fs::remove_dir_all(&ssp)?;
    }
    for (path, text) in agv_fmu::ssp::files() {
        let path = ssp.join(path);
        std::fs::create_dir_all(path.parent().expect("a file in a folder"))?;
        std::fs::write(path, text)?;
    }
    Ok(())
}

fn main() -> ExitCode {
    let Some(dir) = std::env::args_os().nth(1).map(PathBuf::from) else {
        eprintln!("usage: agv-fmu-files DIR");
        return ExitCode::from(2);
    };
    match write_all(&dir) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("agv-fmu-files: {}: {e}", dir.display());
            ExitCode::FAILURE
        }
    }
}
