//! The FMUs in tools written by others, built from their pinned sources (`../shared/tools`, by
//! `cargo xtask test`): the FMU Compliance Checker on every FMI 2 FMU, OMSimulator on the FMI 2 pair and on
//! AgvSystem. Where the tools were not built (a clone without `../shared/tools`), each test says it is skipped, or
//! fails under `AGV_REQUIRE_TOOLS=1` (CI).

use agv_sim::{run, Coupling, Scenario, Summary};
use agv_tests::{fmu, temp_dir};
use std::path::PathBuf;
use std::process::Command;

/// The program in the environment variable `variable`, or None with the reason the test is skipped.
fn tool(variable: &str) -> Option<PathBuf> {
    match std::env::var_os(variable).map(PathBuf::from) {
        Some(path) if path.exists() => Some(path),
        _ => {
            agv_tests::required::missing(&format!(
                "${variable} names no built tool (`cargo xtask test` builds it from ../shared/tools)"
            ));
            None
        }
    }
}

#[test]
fn the_compliance_checker_finds_nothing_in_the_fmi2_fmus() {
    let Some(checker) = tool("AGV_FCC") else { return };
    for model in ["AgvController", "AgvPlant", "AgvSystem"] {
        let dir = temp_dir(&format!("fcc-{model}"));
        let out = Command::new(&checker)
            .current_dir(&dir)
            .args(["-o", "result.csv"])
            .arg(fmu("2.0", model))
            .output()
            .unwrap();
        let log = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
        assert!(out.status.success(), "{model}: {log}");
        assert!(log.contains("Simulation finished successfully"), "{model}: {log}");
        for line in ["0 warning(s) and error(s)", "0 Warning(s)", "0 Error(s)"] {
            assert!(log.contains(line), "{model}: no \"{line}\" in\n{log}");
        }
        assert!(!log.contains("[WARNING]") && !log.contains("[ERROR]"), "{model}: {log}");
    }
}

/// Runs a Lua script in OMSimulator and returns the numbers it prints on its last line.
fn omsimulator(name: &str, script: &str) -> Option<Vec<f64>> {
    let program = tool("AGV_OMSIMULATOR")?;
    let dir = temp_dir(&format!("oms-{name}"));
    let file = dir.join("run.lua");
    std::fs::write(&file, script).unwrap();
    let out = Command::new(program).current_dir(&dir).arg(&file).output().unwrap();
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(out.status.success(), "{name}: {text}{}", String::from_utf8_lossy(&out.stderr));
    assert!(!text.contains("error:"), "{name}: OMSimulator reported an error:\n{text}");
    let last = text.lines().rev().find(|l| l.starts_with("result ")).unwrap_or_else(|| panic!("{name}: {text}"));
    Some(last["result ".len()..].split(',').map(|v| v.trim().parse().unwrap()).collect())
}

/// Distance (m) of (x, y) from the paper's goal B.
fn from_goal(position: &[f64]) -> f64 {
    let goal = agv_controller::ControllerParams::default().path_end();
    (position[0] - goal.x).hypot(position[1] - goal.y)
}

/// The native run's final distance to B (m) under `coupling` with `delay` samples of command delay.
fn native(coupling: Coupling, delay: u32) -> f64 {
    native_on(Scenario { coupling, ..Default::default() }, delay)
}

/// The native run of `scenario` with `delay` samples of command delay: its final distance to B (m).
fn native_on(mut scenario: Scenario, delay: u32) -> f64 {
    scenario.controller.command_delay_samples = delay;
    Summary::of(&run(&scenario).unwrap()).final_goal_distance
}

/// The Lua of a weakly coupled model `m` with `parts` (name, FMU), connected by `connections`, run to the
/// native stop time with the sample time as its step, printing the plant's final x and y.
fn weakly_coupled(parts: &[(&str, PathBuf)], connections: &[(&str, &str)], setup: &str, plant: &str) -> String {
    let mut lua = String::from(
        "oms_setTempDirectory(\"./temp\")\noms_newModel(\"m\")\noms_addSystem(\"m.root\", oms_system_wc)\n",
    );
    for (name, path) in parts {
        lua += &format!("oms_addSubModel(\"m.root.{name}\", \"{}\")\n", path.display());
    }
    for (from, to) in connections {
        lua += &format!("oms_addConnection(\"m.root.{from}\", \"m.root.{to}\")\n");
    }
    lua += "oms_setStopTime(\"m\", 49.0)\noms_setFixedStepSize(\"m.root\", 0.1)\noms_setResultFile(\"m\", \
        \"result.csv\")\n";
    lua += "oms_instantiate(\"m\")\n";
    lua += setup;
    lua += "oms_initialize(\"m\")\noms_simulate(\"m\")\n";
    lua += &format!(
        "local x = oms_getReal(\"m.root.{plant}.x\")\nlocal y = \
            oms_getReal(\"m.root.{plant}.y\")\nprint(string.format(\"result %.17g, %.17g\", x, y))\n"
    );
    lua += "oms_terminate(\"m\")\noms_delete(\"m\")\n";
    lua
}

const PAIR: [(&str, &str); 5] = [
    ("plant.gyroCounts", "controller.gyroCounts"),
    ("controller.wheelSpeedRightCmd", "plant.wheelSpeedRightCmd"),
    ("controller.wheelSpeedLeftCmd", "plant.wheelSpeedLeftCmd"),
    ("plant.encoderRight", "controller.encoderRight"),
    ("plant.encoderLeft", "controller.encoderLeft"),
];

/// OMSimulator on the pair and on AgvSystem of FMI `version` ("2.0", "3.0").
fn omsimulator_runs(version: &str) {
    let reference = native(Coupling::GaussSeidel, 0);
    let pair = [("controller", fmu(version, "AgvController")), ("plant", fmu(version, "AgvPlant"))];
    let delay = "oms_setInteger(\"m.root.controller.commandDelaySamples\", 1)\n";
    let cases = [
        (format!("pair-{version}"), weakly_coupled(&pair, &PAIR, "", "plant"), reference),
        (
            format!("pair-delay-{version}"),
            weakly_coupled(&pair, &PAIR, delay, "plant"),
            native(Coupling::GaussSeidel, 1),
        ),
        (
            format!("system-{version}"),
            weakly_coupled(&[("system", fmu(version, "AgvSystem"))], &[], "", "system.plant"),
            reference,
        ),
    ];
    for (name, script, expected) in cases {
        let name = name.as_str();
        let Some(position) = omsimulator(name, &script) else { return };
        let distance = from_goal(&position);
        eprintln!("OMSimulator {name}: {:.2} mm from B, native {:.2} mm", distance * 1e3, expected * 1e3);
        assert!(
            distance <= 1.2 * expected && distance >= expected / 1.2,
            "{name}: {distance} m from B, native {expected} m"
        );
    }
}

#[test]
fn omsimulator_runs_the_fmi2_pair_and_agv_system_to_the_native_figures() {
    omsimulator_runs("2.0");
}

/// FMI 3 loads in OMSimulator because its value references are ModelVariables positions (fmu/src/numbering.rs).
#[test]
fn omsimulator_runs_the_fmi3_pair_and_agv_system_to_the_native_figures() {
    omsimulator_runs("3.0");
}

/// The Lua that imports the shipped SSP, runs `setup`, simulates it to the native stop time and prints the
/// plant's final x and y and the value of the Lua expression `extra`.
fn shipped_ssp(setup: &str, extra: &str) -> String {
    let ssp = fmu("2.0", "AgvController").with_file_name("AgvClosedLoop.ssp");
    format!(
        "oms_setTempDirectory(\"./temp\")\nmodel, status = oms_importFile(\"{}\")\n{setup}\n\
         oms_setStopTime(model, 49.0)\noms_instantiate(model)\noms_initialize(model)\noms_simulate(model)\n\
         local x = oms_getReal(model .. \".AgvClosedLoop.plant.x\")\nlocal y = oms_getReal(model .. \
         \".AgvClosedLoop.plant.y\")\nprint(string.format(\"result %.17g, %.17g, %.17g\", x, y, \
             {extra}))\noms_terminate(model)\noms_delete(model)\n",
        ssp.display()
    )
}

/// One of the shipped SSP's parameter sets, chosen as an OMSimulator user does (the SSD binds none of them):
/// `oms_referenceResources` on the system with the set's file. The wet-floor set gives the native wet-floor run.
#[test]
fn omsimulator_applies_the_shipped_wet_floor_set_to_the_native_wet_floor_figure() {
    let setup = "if oms_referenceResources(model .. \".AgvClosedLoop:wet_floor.ssv\") ~= 0 then error(\"the set did \
        not bind\") end";
    let script = shipped_ssp(setup, "oms_getReal(model .. \".AgvClosedLoop.plant.frictionCoefficient\")");
    let Some(result) = omsimulator("ssp-wet", &script) else { return };
    assert_eq!(result[2], 0.3, "the set's adhesion coefficient");
    let mut wet = Scenario::default();
    wet.physics_plant.tire.mu_adhesion = 0.3;
    wet.physics_plant.tire.mu_slide = 0.22;
    let (distance, expected, dry) = (from_goal(&result), native_on(wet, 1), native(Coupling::GaussSeidel, 1));
    eprintln!(
        "OMSimulator ssp, wet floor: {:.2} mm from B, native {:.2} mm (dry {:.2} mm)",
        distance * 1e3,
        expected * 1e3,
        dry * 1e3
    );
    assert!(distance <= 1.2 * expected && distance >= expected / 1.2, "{distance} m from B, native {expected} m");
    assert!((expected - dry).abs() > 0.2 * dry, "the wet floor is told from the dry one: {expected} vs {dry}");
}

/// The shipped SSP as it is: OMSimulator takes the system's kind from the SSD's annotation, applies the default
/// bindings (the paper set with `commandDelaySamples = 1`, the encoder resolution in one unit on both sides, which
/// needs no parameter mapping: OMSimulator ignores SSM transformations) and runs it.
#[test]
fn omsimulator_runs_the_shipped_ssp_to_the_native_delay_one_figure() {
    let script = shipped_ssp("", "oms_getInteger(model .. \".AgvClosedLoop.plant.encoderCountsPerRev\")");
    let Some(result) = omsimulator("ssp", &script) else { return };
    assert_eq!(result[2], 3200.0, "the plant's encoder resolution as bound");
    let (distance, expected) = (from_goal(&result), native(Coupling::GaussSeidel, 1));
    eprintln!("OMSimulator ssp: {:.2} mm from B, native {:.2} mm", distance * 1e3, expected * 1e3);
    assert!(distance <= 1.2 * expected && distance >= expected / 1.2, "{distance} m from B, native {expected} m");
}
