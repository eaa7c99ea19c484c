//! The text files of AgvClosedLoop.ssp, the two-FMU closed loop as an SSP 1.0 package for SSP masters (libcosim,
//! fmpy, OMSimulator): SystemStructure.ssd and parameter sets (SSV). `cargo xtask fmu`
//! zips them with the FMI 2 FMUs. Connector kinds and types, and the defaults the package is built around, come
//! from the controller's and the plant's variable tables.
//!
//! Every set runs the controller with commandDelaySamples = 1: a command acts from the sample after its counts,
//! so Jacobi masters (libcosim, fmpy's SSP loop) and Gauss-Seidel ones give the same loop.
//!
//! The encoder resolution is one parameter, `encoderCountsPerRev` in resources/encoder.ssv, bound as it is to both
//! components: both FMUs take counts per wheel revolution under that name (the plant derives its motor-side
//! resolution through its gearbox), so no parameter mapping is needed. Tools that ignore SSM transformations
//! (OMSimulator v3.0.0-114, libcosim) read it right.

use agv_fmi::model::ModelInfo;
use agv_fmi::variable::{Causality, Variable};
use agv_fmi::xml::Document;
use agv_fmu_controller_model as controller;
use agv_fmu_plant_model as plant;

/// A parameter value of a set, under its SSP name (`plant.frictionCoefficient`).
enum Value {
    Real(f64),
    Integer(i64),
}

/// A parameter set: name, description, values beyond [`common`].
type Set = (&'static str, &'static str, Vec<(&'static str, Value)>);

/// The parameter sets.
fn sets() -> Vec<Set> {
    let nominal_radius = start(&controller::INFO, "wheelRadius");
    vec![
        ("paper", "The paper's robot and path on a dry floor", vec![]),
        (
            "wet_floor",
            "A wet floor: adhesion 0.3, sliding 0.22",
            vec![
                ("plant.frictionCoefficient", Value::Real(0.3)),
                ("plant.slidingFrictionCoefficient", Value::Real(0.22)),
            ],
        ),
        (
            "heavy_payload",
            "A 40 kg payload 0.15 m ahead of the axle and 0.05 m to the left",
            vec![
                ("plant.payloadMass", Value::Real(40.0)),
                ("plant.payloadX", Value::Real(0.15)),
                ("plant.payloadY", Value::Real(0.05)),
            ],
        ),
        (
            "wheel_radius_error",
            "The right wheel 0.5 % larger than the controller assumes",
            vec![("plant.wheelRadiusRight", Value::Real(nominal_radius * 1.005))],
        ),
        (
            "limited_profile",
            "The limited speed profile at 0.2 m/s on a floor of adhesion 0.2, sliding 0.15",
            vec![
                ("controller.speedProfile", Value::Integer(1)),
                ("controller.referenceSpeed", Value::Real(0.2)),
                ("plant.frictionCoefficient", Value::Real(0.2)),
                ("plant.slidingFrictionCoefficient", Value::Real(0.15)),
            ],
        ),
    ]
}

/// Values every set holds: the delay compensation for a master that sends the command one sample late.
fn common() -> Vec<(&'static str, Value)> {
    vec![("controller.commandDelaySamples", Value::Integer(1))]
}

/// The signals between the components, (from, to, connector name the same on both sides): each input of one
/// that the other outputs under its name. The plant's readings to the controller first, in the controller's
/// table order (the encoders, the gyro, the marker reader, the beacon receiver, the measuring wheels), then the
/// controller's wheel-speed commands to the plant.
pub fn connections() -> Vec<(&'static str, &'static str, &'static str)> {
    let [(first, first_info), (second, second_info)] = components();
    let fed = |to: &'static str, to_info: &ModelInfo, from: &'static str, from_info: &ModelInfo| {
        let outputs: Vec<&str> =
            from_info.variables.iter().filter(|v| v.causality == Causality::Output).map(|v| v.name).collect();
        to_info
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Input && outputs.contains(&v.name))
            .map(|v| (from, to, v.name))
            .collect::<Vec<_>>()
    };
    let mut all = fed(first, first_info, second, second_info);
    all.extend(fed(second, second_info, first, first_info));
    all
}

/// Outputs a master records beside the connected ones: the plant's true pose.
const OBSERVED: [(&str, &str); 3] = [("plant", "x"), ("plant", "y"), ("plant", "theta")];

/// The two components: SSP name and model.
pub fn components() -> [(&'static str, &'static ModelInfo); 2] {
    [("controller", &*controller::INFO), ("plant", &*plant::INFO)]
}

fn variable<'a>(info: &'a ModelInfo, name: &str) -> &'a Variable {
    info.variables.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("{} has no variable {name}", info.name))
}

/// A variable's start value in its table.
fn start(info: &ModelInfo, name: &str) -> f64 {
    variable(info, name).start
}

/// The name both components give the encoder resolution (counts per wheel revolution).
const ENCODER_RESOLUTION: &str = "encoderCountsPerRev";

/// The package's one encoder resolution: the plant's default encoder (counts per wheel revolution).
fn encoder_resolution() -> i64 {
    start(&plant::INFO, ENCODER_RESOLUTION) as i64
}

/// The names a component's connectors need, in the order of its table: connected, observed, or set by a set.
fn connector_names(component: &str, info: &ModelInfo) -> Vec<&'static str> {
    let prefix = format!("{component}.");
    let set_names: Vec<String> = sets()
        .into_iter()
        .flat_map(|(_, _, values)| values)
        .chain(common())
        .filter_map(|(n, _)| n.strip_prefix(prefix.as_str()).map(str::to_string))
        .collect();
    let used = |name: &str| {
        connections().iter().any(|(from, to, n)| *n == name && (*from == component || *to == component))
            || OBSERVED.contains(&(component, name))
            || set_names.iter().any(|n| n == name)
            || name == ENCODER_RESOLUTION
    };
    info.variables.iter().map(|v| v.name).filter(|n| used(n)).collect()
}

/// A component: its connectors, the paper's values in its own names first (libcosim does not strip a binding's
/// prefix, and applies a component's first binding only), then the encoder resolution.
fn component(doc: &mut Document, name: &str, info: &ModelInfo) {
    let source = format!("resources/{}.fmu", info.name);
    doc.open("ssd:Component", &[("name", name), ("type", "application/x-fmu-sharedlibrary"), ("source", &source)]);
    doc.open("ssd:Connectors", &[]);
    for connector in connector_names(name, info) {
        let v = variable(info, connector);
        doc.open("ssd:Connector", &[("name", connector), ("kind", v.causality.name())]);
        doc.empty(&format!("ssc:{}", v.ty.fmi2_name()), &[]);
        doc.close("ssd:Connector");
    }
    doc.close("ssd:Connectors");
    doc.open("ssd:ParameterBindings", &[]);
    if !own_defaults(name).is_empty() {
        doc.empty("ssd:ParameterBinding", &[("source", &format!("resources/paper.{name}.ssv"))]);
    }
    doc.empty("ssd:ParameterBinding", &[("source", "resources/encoder.ssv")]);
    doc.close("ssd:ParameterBindings");
    doc.close("ssd:Component");
}

/// Namespace of OMSimulator's annotations, as OMSimulator writes it.
const OMS_NAMESPACE: &str = "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd";
/// Namespace of the Open Simulation Platform's SSP annotations.
const OSP_NAMESPACE: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";

/// SystemStructure.ssd, with the paper's set bound by default; the default experiment is the controller's.
fn ssd() -> String {
    let mut doc = Document::new();
    doc.open(
        "ssd:SystemStructureDescription",
        &[
            ("xmlns:ssc", "http://ssp-standard.org/SSP1/SystemStructureCommon"),
            ("xmlns:ssd", "http://ssp-standard.org/SSP1/SystemStructureDescription"),
            ("xmlns:oms", OMS_NAMESPACE),
            ("xmlns:osp", OSP_NAMESPACE),
            ("version", "1.0"),
            ("name", "AgvClosedLoop"),
        ],
    );
    doc.open(
        "ssd:System",
        &[
            ("name", "AgvClosedLoop"),
            ("description", "AgvController drives AgvPlant: encoder counts one way, wheel-speed commands the other"),
        ],
    );
    doc.open("ssd:Elements", &[]);
    for (name, info) in components() {
        component(&mut doc, name, info);
    }
    doc.close("ssd:Elements");
    doc.open("ssd:Connections", &[]);
    for (from, to, name) in connections() {
        doc.empty(
            "ssd:Connection",
            &[("startElement", from), ("startConnector", name), ("endElement", to), ("endConnector", name)],
        );
    }
    doc.close("ssd:Connections");
    let (start, stop, step) = (controller::INFO.default_experiment)();
    let step = format!("{step:?}");
    // OMSimulator takes a system's kind only from its own annotation: a weakly coupled (co-simulation) system
    // with a fixed master step, the sample time. SSP 1.0 allows tool annotations as the System's last child.
    doc.open("ssd:Annotations", &[]);
    doc.open("ssc:Annotation", &[("type", "org.openmodelica")]);
    doc.open("oms:Annotations", &[]);
    doc.open("oms:SimulationInformation", &[]);
    doc.empty(
        "oms:FixedStepMaster",
        &[("description", "oms-ma"), ("stepSize", &step), ("relativeTolerance", "0.0001")],
    );
    doc.close("oms:SimulationInformation");
    doc.close("oms:Annotations");
    doc.close("ssc:Annotation");
    doc.close("ssd:Annotations");
    doc.close("ssd:System");
    doc.open("ssd:DefaultExperiment", &[("startTime", &format!("{start:?}")), ("stopTime", &format!("{stop:?}"))]);
    // libcosim (and cosim-cli) take the master step from OSP's annotation of the default experiment; without
    // it libcosimpy's from_ssp_file needs a step size and crashes when given none.
    doc.open("ssd:Annotations", &[]);
    doc.open("ssc:Annotation", &[("type", "com.opensimulationplatform")]);
    doc.open("osp:Algorithm", &[]);
    doc.empty("osp:FixedStepAlgorithm", &[("baseStepSize", &step)]);
    doc.close("osp:Algorithm");
    doc.close("ssc:Annotation");
    doc.close("ssd:Annotations");
    doc.close("ssd:DefaultExperiment");
    doc.close("ssd:SystemStructureDescription");
    doc.finish()
}

/// An SSV file of exactly `values`.
fn ssv(name: &str, description: Option<&str>, values: &[(&str, Value)]) -> String {
    let mut doc = Document::new();
    let mut attributes = vec![
        ("xmlns:ssv", "http://ssp-standard.org/SSP1/SystemStructureParameterValues"),
        ("version", "1.0"),
        ("name", name),
    ];
    if let Some(description) = description {
        attributes.push(("description", description));
    }
    doc.open("ssv:ParameterSet", &attributes);
    doc.open("ssv:Parameters", &[]);
    for (parameter, value) in values {
        doc.open("ssv:Parameter", &[("name", parameter)]);
        match value {
            Value::Real(v) => doc.empty("ssv:Real", &[("value", &format!("{v:?}"))]),
            Value::Integer(v) => doc.empty("ssv:Integer", &[("value", &v.to_string())]),
        }
        doc.close("ssv:Parameter");
    }
    doc.close("ssv:Parameters");
    doc.close("ssv:ParameterSet");
    doc.finish()
}

/// The common values of one component, without its prefix.
fn own_defaults(component: &str) -> Vec<(&'static str, Value)> {
    let prefix = format!("{component}.");
    common().into_iter().filter_map(|(n, v)| n.strip_prefix(prefix.as_str()).map(|n| (n, v))).collect()
}

/// The package's text files: (path in the zip, text). The FMUs go beside them as resources/{model}.fmu.
pub fn files() -> Vec<(String, String)> {
    let mut files = vec![("SystemStructure.ssd".to_string(), ssd())];
    for (name, description, values) in sets() {
        let all: Vec<(&str, Value)> = common().into_iter().chain(values).collect();
        files.push((format!("resources/{name}.ssv"), ssv(name, Some(description), &all)));
    }
    let description = "Encoder counts per wheel revolution, x4 quadrature, on both sides of the loop";
    files.push((
        "resources/encoder.ssv".to_string(),
        ssv("encoder", Some(description), &[(ENCODER_RESOLUTION, Value::Integer(encoder_resolution()))]),
    ));
    for (component, _) in components() {
        let own = own_defaults(component);
        if !own.is_empty() {
            files.push((format!("resources/paper.{component}.ssv"), ssv(&format!("paper.{component}"), None, &own)));
        }
    }
    files
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_encoder_resolution_is_one_value_in_one_unit_on_both_sides() {
        assert_eq!(encoder_resolution(), 3200);
        assert_eq!(start(&controller::INFO, ENCODER_RESOLUTION) as i64, encoder_resolution(), "the controller agrees");
        let ssd = ssd();
        assert!(!ssd.contains("ParameterMapping"), "{ssd}");
        assert_eq!(ssd.matches("<ssd:Connector name=\"encoderCountsPerRev\" kind=\"parameter\">").count(), 2, "{ssd}");
    }

    #[test]
    fn every_connector_is_a_variable_of_its_model_with_its_kind() {
        let ssd = ssd();
        let connections = connections();
        assert_eq!(connections.len(), 23, "{connections:?}");
        assert_eq!(connections[0], ("plant", "controller", "encoderLeft"));
        assert_eq!(connections[22], ("controller", "plant", "wheelSpeedLeftCmd"));
        for (from, to, name) in connections {
            assert_eq!(
                variable(components().iter().find(|(n, _)| *n == from).unwrap().1, name).causality,
                Causality::Output
            );
            assert_eq!(
                variable(components().iter().find(|(n, _)| *n == to).unwrap().1, name).causality,
                Causality::Input
            );
        }
        assert!(ssd.contains("<ssd:Connector name=\"frictionCoefficient\" kind=\"parameter\">"), "{ssd}");
    }
}
