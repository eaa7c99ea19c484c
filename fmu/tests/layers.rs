//! The layers, read from `cargo metadata`: the generic FMI layer depends on no model, and the plant's FMU
//! library carries no controller code (its normal dependencies, followed to the end, hold no controller crate).

use serde_json::Value;
use std::collections::{BTreeSet, HashMap};
use std::process::Command;

/// Each workspace package's normal (not dev, not build) dependencies, by package name.
fn normal_dependencies() -> HashMap<String, Vec<String>> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let out = Command::new(cargo)
        .args(["metadata", "--format-version", "1", "--offline"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo metadata runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let metadata: Value = serde_json::from_slice(&out.stdout).unwrap();
    let names: HashMap<&str, &str> = metadata["packages"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| (p["id"].as_str().unwrap(), p["name"].as_str().unwrap()))
        .collect();
    let mut graph = HashMap::new();
    for node in metadata["resolve"]["nodes"].as_array().unwrap() {
        let normal = node["deps"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|d| d["dep_kinds"].as_array().unwrap().iter().any(|k| k["kind"].is_null()))
            .map(|d| names[d["pkg"].as_str().unwrap()].to_string())
            .collect();
        graph.insert(names[node["id"].as_str().unwrap()].to_string(), normal);
    }
    graph
}

/// Every package that `package` links, directly or through others.
fn closure(graph: &HashMap<String, Vec<String>>, package: &str) -> BTreeSet<String> {
    let mut seen = BTreeSet::new();
    let mut stack = vec![package.to_string()];
    while let Some(next) = stack.pop() {
        for dep in graph.get(&next).into_iter().flatten() {
            if seen.insert(dep.clone()) {
                stack.push(dep.clone());
            }
        }
    }
    seen
}

#[test]
fn the_plant_library_links_no_controller_and_the_fmi_layer_no_model() {
    let graph = normal_dependencies();
    let plant = closure(&graph, "agv-fmu-plant");
    assert!(plant.contains("agv-plant") && plant.contains("agv-fmi"), "{plant:?}");
    for controller in ["agv-controller", "agv-sim", "agv-fmu-controller-model"] {
        assert!(!plant.contains(controller), "agv-fmu-plant links {controller}: {plant:?}");
    }
    let fmi = closure(&graph, "agv-fmi");
    for model in ["agv-controller", "agv-plant", "agv-sim", "agv-fmu-plant-model", "agv-fmu-controller-model"] {
        assert!(!fmi.contains(model), "agv-fmi links {model}: {fmi:?}");
    }
    // The test can tell: the system's library links the controller.
    assert!(closure(&graph, "agv-fmu-system").contains("agv-controller"));
}
