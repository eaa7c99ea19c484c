//! The generic instance's state machine on a real model: a broken instance answers Fatal to everything.

use agv_fmi::instance::{Instance, Outcome, Status};
use agv_fmi::numbering::Numbering;
use agv_fmi::variable::{Value, VarType};
use agv_fmu_controller_model::ControllerModel;
use std::sync::{Arc, Mutex};

#[test]
fn a_broken_instance_answers_fatal_to_everything_and_says_why() {
    let logged = Arc::new(Mutex::new(Vec::new()));
    let sink = logged.clone();
    let mut inst: Instance<ControllerModel> = Instance::new(
        "x".into(),
        Box::new(move |s, _, m| sink.lock().unwrap().push((s, m.to_string()))),
        false,
        Numbering::Fmi2,
    );
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization().unwrap();
    inst.exit_initialization().unwrap();
    inst.do_step(0.0, 0.1).unwrap();
    inst.break_down();
    let fatal = |o: Outcome<()>| o.unwrap_err().status == Status::Fatal;
    assert!(fatal(inst.do_step(0.1, 0.1)));
    assert!(fatal(inst.reset()));
    assert!(fatal(inst.set(0, Value::Real(1.0))));
    assert!(fatal(inst.terminate()));
    assert!(fatal(inst.snapshot().map(|_| ())));
    assert!(fatal(inst.get(40, VarType::Real).map(|_| ())));
    assert!(fatal(inst.set_debug_logging(true, &[])));
    let outcome = inst.do_step(0.1, 0.1);
    let status = inst.report("fmi2DoStep", outcome).unwrap_err();
    assert_eq!(status, Status::Fatal);
    let (s, m) = logged.lock().unwrap().last().cloned().unwrap();
    assert_eq!(s, Status::Fatal);
    assert!(m.contains("only freeInstance"), "{m}");
}
