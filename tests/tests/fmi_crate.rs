//! The FMUs loaded from Rust with the `fmi` crate (rust-fmi), in a closed loop with the ideal plant: the same
//! numbers as the native loop, to the bit; and FMU states through the crate.

use agv_core::kinematics::WheelSpeeds;
use agv_fmi::numbering::Numbering;
use agv_fmu_controller_model::INFO;
use agv_plant::{IdealPlant, IdealPlantParams};
use agv_sim::{run as native_run, Scenario};
use agv_tests::{fmu, initialized_fmi2};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation as _, Common as _};
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::{CoSimulation as _, Common as _, Fmi3Model as _, GetSet as _};

const TS: f64 = 0.1;

/// The FMU's outputs (in the order of [`output_vrs`]) equal the native sample's, to the bit.
fn assert_native(k: usize, out: &[f64; 6], row: &agv_sim::Sample) {
    let n = &row.control;
    let expected =
        [n.wheel_commands.right, n.wheel_commands.left, n.estimate.x, n.estimate.y, n.estimate.theta, n.lyapunov];
    for (i, (a, b)) in out.iter().zip(expected).enumerate() {
        assert_eq!(a.to_bits(), b.to_bits(), "sample {k}, output {i}: FMU {a} vs native {b}");
    }
}

fn output_vrs() -> [u32; 6] {
    let v = |n| INFO.vr(n).unwrap();
    [v("wheelSpeedRightCmd"), v("wheelSpeedLeftCmd"), v("xEst"), v("yEst"), v("thetaEst"), v("lyapunov")]
}

#[test]
fn fmi2_closed_loop_with_the_ideal_plant_matches_native_to_the_bit() {
    let native = native_run(&Scenario::paper()).unwrap();
    let import: Fmi2Import = fmi::import::from_path(fmu("2.0", "AgvController")).unwrap();
    let mut c = initialized_fmi2(&import, "controller");
    let mut plant = IdealPlant::new(IdealPlantParams::default()).unwrap();
    let mut out = [0.0; 6];
    for (k, row) in native.rows.iter().enumerate() {
        let counts = plant.encoder_counts();
        c.set_integer(
            &[INFO.vr("encoderLeft").unwrap(), INFO.vr("encoderRight").unwrap()],
            &[counts.left, counts.right],
        )
        .unwrap();
        c.get_real(&output_vrs(), &mut out).unwrap();
        assert_native(k, &out, row);
        assert_eq!(plant.pose(), row.truth, "sample {k}: plant poses differ");
        c.do_step(k as f64 * TS, TS, true).unwrap();
        plant.step(TS, WheelSpeeds { right: out[0], left: out[1] });
    }
}

#[test]
fn fmi3_closed_loop_with_the_ideal_plant_matches_native_to_the_bit() {
    let native = native_run(&Scenario::paper()).unwrap();
    let import: Fmi3Import = fmi::import::from_path(fmu("3.0", "AgvController")).unwrap();
    let mut c = import.instantiate_cs("controller", false, true, false, false, &[]).unwrap();
    c.enter_initialization_mode(None, 0.0, None).unwrap();
    c.exit_initialization_mode().unwrap();
    let mut plant = IdealPlant::new(IdealPlantParams::default()).unwrap();
    let mut out = [0.0f64; 6];
    for (k, row) in native.rows.iter().enumerate() {
        let counts = plant.encoder_counts();
        // FMI 3 numbers the variables by their position, time first.
        let vr3 = |name| Numbering::Fmi3.vr(INFO.vr(name).unwrap() as usize);
        c.set_int32(&[vr3("encoderLeft"), vr3("encoderRight")], &[counts.left, counts.right]).unwrap();
        let outputs: Vec<u32> = output_vrs().iter().map(|&r| Numbering::Fmi3.vr(r as usize)).collect();
        c.get_float64(&outputs, &mut out).unwrap();
        assert_native(k, &out, row);
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
        c.do_step(k as f64 * TS, TS, true, &mut event, &mut terminate, &mut early, &mut last).unwrap();
        assert!((last - (k + 1) as f64 * TS).abs() < 1e-9);
        plant.step(TS, WheelSpeeds { right: out[0], left: out[1] });
    }
}

/// Drives an FMI 2 controller for samples k0..k1 with the ideal plant, returning the outputs.
fn drive(c: &mut fmi::fmi2::instance::InstanceCS, plant: &mut IdealPlant, k0: usize, k1: usize) -> Vec<[f64; 6]> {
    let mut rows = Vec::new();
    for k in k0..k1 {
        let counts = plant.encoder_counts();
        c.set_integer(
            &[INFO.vr("encoderLeft").unwrap(), INFO.vr("encoderRight").unwrap()],
            &[counts.left, counts.right],
        )
        .unwrap();
        let mut out = [0.0; 6];
        c.get_real(&output_vrs(), &mut out).unwrap();
        c.do_step(k as f64 * TS, TS, true).unwrap();
        plant.step(TS, WheelSpeeds { right: out[0], left: out[1] });
        rows.push(out);
    }
    rows
}

#[test]
fn fmi2_state_round_trips_through_the_fmi_crate() {
    let import: Fmi2Import = fmi::import::from_path(fmu("2.0", "AgvController")).unwrap();
    let mut a = initialized_fmi2(&import, "a");
    let mut plant = IdealPlant::new(IdealPlantParams::default()).unwrap();
    drive(&mut a, &mut plant, 0, 150);
    let state = a.get_fmu_state().unwrap();
    let saved_plant = plant.clone();
    let first = drive(&mut a, &mut plant, 150, 300);

    // Restored in the same instance.
    let status: Result<_, _> = a.set_fmu_state(&state).into();
    status.unwrap();
    let mut plant_again = saved_plant.clone();
    assert_eq!(drive(&mut a, &mut plant_again, 150, 300), first);

    // Serialized, then deserialized into a fresh instance.
    let bytes = a.serialize_fmu_state(&state).unwrap();
    let mut b = import.instantiate_cs("b", false, true).unwrap();
    let restored = b.deserialize_fmu_state(&bytes).unwrap();
    let status: Result<_, _> = b.set_fmu_state(&restored).into();
    status.unwrap();
    let mut plant_fresh = saved_plant.clone();
    assert_eq!(drive(&mut b, &mut plant_fresh, 150, 300), first);

    // Garbage is refused with an error, not a crash.
    assert!(b.deserialize_fmu_state(&[0xAB; 300]).is_err());
    let mut flipped = bytes.clone();
    let at = flipped.len() / 3;
    flipped.truncate(at);
    assert!(b.deserialize_fmu_state(&flipped).is_err());
}
