//! freeInstance frees every FMU state the instance handed out, also those the importer never freed: the
//! standard says freeInstance releases all the memory the FMU allocated. Checked on the process's resident
//! memory over thousands of lifecycles (its own test binary, so that no other test allocates meanwhile),
//! against what the states would take if they leaked.

use agv_fmu_controller_model as controller;
use agv_fmu_plant_model as plant;
use agv_tests::abi::{Api, Fmi2, Fmi3, Ptr};

/// Resident memory of this process (bytes), from /proc.
fn resident() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap();
    let kib: u64 = status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        .unwrap();
    kib * 1024
}

/// One lifecycle: instantiate, initialise, one short step, `states` states taken and never freed, free.
/// Returns the size of one serialized state.
fn lifecycle(api: &dyn Api, states: usize) -> usize {
    let i = api.instantiate(c"leak");
    assert!(!i.is_null());
    api.setup(i, 0.0);
    assert_eq!(api.enter(i, 0.0), 0);
    assert_eq!(api.exit(i), 0);
    assert_eq!(api.do_step(i, 0.0, 1e-3), 0);
    let mut size = 0;
    for _ in 0..states {
        let mut state: Ptr = std::ptr::null_mut();
        assert_eq!(api.get_state(i, &mut state), 0);
        size = api.serialize(i, state).1.len();
    }
    api.free(i);
    size
}

#[test]
fn free_instance_frees_the_states_it_handed_out() {
    const STATES: usize = 4;
    const LIFECYCLES: usize = 4000;
    for model in ["AgvController", "AgvPlant"] {
        let token = if model == "AgvController" { controller::INFO.token() } else { plant::INFO.token() };
        let apis: [(&str, Box<dyn Api>); 2] =
            [("2.0", Box::new(Fmi2::load(model, &token))), ("3.0", Box::new(Fmi3::load(model, &token)))];
        for (version, api) in apis {
            // Warm-up: the allocator's pools and the library's lazy tables.
            let mut size = 0;
            for _ in 0..200 {
                size = lifecycle(api.as_ref(), STATES);
            }
            let before = resident();
            for _ in 0..LIFECYCLES {
                lifecycle(api.as_ref(), STATES);
            }
            let grown = resident().saturating_sub(before);
            let leak = (LIFECYCLES * STATES * size) as u64;
            println!(
                "{model} FMI {version}: {LIFECYCLES} lifecycles of {STATES} unfreed states of {size} B: resident \
                memory grew {grown} B (a leak would be {leak} B)"
            );
            assert!(
                grown < leak / 5,
                "{model} FMI {version}: resident memory grew {grown} B over {LIFECYCLES} \
                lifecycles; leaking the states would be {leak} B"
            );
        }
    }
}
