//! modelDescription.xml (FMI 2.0 and 3.0) and the documentation page, generated from a model's variable table.

use crate::model::ModelInfo;
use crate::numbering::Numbering;
use crate::variable::{Causality, VarType, Variability, Variable, UNITS};
use crate::xml::Document;
use std::fmt::Write as _;

/// The FMI versions a model is exported for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FmiVersion {
    /// FMI 2.0 Co-Simulation.
    V2,
    /// FMI 3.0 Co-Simulation.
    V3,
}

/// Log categories, declared in the model description and used by the FMI layer.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logEvents", "Initialization, steps and other events (with debug logging on)"),
    ("logStatusWarning", "Calls answered with a warning"),
    ("logStatusDiscard", "Steps discarded"),
    ("logStatusError", "Calls refused or failed, with the reason"),
    ("logStatusFatal", "Unrecoverable errors"),
];

/// Escapes text for the HTML documentation page.
fn xml(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// Shortest text that reads back to the same f64.
fn number(value: f64) -> String {
    format!("{value:?}")
}

fn variability(v: &Variable) -> &'static str {
    match v.variability {
        Variability::Fixed => "fixed",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

/// The units a table uses, in the order of [`UNITS`].
fn used_units(info: &ModelInfo) -> Vec<(&'static str, [i32; 8])> {
    UNITS.iter().copied().filter(|(name, _)| info.variables.iter().any(|v| v.unit == *name)).collect()
}

fn unit_definitions(info: &ModelInfo, doc: &mut Document) {
    let units = used_units(info);
    if units.is_empty() {
        return;
    }
    doc.open("UnitDefinitions", &[]);
    for (name, exponents) in units {
        doc.open("Unit", &[("name", name)]);
        let values: Vec<String> = exponents.iter().map(i32::to_string).collect();
        let base: Vec<(&str, &str)> = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"]
            .into_iter()
            .zip(&values)
            .filter(|(_, e)| *e != "0")
            .map(|(symbol, e)| (symbol, e.as_str()))
            .collect();
        doc.empty("BaseUnit", &base);
        doc.close("Unit");
    }
    doc.close("UnitDefinitions");
}

/// FMI 3 type name for a unit (variables reference their unit through a type, which every importer reads).
fn type_name(unit: &str) -> String {
    let mut name = String::from("Float64_");
    for c in unit.chars() {
        name.push(match c {
            '/' => '_',
            '.' => 'x',
            '(' | ')' => '_',
            c => c,
        });
    }
    name
}

fn log_categories(doc: &mut Document) {
    doc.open("LogCategories", &[]);
    for (name, description) in LOG_CATEGORIES {
        doc.empty("Category", &[("name", name), ("description", description)]);
    }
    doc.close("LogCategories");
}

fn default_experiment(info: &ModelInfo, doc: &mut Document) {
    let (start, stop, step) = (info.default_experiment)();
    let (start, stop, step) = (number(start), number(stop), number(step));
    doc.empty("DefaultExperiment", &[("startTime", &start), ("stopTime", &stop), ("stepSize", &step)]);
}

/// The start value as the description writes it; outputs have none (they are calculated).
fn start_value(v: &Variable) -> Option<String> {
    if v.causality == Causality::Output {
        return None;
    }
    Some(match v.ty {
        VarType::Real => number(v.start),
        VarType::Integer => format!("{}", v.start as i32),
        VarType::Boolean => (if v.start != 0.0 { "true" } else { "false" }).to_string(),
    })
}

/// The variables that are outputs, with their value references.
fn outputs(info: &ModelInfo) -> Vec<(usize, &Variable)> {
    info.variables.iter().enumerate().filter(|(_, v)| v.causality == Causality::Output).collect()
}

/// `dependencies` and `dependenciesKind` of a list of value references, each shifted by `base` (FMI 2 counts
/// variables from 1).
fn dependency_lists(deps: &[u32], base: u32) -> (String, String) {
    let indices: Vec<String> = deps.iter().map(|d| (d + base).to_string()).collect();
    (indices.join(" "), vec!["dependent"; deps.len()].join(" "))
}

/// Opens `<fmiModelDescription>` of FMI `version`, whose instance token attribute is `token_name` (FMI 2's
/// `guid`, FMI 3's `instantiationToken`), with `more` after the attributes both versions have.
fn open_description(doc: &mut Document, info: &ModelInfo, version: &str, token_name: &str, more: &[(&str, &str)]) {
    let token = info.token();
    let mut attributes = vec![
        ("fmiVersion", version),
        ("modelName", info.name),
        (token_name, &token),
        ("description", info.description),
        ("generationTool", "agv cargo xtask fmu"),
        ("variableNamingConvention", "flat"),
    ];
    attributes.extend_from_slice(more);
    doc.open("fmiModelDescription", &attributes);
}

/// The attributes a variable has in both versions, in order: name, value reference `reference`, causality,
/// variability and, for an output, `initial`.
fn variable_attributes<'a>(v: &'a Variable, reference: &'a str) -> Vec<(&'a str, &'a str)> {
    let mut attributes = vec![
        ("name", v.name),
        ("valueReference", reference),
        ("causality", v.causality.name()),
        ("variability", variability(v)),
    ];
    if v.causality == Causality::Output {
        attributes.push(("initial", "calculated"));
    }
    attributes
}

/// The FMI 2.0 model description.
pub fn fmi2(info: &ModelInfo) -> String {
    let mut doc = Document::new();
    open_description(&mut doc, info, "2.0", "guid", &[("numberOfEventIndicators", "0")]);
    doc.empty(
        "CoSimulation",
        &[
            ("modelIdentifier", info.name),
            ("canHandleVariableCommunicationStepSize", "true"),
            ("canGetAndSetFMUstate", "true"),
            ("canSerializeFMUstate", "true"),
            ("canNotUseMemoryManagementFunctions", "true"),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ],
    );
    unit_definitions(info, &mut doc);
    log_categories(&mut doc);
    default_experiment(info, &mut doc);
    doc.open("ModelVariables", &[]);
    for (vr, v) in info.variables.iter().enumerate() {
        doc.comment(&format!(" index {} ", vr + 1));
        let reference = vr.to_string();
        let mut attributes = variable_attributes(v, &reference);
        attributes.push(("description", v.description));
        doc.open("ScalarVariable", &attributes);
        let start = start_value(v);
        let mut type_attributes: Vec<(&str, &str)> = start.iter().map(|s| ("start", s.as_str())).collect();
        if v.ty == VarType::Real && !v.unit.is_empty() {
            type_attributes.push(("unit", v.unit));
        }
        doc.empty(v.ty.fmi2_name(), &type_attributes);
        doc.close("ScalarVariable");
    }
    doc.close("ModelVariables");
    doc.open("ModelStructure", &[]);
    // FMI 2 ModelStructure uses 1-based indices into ModelVariables.
    for (section, dependencies) in [("Outputs", false), ("InitialUnknowns", true)] {
        doc.open(section, &[]);
        for (vr, v) in outputs(info) {
            let deps = if dependencies { initial_dependencies(info, v) } else { v.depends_on.clone() };
            let (indices, kinds) = dependency_lists(&deps, 1);
            let index = (vr + 1).to_string();
            doc.empty("Unknown", &[("index", &index), ("dependencies", &indices), ("dependenciesKind", &kinds)]);
        }
        doc.close(section);
    }
    doc.close("ModelStructure");
    doc.close("fmiModelDescription");
    doc.finish()
}

/// The knowns an output's initial value may depend on: every parameter (the initial state is built from them)
/// and the inputs it reads directly. Without the attribute FMI would read "depends on every known", inputs
/// included, and an importer such as OMSimulator would see an algebraic loop through the plant's inputs.
fn initial_dependencies(info: &ModelInfo, output: &Variable) -> Vec<u32> {
    let mut deps: Vec<u32> = info
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Parameter)
        .map(|(vr, _)| vr as u32)
        .collect();
    deps.extend(&output.depends_on);
    deps.sort_unstable();
    deps
}

/// The FMI 3.0 model description.
pub fn fmi3(info: &ModelInfo) -> String {
    let mut doc = Document::new();
    open_description(&mut doc, info, "3.0", "instantiationToken", &[]);
    doc.empty(
        "CoSimulation",
        &[
            ("modelIdentifier", info.name),
            ("canHandleVariableCommunicationStepSize", "true"),
            ("canGetAndSetFMUState", "true"),
            ("canSerializeFMUState", "true"),
            ("hasEventMode", "false"),
            ("providesIntermediateUpdate", "false"),
            ("canReturnEarlyAfterIntermediateUpdate", "false"),
        ],
    );
    unit_definitions(info, &mut doc);
    let units = used_units(info);
    if !units.is_empty() {
        doc.open("TypeDefinitions", &[]);
        for (unit, _) in units {
            doc.empty("Float64Type", &[("name", &type_name(unit)), ("unit", unit)]);
        }
        doc.close("TypeDefinitions");
    }
    log_categories(&mut doc);
    default_experiment(info, &mut doc);
    doc.open("ModelVariables", &[]);
    let time = Numbering::Fmi3.time().expect("FMI 3 has time").to_string();
    doc.empty(
        "Float64",
        &[
            ("name", "time"),
            ("valueReference", &time),
            ("causality", "independent"),
            ("variability", "continuous"),
            ("description", "Simulation time"),
        ],
    );
    for (vr, v) in info.variables.iter().enumerate() {
        let element = match v.ty {
            VarType::Real => "Float64",
            VarType::Integer => "Int32",
            VarType::Boolean => "Boolean",
        };
        let (reference, start, declared) = (Numbering::Fmi3.vr(vr).to_string(), start_value(v), type_name(v.unit));
        let mut attributes = variable_attributes(v, &reference);
        if let Some(start) = &start {
            attributes.push(("start", start));
        }
        if v.ty == VarType::Real && !v.unit.is_empty() {
            // The unit through the declared type only: OMSimulator (v3.0.0-114) carries to its connectors only
            // units on the variable itself, but fmi-schema 0.8 (the `fmi` crate) refuses `unit` on a Float64
            // variable, which the standard allows; an FMU that the Rust importer cannot load is the worse trap.
            attributes.push(("declaredType", &declared));
        }
        attributes.push(("description", v.description));
        doc.empty(element, &attributes);
    }
    doc.close("ModelVariables");
    doc.open("ModelStructure", &[]);
    for (element, dependencies) in [("Output", false), ("InitialUnknown", true)] {
        for (vr, v) in outputs(info) {
            let deps = if dependencies { initial_dependencies(info, v) } else { v.depends_on.clone() };
            let (references, kinds) = dependency_lists(&deps, Numbering::Fmi3.vr(0));
            let reference = Numbering::Fmi3.vr(vr).to_string();
            doc.empty(
                element,
                &[("valueReference", &reference), ("dependencies", &references), ("dependenciesKind", &kinds)],
            );
        }
    }
    doc.close("ModelStructure");
    doc.close("fmiModelDescription");
    doc.finish()
}

/// documentation/index.html: the interface as a table.
pub fn documentation(info: &ModelInfo) -> String {
    let mut out = String::new();
    let _ = write!(
        out,
        "<!DOCTYPE html>\n<html><head><meta \
        charset=\"utf-8\"><title>{0}</title></head><body>\n<h1>{0}</h1>\n<p>{1}</p>\n",
        info.name,
        xml(info.description)
    );
    for paragraph in info.documentation {
        let _ = writeln!(out, "<p>{}</p>", xml(paragraph));
    }
    let (start, stop, step) = (info.default_experiment)();
    let _ = writeln!(out, "<p>Default experiment: start {start} s, stop {stop} s, step {step} s.</p>");
    out.push_str(
        "<table border=\"1\" cellpadding=\"3\">\n<tr><th>name</th><th>vr</th><th>causality</th><th>type</th>\
         <th>start</th><th>unit</th><th>description</th></tr>\n",
    );
    for (vr, [name, causality, ty, start, unit, description]) in table_cells(info).into_iter().enumerate() {
        let cells = [name, vr.to_string(), causality, ty, start, xml(&unit), xml(&description)];
        let _ = writeln!(out, "<tr><td>{}</td></tr>", cells.join("</td><td>"));
    }
    out.push_str("</table>\n</body></html>\n");
    out
}

/// The model description of `version`.
pub fn model_description(info: &ModelInfo, version: FmiVersion) -> String {
    match version {
        FmiVersion::V2 => fmi2(info),
        FmiVersion::V3 => fmi3(info),
    }
}

/// The model's reference page for the book (`book/src/fmus/reference/NAME.md`; `cargo xtask fmu` checks the
/// committed copy): its description, documentation paragraphs, default experiment and variable table, in
/// Markdown, from the same [`ModelInfo`] as the model description and `documentation/index.html`.
pub fn reference_page(info: &ModelInfo) -> String {
    let mut out = format!("# {}\n\n{}.\n\n", info.name, info.description);
    for paragraph in info.documentation {
        let _ = writeln!(out, "{}\n", markdown_text(paragraph));
    }
    let (start, stop, step) = (info.default_experiment)();
    let _ = writeln!(out, "Default experiment: start {start} s, stop {stop} s, step {step} s.\n");
    out.push_str("## Variables\n\nThe value reference of a variable is its row number, from 0.\n\n");
    out.push_str(&markdown_table(info));
    out
}

/// `text` with the characters Markdown would read as markup escaped.
fn markdown_text(text: &str) -> String {
    text.replace('|', "\\|").replace('*', "\\*").replace('_', "\\_").replace('<', "&lt;")
}

/// Each variable's cells of the documentation's tables, unescaped: name, causality, type, start, unit and
/// description.
fn table_cells(info: &ModelInfo) -> Vec<[String; 6]> {
    let cells = |v: &Variable| {
        let start = start_value(v).unwrap_or_default();
        let ty = format!("{:?}", v.ty);
        [v.name.to_string(), v.causality.name().to_string(), ty, start, v.unit.to_string(), v.description.to_string()]
    };
    info.variables.iter().map(cells).collect()
}

/// The interface as a Markdown table (the reference page's).
fn markdown_table(info: &ModelInfo) -> String {
    let mut out = String::from(
        "| name | causality | type | start | unit | description |\n| --- | --- | --- | --- | --- | --- |\n",
    );
    for [name, causality, ty, start, unit, description] in table_cells(info) {
        let cells = [format!("`{name}`"), causality, ty, start, unit, markdown_text(&description)];
        let _ = writeln!(out, "| {} |", cells.join(" | "));
    }
    out
}
