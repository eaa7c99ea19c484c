//! OspSystemStructure.xml, the two-FMU closed loop for libcosim and the Open Simulation Platform: the FMI 2
//! FMUs beside it, the sample time as the master step, and the connections of the SSP package (each input of
//! one component that the other outputs). `cargo xtask fmu` writes it beside the FMI 2 FMUs and checks the
//! copy in cosim/.

use crate::ssp::{components, connections};
use agv_fmi::xml::Document;
use agv_fmu_controller_model as controller;

/// Namespace of the OSP system structure, version 0.1.
const NAMESPACE: &str = "http://opensimulationplatform.com/MSMI/OSPSystemStructure";

/// Why the controller runs one sample late here, for the reader of the file.
const NOTE: &str = " The closed loop of the paper: AgvController drives AgvPlant (FMI 2.0), for libcosim / the \
Open Simulation Platform, written by agv-fmu-files from the tables of the models. The fixedStep algorithm of libcosim \
exchanges values Jacobi-style: the plant gets the commands of the previous counts, so the controller runs with \
commandDelaySamples = 1 (a command acts from the next sample, aimed at the pose predicted for then): the loop then \
ends as the native Gauss-Seidel one with the same setting. ";

/// The text of OspSystemStructure.xml.
pub fn system_structure() -> String {
    let (start, _, step) = (controller::INFO.default_experiment)();
    let step = format!("{step:?}");
    let mut doc = Document::new();
    doc.comment(NOTE);
    doc.open("OspSystemStructure", &[("xmlns", NAMESPACE), ("version", "0.1")]);
    text(&mut doc, "StartTime", &format!("{start:?}"));
    text(&mut doc, "BaseStepSize", &step);
    text(&mut doc, "Algorithm", "fixedStep");
    doc.open("Simulators", &[]);
    for (name, info) in components() {
        let source = format!("{}.fmu", info.name);
        let attributes = [("name", name), ("source", source.as_str()), ("stepSize", step.as_str())];
        if name != "controller" {
            doc.empty("Simulator", &attributes);
            continue;
        }
        doc.open("Simulator", &attributes);
        doc.open("InitialValues", &[]);
        doc.open("InitialValue", &[("variable", "commandDelaySamples")]);
        doc.empty("Integer", &[("value", "1")]);
        doc.close("InitialValue");
        doc.close("InitialValues");
        doc.close("Simulator");
    }
    doc.close("Simulators");
    doc.open("Connections", &[]);
    for (from, to, name) in connections() {
        doc.open("VariableConnection", &[]);
        doc.empty("Variable", &[("simulator", from), ("name", name)]);
        doc.empty("Variable", &[("simulator", to), ("name", name)]);
        doc.close("VariableConnection");
    }
    doc.close("Connections");
    doc.close("OspSystemStructure");
    doc.finish()
}

/// `<name>value</name>`.
fn text(doc: &mut Document, name: &str, value: &str) {
    doc.text_element(name, value);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_connection_of_the_ssp_is_here_and_the_shipped_file_is_this() {
        let text = system_structure();
        for (from, to, name) in connections() {
            let pair = format!(
                "<Variable simulator=\"{from}\" name=\"{name}\"/>\n      <Variable simulator=\"{to}\" name=\"{name}\"/>"
            );
            assert!(text.contains(&pair), "{pair} missing from\n{text}");
        }
        let shipped = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../cosim/OspSystemStructure.xml"))
            .expect("cosim/OspSystemStructure.xml");
        assert_eq!(shipped, text, "cosim/OspSystemStructure.xml is stale: run `cargo xtask fmu --bless`");
    }
}
