//! The model descriptions against their tables: the shipped copies, the units, the book's reference pages
//! and the ModelStructure.

use agv_fmi::description::{fmi2, fmi3, model_description, reference_page, FmiVersion};
use agv_fmi::variable::{Causality, UNITS};

/// The model descriptions shipped in modelDescription/ are what the tables generate (run
/// `cargo xtask fmu --bless` and commit when a table changes).
#[test]
fn shipped_model_descriptions_match_the_tables() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().join("modelDescription");
    for (_, info) in agv_fmu::models::all() {
        for (version, suffix) in [(FmiVersion::V2, "fmi2"), (FmiVersion::V3, "fmi3")] {
            let path = root.join(format!("{}.{suffix}.xml", info.name));
            let shipped = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            assert!(
                shipped == model_description(info, version),
                "{} differs from its table: run `cargo xtask fmu --bless`",
                path.display()
            );
        }
    }
}

/// A unit the XML uses but does not define fails fmpy's validation: every table's units are in [`UNITS`].
#[test]
fn every_unit_a_table_uses_is_defined() {
    for (_, info) in agv_fmu::models::all() {
        for v in info.variables.iter().filter(|v| !v.unit.is_empty()) {
            assert!(UNITS.iter().any(|(name, _)| *name == v.unit), "{}: {} has no unit definition", info.name, v.unit);
        }
    }
}

/// The book's page of each model is what its table generates (`cargo xtask fmu --bless` rewrites it).
#[test]
fn the_books_reference_pages_are_the_tables() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().join("book/src/fmus/reference");
    for (_, info) in agv_fmu::models::all() {
        let path = root.join(format!("{}.md", info.name));
        let page = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(
            page == reference_page(info),
            "{} differs from its table: run `cargo xtask fmu --bless`",
            path.display()
        );
    }
}

#[test]
fn structure_lists_every_output_once_and_cites_the_paper() {
    let info = &*agv_fmu_controller_model::INFO;
    let xml = fmi2(info);
    let outputs = info.variables.iter().filter(|v| v.causality == Causality::Output).count();
    assert_eq!(xml.matches("<Unknown index=").count(), 2 * outputs);
    assert!(xml.contains("(eq. 10)") && xml.contains("(eq. 4)"));
    assert!(fmi3(info).contains("causality=\"independent\""));
    assert_eq!(info.token(), info.token());
    assert!(info.token().starts_with('{') && info.token().len() == 38, "{}", info.token());
}
