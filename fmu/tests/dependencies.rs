//! The dependencies that the model descriptions declare (ModelStructure, from each table's `depends_on`) are
//! what the models read: an output that does not list an input does not change when only that input changes,
//! at initialisation or at a later communication point; an output that lists it does change at some point.

use agv_fmu::instance::Instance;
use agv_fmu::models::{controller::ControllerModel, plant::PlantModel};
use agv_fmu::variable::{Causality, Value, VarType};
use agv_fmu::Model;

/// Every output of `inst` now.
fn outputs<M: Model>(inst: &mut Instance<M>) -> Vec<Value> {
    let table = &M::info().variables;
    table
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(vr, v)| inst.get(vr as u32, v.ty).unwrap())
        .collect()
}

/// An instance initialised and stepped `steps` times with `input` held at `history` (when given), then set
/// to `now`: two such instances differ only in the input's value at this communication point.
fn instance<M: Model>(input: u32, history: Option<Value>, steps: usize, now: Option<Value>) -> Instance<M> {
    let mut inst = Instance::<M>::new("x".into(), Box::new(|_, _, _| {}), false, agv_fmu::numbering::Numbering::Fmi2);
    inst.setup_experiment(0.0).unwrap();
    inst.enter_initialization().unwrap();
    inst.exit_initialization().unwrap();
    for k in 0..steps {
        // From the second sample on: the first counts a controller sees are its zero.
        if let Some(v) = history.filter(|_| k > 0) {
            inst.set(input, v).unwrap();
        }
        inst.do_step(k as f64 * 0.1, 0.1).unwrap();
    }
    if let Some(v) = now {
        inst.set(input, v).unwrap();
    }
    inst
}

/// A value of an input's type: `k` = 1, 2, ... give different values.
fn value(ty: VarType, k: i32) -> Value {
    match ty {
        VarType::Real => Value::Real(1.5 * k as f64),
        VarType::Integer => Value::Integer(700 * k),
        VarType::Boolean => Value::Boolean(k % 2 == 1),
    }
}

fn declared_dependencies_hold<M: Model>() {
    let table = &M::info().variables;
    let outputs_of: Vec<&agv_fmu::variable::Variable> =
        table.iter().filter(|v| v.causality == Causality::Output).collect();
    for (input, v) in table.iter().enumerate().filter(|(_, v)| v.causality == Causality::Input) {
        let mut changed = vec![false; outputs_of.len()];
        // Histories that leave the model in different states: the input at its start value, or moved (so that
        // the controller's heading estimate is off zero and every odometry output responds to the counts).
        for (history, steps) in [(None, 0), (None, 1), (None, 3), (Some(value(v.ty, 1)), 3)] {
            let base = outputs(&mut instance::<M>(input as u32, history, steps, history));
            let nudge = outputs(&mut instance::<M>(input as u32, history, steps, Some(value(v.ty, 2))));
            for (i, output) in outputs_of.iter().enumerate() {
                let listed = output.depends_on.contains(&(input as u32));
                let differs = base[i] != nudge[i];
                assert!(
                    listed || !differs,
                    "{}: {} changes with {} after {steps} steps, which it does not list",
                    M::info().name,
                    output.name,
                    v.name
                );
                changed[i] |= differs;
            }
        }
        for (i, output) in outputs_of.iter().enumerate() {
            if output.depends_on.contains(&(input as u32)) {
                assert!(changed[i], "{}: {} lists {} but never changes with it", M::info().name, output.name, v.name);
            }
        }
    }
}

#[test]
fn the_controller_reads_the_counts_its_commands_list_and_nothing_else() {
    declared_dependencies_hold::<ControllerModel>();
}

#[test]
fn no_plant_output_depends_directly_on_its_setpoints() {
    declared_dependencies_hold::<PlantModel>();
    let info = &*agv_fmu::models::plant::INFO;
    assert!(info.variables.iter().all(|v| v.depends_on.is_empty()));
}
