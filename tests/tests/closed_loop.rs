//! The closed loop of the physics plant three ways, with the same numbers: native; both FMUs co-simulated from
//! Rust through the `fmi` crate (Gauss-Seidel, as the native loop); both FMUs co-simulated by libcosim from the
//! shipped OspSystemStructure.xml (Jacobi, against the native loop run with Jacobi coupling).

use agv::scenario::Coupling;
use agv::{run as native_run, Scenario};
use agv_fmu::models::{controller, plant};
use agv_tests::{fmu, python_script};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation as _, Common as _};

const TS: f64 = 0.1;

#[test]
fn fmi_crate_co_simulation_of_both_fmus_matches_native_to_the_bit() {
    let native = native_run(&Scenario::default()).unwrap();
    let c_import: Fmi2Import = fmi::import::from_path(fmu("2.0", "AgvController")).unwrap();
    let p_import: Fmi2Import = fmi::import::from_path(fmu("2.0", "AgvPlant")).unwrap();
    let mut c = c_import.instantiate_cs("controller", false, true).unwrap();
    let mut p = p_import.instantiate_cs("plant", false, true).unwrap();
    for i in [&mut c, &mut p] {
        i.setup_experiment(None, 0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
    }
    let v = |n: &str| plant::INFO.vr(n).unwrap();
    let pose_vrs = [v("x"), v("y"), v("theta")];
    let commands = [controller::INFO.vr("wheelSpeedRightCmd").unwrap(), controller::INFO.vr("wheelSpeedLeftCmd").unwrap()];
    for (k, row) in native.rows.iter().enumerate() {
        // Gauss-Seidel: plant outputs -> controller inputs -> controller outputs -> plant inputs -> both step.
        let mut counts = [0; 2];
        p.get_integer(&[plant::vr::ENCODER_LEFT, plant::vr::ENCODER_RIGHT], &mut counts).unwrap();
        let mut pose = [0.0; 3];
        p.get_real(&pose_vrs, &mut pose).unwrap();
        assert_eq!(pose.map(f64::to_bits), [row.truth.x, row.truth.y, row.truth.theta].map(f64::to_bits), "sample {k}: plant pose");
        c.set_integer(&[controller::vr::ENCODER_LEFT, controller::vr::ENCODER_RIGHT], &counts).unwrap();
        let mut cmd = [0.0; 2];
        c.get_real(&commands, &mut cmd).unwrap();
        let w = row.control.wheel_commands;
        assert_eq!(cmd.map(f64::to_bits), [w.right, w.left].map(f64::to_bits), "sample {k}: commands");
        p.set_real(&[plant::vr::WHEEL_SPEED_RIGHT_CMD, plant::vr::WHEEL_SPEED_LEFT_CMD], &cmd).unwrap();
        let t = k as f64 * TS;
        c.do_step(t, TS, true).unwrap();
        p.do_step(t, TS, true).unwrap();
    }
}

#[test]
fn libcosim_closed_loop_from_the_system_structure_matches_native_jacobi_to_the_bit() {
    let scenario = Scenario { coupling: Coupling::Jacobi, ..Default::default() };
    let native = native_run(&scenario).unwrap();
    let stop = native.rows.last().unwrap().control.time;
    let structure = fmu("2.0", "AgvController").with_file_name("OspSystemStructure.xml");
    let out = python_script("libcosim_closed_loop.py", &[structure.to_str().unwrap(), &format!("{stop}")]);
    let rows: Vec<Vec<f64>> = out.lines().skip_while(|l| !l.starts_with("t,")).skip(1).map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
    assert_eq!(rows.len(), native.rows.len(), "libcosim rows");
    for (k, (cosim, row)) in rows.iter().zip(&native.rows).enumerate() {
        let truth = [row.truth.x, row.truth.y, row.truth.theta];
        assert_eq!([cosim[1], cosim[2], cosim[3]].map(f64::to_bits), truth.map(f64::to_bits), "sample {k}: plant pose {cosim:?} vs {truth:?}");
        let counts = row.detail.unwrap().encoders;
        assert_eq!((cosim[4] as i32, cosim[5] as i32), (counts.left, counts.right), "sample {k}: counts");
    }
    let gauss_seidel = native_run(&Scenario::default()).unwrap();
    let (j, g) = (native.rows.last().unwrap(), gauss_seidel.rows.last().unwrap());
    println!("Jacobi vs Gauss-Seidel end: {:.3} mm apart", j.truth.distance(&g.truth) * 1e3);
}

/// Two plant instances with different floors, stepped in turn, each as it runs alone.
#[test]
fn plant_instances_in_one_process_stay_independent() {
    let import: Fmi2Import = fmi::import::from_path(fmu("2.0", "AgvPlant")).unwrap();
    let mu = plant::INFO.vr("frictionCoefficient").unwrap();
    let mu_slide = plant::INFO.vr("slidingFrictionCoefficient").unwrap();
    let make = |name: &str, friction: f64| {
        let mut i = import.instantiate_cs(name, false, true).unwrap();
        i.setup_experiment(None, 0.0, None).unwrap();
        i.set_real(&[mu, mu_slide], &[friction, 0.8 * friction]).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        i.set_real(&[plant::vr::WHEEL_SPEED_RIGHT_CMD, plant::vr::WHEEL_SPEED_LEFT_CMD], &[20.0, 4.0]).unwrap();
        i
    };
    let pose = |i: &mut fmi::fmi2::instance::InstanceCS| {
        let mut p = [0.0; 3];
        i.get_real(&[plant::INFO.vr("x").unwrap(), plant::INFO.vr("y").unwrap(), plant::INFO.vr("theta").unwrap()], &mut p).unwrap();
        p
    };
    let (mut dry, mut wet) = (make("dry", 0.8), make("wet", 0.05));
    for k in 0..30 {
        dry.do_step(k as f64 * TS, TS, true).unwrap();
        wet.do_step(k as f64 * TS, TS, true).unwrap();
    }
    let mut alone = make("alone", 0.05);
    for k in 0..30 {
        alone.do_step(k as f64 * TS, TS, true).unwrap();
    }
    let (d, w, a) = (pose(&mut dry), pose(&mut wet), pose(&mut alone));
    assert_eq!(w, a, "the wet instance differs from the same one alone");
    assert!((d[2] - w[2]).abs() > 0.05, "a 1 m/s turn on a wet floor should turn less: dry {d:?}, wet {w:?}");
}
