//! target/fmu/2.0/AgvClosedLoop.ssp: the two-FMU closed loop as an SSP 1.0 package (SystemStructure.ssd, both FMI 2
//! FMUs in resources/, and parameter sets as SSV files), for SSP masters (libcosim, fmpy, OMSimulator).
//!
//! Every set runs the controller with commandDelaySamples = 1: a command acts from the sample after its counts,
//! so Jacobi masters (libcosim, fmpy's SSP loop) and Gauss-Seidel ones give the same loop.
//!
//! The encoder resolution is one parameter, `encoderCountsPerWheelRev` in resources/encoder.ssv, bound to both
//! components through a parameter mapping (SSM): 1:1 to the controller's `encoderCountsPerRev`, and through the
//! gearbox to the plant's `encoderCountsPerMotorRev`. SSP 1.0 transforms integers by a table only
//! (IntegerMappingTransformation), so the plant's mapping lists a catalogue of quadrature encoders.

use std::fmt::Write as _;

/// A parameter value of a set: FMI variable path (`controller.k2`) and value.
enum Value {
    Real(f64),
    Integer(i64),
}

/// The parameter sets: name, description, values beyond the common ones.
fn sets() -> Vec<(&'static str, &'static str, Vec<(&'static str, Value)>)> {
    vec![
        ("paper", "The paper's robot and path on a dry floor", vec![]),
        ("wet_floor", "A wet floor: adhesion 0.3, sliding 0.22", vec![("plant.frictionCoefficient", Value::Real(0.3)), ("plant.slidingFrictionCoefficient", Value::Real(0.22))]),
        (
            "heavy_payload",
            "A 40 kg payload 0.15 m ahead of the axle and 0.05 m to the left",
            vec![("plant.payloadMass", Value::Real(40.0)), ("plant.payloadX", Value::Real(0.15)), ("plant.payloadY", Value::Real(0.05))],
        ),
        ("wheel_radius_error", "The right wheel 0.5 % larger than the controller assumes", vec![("plant.wheelRadiusRight", Value::Real(0.051 * 1.005))]),
    ]
}

/// Values every set holds: the delay compensation for a master that sends the command one sample late.
fn common() -> Vec<(&'static str, Value)> {
    vec![("controller.commandDelaySamples", Value::Integer(1))]
}

/// Counts per motor revolution of the plant's encoder catalogue (x4 quadrature of 4 to 256 lines): the
/// resolutions the plant's mapping can take.
const MOTOR_ENCODER_CATALOGUE: [i64; 7] = [16, 32, 64, 128, 256, 512, 1024];

/// The models' defaults that the package is built around, read from their model descriptions.
pub struct Defaults {
    /// Stop time of the paper's path (s).
    pub stop_time: f64,
    /// Motor turns per wheel turn.
    pub gear_ratio: f64,
    /// The plant's encoder counts per motor revolution.
    pub counts_per_motor_rev: i64,
}

impl Defaults {
    /// Counts per wheel revolution of a motor encoder of `counts_per_motor_rev`.
    fn counts_per_wheel_rev(&self, counts_per_motor_rev: i64) -> i64 {
        (self.gear_ratio * counts_per_motor_rev as f64).round() as i64
    }
}

/// The parameter mapping of the encoder resolution onto one component (an SSM file).
fn encoder_mapping(component: &str, defaults: &Defaults) -> String {
    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    out.push_str("<ssm:ParameterMapping xmlns:ssm=\"http://ssp-standard.org/SSP1/SystemStructureParameterMapping\" xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" version=\"1.0\">\n");
    if component == "controller" {
        out.push_str("  <ssm:MappingEntry source=\"encoderCountsPerWheelRev\" target=\"encoderCountsPerRev\"/>\n");
    } else {
        out.push_str("  <ssm:MappingEntry source=\"encoderCountsPerWheelRev\" target=\"encoderCountsPerMotorRev\">\n    <ssc:IntegerMappingTransformation>\n");
        for motor in MOTOR_ENCODER_CATALOGUE {
            let _ = writeln!(out, "      <ssc:MapEntry source=\"{}\" target=\"{motor}\"/>", defaults.counts_per_wheel_rev(motor));
        }
        out.push_str("    </ssc:IntegerMappingTransformation>\n  </ssm:MappingEntry>\n");
    }
    out.push_str("</ssm:ParameterMapping>\n");
    out
}

fn parameter(name: &str, value: &Value) -> String {
    match value {
        Value::Real(v) => format!("    <ssv:Parameter name=\"{name}\"><ssv:Real value=\"{v:?}\"/></ssv:Parameter>\n"),
        Value::Integer(v) => format!("    <ssv:Parameter name=\"{name}\"><ssv:Integer value=\"{v}\"/></ssv:Parameter>\n"),
    }
}

/// An SSV file of exactly `values`.
fn ssv(name: &str, description: Option<&str>, values: &[(&str, Value)]) -> String {
    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let description = description.map(|d| format!(" description=\"{d}\"")).unwrap_or_default();
    let _ = writeln!(out, "<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" version=\"1.0\" name=\"{name}\"{description}>");
    out.push_str("  <ssv:Parameters>\n");
    for (n, v) in values {
        out.push_str(&parameter(n, v));
    }
    out.push_str("  </ssv:Parameters>\n</ssv:ParameterSet>\n");
    out
}

/// The connectors of a component: (name, kind, SSP type).
fn component(name: &str, source: &str, connectors: &[(&str, &str, &str)]) -> String {
    let mut out = format!("      <ssd:Component name=\"{name}\" type=\"application/x-fmu-sharedlibrary\" source=\"{source}\">\n        <ssd:Connectors>\n");
    for (connector, kind, ty) in connectors {
        let _ = writeln!(out, "          <ssd:Connector name=\"{connector}\" kind=\"{kind}\"><ssc:{ty}/></ssd:Connector>");
    }
    // The paper's set by default, in the component's own names (libcosim does not strip a binding's prefix, and
    // applies a component's first binding only), then the encoder resolution through the component's mapping.
    out.push_str("        </ssd:Connectors>\n        <ssd:ParameterBindings>\n");
    if has_own_defaults(name) {
        let _ = writeln!(out, "          <ssd:ParameterBinding source=\"resources/paper.{name}.ssv\"/>");
    }
    let _ = writeln!(out, "          <ssd:ParameterBinding source=\"resources/encoder.ssv\">\n            <ssd:ParameterMapping source=\"resources/encoder.{name}.ssm\"/>\n          </ssd:ParameterBinding>");
    out.push_str("        </ssd:ParameterBindings>\n");
    out.push_str("      </ssd:Component>\n");
    out
}

/// SystemStructure.ssd, with the paper's set bound by default.
fn ssd(stop_time: f64) -> String {
    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    out.push_str("<ssd:SystemStructureDescription xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" version=\"1.0\" name=\"AgvClosedLoop\">\n");
    out.push_str("  <ssd:System name=\"AgvClosedLoop\" description=\"AgvController drives AgvPlant: encoder counts one way, wheel-speed commands the other\">\n");
    out.push_str("    <ssd:Elements>\n");
    out.push_str(&component(
        "controller",
        "resources/AgvController.fmu",
        &[
            ("encoderLeft", "input", "Integer"),
            ("encoderRight", "input", "Integer"),
            ("wheelSpeedRightCmd", "output", "Real"),
            ("wheelSpeedLeftCmd", "output", "Real"),
            ("commandDelaySamples", "parameter", "Integer"),
            ("encoderCountsPerRev", "parameter", "Integer"),
        ],
    ));
    out.push_str(&component(
        "plant",
        "resources/AgvPlant.fmu",
        &[
            ("wheelSpeedRightCmd", "input", "Real"),
            ("wheelSpeedLeftCmd", "input", "Real"),
            ("encoderLeft", "output", "Integer"),
            ("encoderRight", "output", "Integer"),
            ("x", "output", "Real"),
            ("y", "output", "Real"),
            ("theta", "output", "Real"),
            ("encoderCountsPerMotorRev", "parameter", "Integer"),
            ("frictionCoefficient", "parameter", "Real"),
            ("slidingFrictionCoefficient", "parameter", "Real"),
            ("payloadMass", "parameter", "Real"),
            ("payloadX", "parameter", "Real"),
            ("payloadY", "parameter", "Real"),
            ("wheelRadiusRight", "parameter", "Real"),
        ],
    ));
    out.push_str("    </ssd:Elements>\n    <ssd:Connections>\n");
    for (from, to, name) in [("plant", "controller", "encoderLeft"), ("plant", "controller", "encoderRight"), ("controller", "plant", "wheelSpeedRightCmd"), ("controller", "plant", "wheelSpeedLeftCmd")] {
        let _ = writeln!(out, "      <ssd:Connection startElement=\"{from}\" startConnector=\"{name}\" endElement=\"{to}\" endConnector=\"{name}\"/>");
    }
    out.push_str("    </ssd:Connections>\n  </ssd:System>\n");
    let _ = writeln!(out, "  <ssd:DefaultExperiment startTime=\"0.0\" stopTime=\"{stop_time:?}\"/>");
    out.push_str("</ssd:SystemStructureDescription>\n");
    out
}

/// The common values of one component, without its prefix.
fn own_defaults(component: &str) -> Vec<(&'static str, Value)> {
    let prefix = format!("{component}.");
    common().into_iter().filter_map(|(n, v)| n.strip_prefix(prefix.as_str()).map(|n| (n, v))).collect()
}

fn has_own_defaults(component: &str) -> bool {
    !own_defaults(component).is_empty()
}

/// The package's files: (path in the zip, bytes), with the two FMI 2 FMUs as given.
pub fn files(controller_fmu: Vec<u8>, plant_fmu: Vec<u8>, defaults: &Defaults) -> Vec<(String, Vec<u8>)> {
    let resolution = defaults.counts_per_wheel_rev(defaults.counts_per_motor_rev);
    let mut files = vec![
        ("SystemStructure.ssd".to_string(), ssd(defaults.stop_time).into_bytes()),
        ("resources/AgvController.fmu".to_string(), controller_fmu),
        ("resources/AgvPlant.fmu".to_string(), plant_fmu),
    ];
    for (name, description, values) in sets() {
        let all: Vec<(&str, Value)> = common().into_iter().chain(values).collect();
        files.push((format!("resources/{name}.ssv"), ssv(name, Some(description), &all).into_bytes()));
    }
    let description = "Encoder counts per wheel revolution, x4 quadrature, on both sides of the loop";
    files.push(("resources/encoder.ssv".to_string(), ssv("encoder", Some(description), &[("encoderCountsPerWheelRev", Value::Integer(resolution))]).into_bytes()));
    for component in ["controller", "plant"] {
        if has_own_defaults(component) {
            files.push((format!("resources/paper.{component}.ssv"), ssv(&format!("paper.{component}"), None, &own_defaults(component)).into_bytes()));
        }
        files.push((format!("resources/encoder.{component}.ssm"), encoder_mapping(component, defaults).into_bytes()));
    }
    files
}
