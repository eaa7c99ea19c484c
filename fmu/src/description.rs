//! modelDescription.xml (FMI 2.0 and 3.0) and the documentation page, generated from a model's variable table.

use crate::model::ModelInfo;
use crate::variable::{Causality, VarType, Variability, Variable, UNITS};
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

/// Escapes text for an XML attribute or element.
fn xml(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// Shortest text that reads back to the same f64.
fn number(value: f64) -> String {
    format!("{value:?}")
}

fn causality(v: &Variable) -> &'static str {
    match v.causality {
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
    }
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

fn unit_definitions(info: &ModelInfo, out: &mut String) {
    let units = used_units(info);
    if units.is_empty() {
        return;
    }
    out.push_str("  <UnitDefinitions>\n");
    for (name, exponents) in units {
        let mut base = String::new();
        for (symbol, e) in ["kg", "m", "s", "A", "K", "mol", "cd", "rad"].iter().zip(exponents) {
            if e != 0 {
                let _ = write!(base, " {symbol}=\"{e}\"");
            }
        }
        let _ = writeln!(out, "    <Unit name=\"{}\">\n      <BaseUnit{base}/>\n    </Unit>", xml(name));
    }
    out.push_str("  </UnitDefinitions>\n");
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

fn log_categories(out: &mut String) {
    out.push_str("  <LogCategories>\n");
    for (name, description) in LOG_CATEGORIES {
        let _ = writeln!(out, "    <Category name=\"{name}\" description=\"{}\"/>", xml(description));
    }
    out.push_str("  </LogCategories>\n");
}

fn default_experiment(info: &ModelInfo, out: &mut String) {
    let (start, stop, step) = (info.default_experiment)();
    let _ = writeln!(out, "  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\" stepSize=\"{}\"/>", number(start), number(stop), number(step));
}

fn start_attribute(v: &Variable) -> String {
    if v.causality == Causality::Output {
        return String::new();
    }
    let value = match v.ty {
        VarType::Real => number(v.start),
        VarType::Integer => format!("{}", v.start as i32),
        VarType::Boolean => (if v.start != 0.0 { "true" } else { "false" }).to_string(),
    };
    format!(" start=\"{value}\"")
}

/// The FMI 2.0 model description.
pub fn fmi2(info: &ModelInfo) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
    let _ = writeln!(
        out,
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{0}\" guid=\"{1}\" description=\"{2}\" generationTool=\"agv cargo xtask fmu\" variableNamingConvention=\"flat\" numberOfEventIndicators=\"0\">",
        info.name,
        info.token(),
        xml(info.description)
    );
    let _ = writeln!(out, "  <CoSimulation modelIdentifier=\"{}\" canHandleVariableCommunicationStepSize=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" canNotUseMemoryManagementFunctions=\"true\" canBeInstantiatedOnlyOncePerProcess=\"false\"/>", info.name);
    unit_definitions(info, &mut out);
    log_categories(&mut out);
    default_experiment(info, &mut out);
    out.push_str("  <ModelVariables>\n");
    for (vr, v) in info.variables.iter().enumerate() {
        let initial = if v.causality == Causality::Output { " initial=\"calculated\"" } else { "" };
        let _ = writeln!(out, "    <!-- index {} -->", vr + 1);
        let _ = writeln!(out, "    <ScalarVariable name=\"{}\" valueReference=\"{vr}\" causality=\"{}\" variability=\"{}\"{initial} description=\"{}\">", v.name, causality(v), variability(v), xml(v.description));
        let (element, unit) = match v.ty {
            VarType::Real if !v.unit.is_empty() => ("Real", format!(" unit=\"{}\"", xml(v.unit))),
            VarType::Real => ("Real", String::new()),
            VarType::Integer => ("Integer", String::new()),
            VarType::Boolean => ("Boolean", String::new()),
        };
        let _ = writeln!(out, "      <{element}{}{unit}/>\n    </ScalarVariable>", start_attribute(v));
    }
    out.push_str("  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n");
    let outputs: Vec<(usize, &Variable)> = info.variables.iter().enumerate().filter(|(_, v)| v.causality == Causality::Output).collect();
    for (vr, v) in &outputs {
        // FMI 2 ModelStructure uses 1-based indices into ModelVariables.
        let deps: Vec<String> = v.depends_on.iter().map(|d| (d + 1).to_string()).collect();
        let kinds: Vec<&str> = v.depends_on.iter().map(|_| "dependent").collect();
        let _ = writeln!(out, "      <Unknown index=\"{}\" dependencies=\"{}\" dependenciesKind=\"{}\"/>", vr + 1, deps.join(" "), kinds.join(" "));
    }
    out.push_str("    </Outputs>\n    <InitialUnknowns>\n");
    for (vr, v) in &outputs {
        let deps: Vec<String> = initial_dependencies(info, v).iter().map(|d| (d + 1).to_string()).collect();
        let kinds: Vec<&str> = deps.iter().map(|_| "dependent").collect();
        let _ = writeln!(out, "      <Unknown index=\"{}\" dependencies=\"{}\" dependenciesKind=\"{}\"/>", vr + 1, deps.join(" "), kinds.join(" "));
    }
    out.push_str("    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n");
    out
}

/// The knowns an output's initial value may depend on: every parameter (the initial state is built from them)
/// and the inputs it reads directly. Without the attribute FMI would read "depends on every known", inputs
/// included, and an importer such as OMSimulator would see an algebraic loop through the plant's inputs.
fn initial_dependencies(info: &ModelInfo, output: &Variable) -> Vec<u32> {
    let mut deps: Vec<u32> = info.variables.iter().enumerate().filter(|(_, v)| v.causality == Causality::Parameter).map(|(vr, _)| vr as u32).collect();
    deps.extend(&output.depends_on);
    deps.sort_unstable();
    deps
}

/// Value reference of the FMI 3 independent variable `time` (after the table's own).
pub fn time_vr(info: &ModelInfo) -> u32 {
    info.variables.len() as u32
}

/// The FMI 3.0 model description.
pub fn fmi3(info: &ModelInfo) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
    let _ = writeln!(
        out,
        "<fmiModelDescription fmiVersion=\"3.0\" modelName=\"{0}\" instantiationToken=\"{1}\" description=\"{2}\" generationTool=\"agv cargo xtask fmu\" variableNamingConvention=\"flat\">",
        info.name,
        info.token(),
        xml(info.description)
    );
    let _ = writeln!(out, "  <CoSimulation modelIdentifier=\"{}\" canHandleVariableCommunicationStepSize=\"true\" canGetAndSetFMUState=\"true\" canSerializeFMUState=\"true\" hasEventMode=\"false\" providesIntermediateUpdate=\"false\" canReturnEarlyAfterIntermediateUpdate=\"false\"/>", info.name);
    unit_definitions(info, &mut out);
    let units = used_units(info);
    if !units.is_empty() {
        out.push_str("  <TypeDefinitions>\n");
        for (unit, _) in units {
            let _ = writeln!(out, "    <Float64Type name=\"{}\" unit=\"{}\"/>", type_name(unit), xml(unit));
        }
        out.push_str("  </TypeDefinitions>\n");
    }
    log_categories(&mut out);
    default_experiment(info, &mut out);
    out.push_str("  <ModelVariables>\n");
    let _ = writeln!(out, "    <Float64 name=\"time\" valueReference=\"{}\" causality=\"independent\" variability=\"continuous\" description=\"Simulation time\"/>", time_vr(info));
    for (vr, v) in info.variables.iter().enumerate() {
        let element = match v.ty {
            VarType::Real => "Float64",
            VarType::Integer => "Int32",
            VarType::Boolean => "Boolean",
        };
        let initial = if v.causality == Causality::Output { " initial=\"calculated\"" } else { "" };
        let declared = if v.ty == VarType::Real && !v.unit.is_empty() { format!(" declaredType=\"{}\"", type_name(v.unit)) } else { String::new() };
        let _ = writeln!(out, "    <{element} name=\"{}\" valueReference=\"{vr}\" causality=\"{}\" variability=\"{}\"{initial}{}{declared} description=\"{}\"/>", v.name, causality(v), variability(v), start_attribute(v), xml(v.description));
    }
    out.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    let outputs: Vec<(usize, &Variable)> = info.variables.iter().enumerate().filter(|(_, v)| v.causality == Causality::Output).collect();
    for (vr, v) in &outputs {
        let deps: Vec<String> = v.depends_on.iter().map(u32::to_string).collect();
        let kinds: Vec<&str> = v.depends_on.iter().map(|_| "dependent").collect();
        let _ = writeln!(out, "    <Output valueReference=\"{vr}\" dependencies=\"{}\" dependenciesKind=\"{}\"/>", deps.join(" "), kinds.join(" "));
    }
    for (vr, v) in &outputs {
        let deps: Vec<String> = initial_dependencies(info, v).iter().map(u32::to_string).collect();
        let kinds: Vec<&str> = deps.iter().map(|_| "dependent").collect();
        let _ = writeln!(out, "    <InitialUnknown valueReference=\"{vr}\" dependencies=\"{}\" dependenciesKind=\"{}\"/>", deps.join(" "), kinds.join(" "));
    }
    out.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    out
}

/// documentation/index.html: the interface as a table.
pub fn documentation(info: &ModelInfo) -> String {
    let mut out = String::new();
    let _ = write!(out, "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{0}</title></head><body>\n<h1>{0}</h1>\n<p>{1}</p>\n", info.name, xml(info.description));
    for paragraph in info.documentation {
        let _ = writeln!(out, "<p>{}</p>", xml(paragraph));
    }
    let (start, stop, step) = (info.default_experiment)();
    let _ = writeln!(out, "<p>Default experiment: start {start} s, stop {stop} s, step {step} s.</p>");
    out.push_str("<table border=\"1\" cellpadding=\"3\">\n<tr><th>name</th><th>vr</th><th>causality</th><th>type</th><th>start</th><th>unit</th><th>description</th></tr>\n");
    for (vr, v) in info.variables.iter().enumerate() {
        let start = start_attribute(v);
        let start = start.trim().trim_start_matches("start=").trim_matches('"');
        let _ = writeln!(out, "<tr><td>{}</td><td>{vr}</td><td>{}</td><td>{:?}</td><td>{}</td><td>{}</td><td>{}</td></tr>", v.name, causality(v), v.ty, start, xml(v.unit), xml(v.description));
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

/// The interface as a Markdown table, for the README (a test keeps the README's copy current).
pub fn markdown_table(info: &ModelInfo) -> String {
    let mut out = String::from("| name | causality | type | start | unit | description |\n| --- | --- | --- | --- | --- | --- |\n");
    for v in &info.variables {
        let start = start_attribute(v);
        let start = start.trim().trim_start_matches("start=").trim_matches('"');
        let _ = writeln!(out, "| `{}` | {} | {:?} | {} | {} | {} |", v.name, causality(v), v.ty, start, v.unit, v.description.replace('|', "\\|"));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The model descriptions shipped in modelDescription/ are what the tables generate (run
    /// `cargo xtask fmu` and commit when a table changes).
    #[test]
    fn shipped_model_descriptions_match_the_tables() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().join("modelDescription");
        for (_, info) in crate::models::all() {
            for (version, suffix) in [(FmiVersion::V2, "fmi2"), (FmiVersion::V3, "fmi3")] {
                let path = root.join(format!("{}.{suffix}.xml", info.name));
                let shipped = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
                assert!(shipped == model_description(info, version), "{} differs from its table: run `cargo xtask fmu`", path.display());
            }
        }
    }

    #[test]
    fn readme_shows_the_current_variable_tables() {
        let readme = std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().join("README.md")).unwrap();
        for (_, info) in crate::models::all() {
            assert!(readme.contains(&markdown_table(info)), "README.md lacks the current table of {}", info.name);
        }
    }

    #[test]
    fn structure_lists_every_output_once_and_cites_the_paper() {
        let info = &crate::models::controller::INFO;
        let xml = fmi2(info);
        let outputs = info.variables.iter().filter(|v| v.causality == Causality::Output).count();
        assert_eq!(xml.matches("<Unknown index=").count(), 2 * outputs);
        assert!(xml.contains("(eq. 10)") && xml.contains("(eq. 4)"));
        assert!(fmi3(info).contains("causality=\"independent\""));
        assert_eq!(info.token(), info.token());
        assert!(info.token().starts_with('{') && info.token().len() == 38, "{}", info.token());
    }
}
