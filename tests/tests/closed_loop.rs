//! The closed loop of the physics plant three ways, with the same numbers: native; both FMUs co-simulated from
//! Rust through the `fmi` crate (Gauss-Seidel, as the native loop); both FMUs co-simulated by libcosim from the
//! shipped OspSystemStructure.xml (Jacobi, against the native loop run with Jacobi coupling).

use agv_controller::profile::SpeedProfile;
use agv_core::counts::Measurements;
use agv_fmi::variable::{Causality, VarType};
use agv_fmi::ModelInfo;
use agv_fmu_controller_model as controller;
use agv_fmu_plant_model as plant;
use agv_fmu_system_model as system;
use agv_plant::physics::GroundTruth;
use agv_sim::Coupling;
use agv_sim::{run as native_run, Scenario};
use agv_tests::{controller_expected, fmu, initialized_fmi2, python_script};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation as _, Common as _};

const TS: f64 = 0.1;

/// Every output of AgvPlant, by name, from the native run's ground truth (right wheel first in `wheels`) and the
/// readings the controller took (a range of none is 0 through the FMU).
fn plant_expected(d: &GroundTruth, measured: &Measurements) -> Vec<(&'static str, f64)> {
    let (r, l) = (&d.wheels.right, &d.wheels.left);
    let (marker, beacons) = (&measured.marker, &measured.beacons);
    let range = |k: usize| if beacons.ranges[k].is_nan() { 0.0 } else { beacons.ranges[k] };
    let name = |k: usize| &*Box::leak(format!("beaconRange{}", k + 1).into_boxed_str());
    let ranges = (0..8).map(|k| (name(k), range(k)));
    ranges
        .chain([
            ("markerCount", marker.count as f64),
            ("markerId", marker.id as f64),
            ("markerX", marker.relative.x),
            ("markerY", marker.relative.y),
            ("markerTheta", marker.relative.theta),
            ("markerCapturedAt", marker.captured_at),
            ("beaconEpoch", beacons.count as f64),
            ("beaconCapturedAt", beacons.captured_at),
            ("measuringLeft", d.measuring.left as f64),
            ("measuringRight", d.measuring.right as f64),
        ])
        .chain(truth_expected(d, r, l))
        .collect()
}

/// AgvPlant's outputs of the ground truth.
fn truth_expected(
    d: &GroundTruth,
    r: &agv_plant::physics::WheelTruth,
    l: &agv_plant::physics::WheelTruth,
) -> Vec<(&'static str, f64)> {
    vec![
        ("encoderLeft", d.encoders.left as f64),
        ("encoderRight", d.encoders.right as f64),
        ("x", d.pose.x),
        ("y", d.pose.y),
        ("theta", d.pose.theta),
        ("forwardSpeed", d.forward_speed),
        ("lateralSpeed", d.lateral_speed),
        ("turnRate", d.turn_rate),
        ("wheelSpeedRight", r.speed),
        ("wheelSpeedLeft", l.speed),
        ("slipRight", r.slip_velocity),
        ("slipLeft", l.slip_velocity),
        ("slipRatioRight", r.slip_ratio),
        ("slipRatioLeft", l.slip_ratio),
        ("slipAngleRight", r.slip_angle),
        ("slipAngleLeft", l.slip_angle),
        ("currentRight", r.current),
        ("currentLeft", l.current),
        ("voltageRight", r.voltage),
        ("voltageLeft", l.voltage),
        ("castorAngle", d.castor_angle),
        ("gyroCounts", d.gyro as f64),
        ("markerValid", d.marker_valid as u8 as f64),
    ]
}

/// Reads every output of an FMI 2 instance by name, as f64 (Integer and Boolean converted).
fn outputs(i: &mut fmi::fmi2::instance::InstanceCS, info: &ModelInfo) -> Vec<(&'static str, f64)> {
    let mut out = Vec::new();
    for (vr, v) in info.variables.iter().enumerate().filter(|(_, v)| v.causality == Causality::Output) {
        let vr = [vr as u32];
        let value = match v.ty {
            VarType::Real => {
                let mut x = [0.0];
                i.get_real(&vr, &mut x).unwrap();
                x[0]
            }
            VarType::Integer => {
                let mut x = [0];
                i.get_integer(&vr, &mut x).unwrap();
                x[0] as f64
            }
            VarType::Boolean => {
                let mut x = [0];
                i.get_boolean(&vr, &mut x).unwrap();
                (x[0] != 0) as u8 as f64
            }
        };
        out.push((v.name, value));
    }
    out
}

/// The outputs read equal the expected ones, name by name and to the bit, and every output is checked.
fn assert_outputs(k: usize, model: &str, mut read: Vec<(&'static str, f64)>, mut expected: Vec<(&'static str, f64)>) {
    read.sort_by_key(|(n, _)| *n);
    expected.sort_by_key(|(n, _)| *n);
    let names = |v: &[(&str, f64)]| v.iter().map(|(n, _)| n.to_string()).collect::<Vec<_>>();
    assert_eq!(names(&read), names(&expected), "{model}: the outputs checked are not the FMU's outputs");
    for ((name, a), (_, b)) in read.iter().zip(&expected) {
        assert_eq!(a.to_bits(), b.to_bits(), "sample {k}: {model}.{name} is {a} through the FMU, {b} natively");
    }
}

#[test]
fn fmi_crate_co_simulation_of_both_fmus_matches_native_to_the_bit_in_every_output() {
    let native = native_run(&Scenario::default()).unwrap();
    let c_import: Fmi2Import = fmi::import::from_path(fmu("2.0", "AgvController")).unwrap();
    let p_import: Fmi2Import = fmi::import::from_path(fmu("2.0", "AgvPlant")).unwrap();
    let mut c = initialized_fmi2(&c_import, "controller");
    let mut p = initialized_fmi2(&p_import, "plant");
    let (cv, pv) = (|n: &str| controller::INFO.vr(n).unwrap(), |n: &str| plant::INFO.vr(n).unwrap());
    for (k, row) in native.rows.iter().enumerate() {
        // Gauss-Seidel: plant outputs -> controller inputs -> controller outputs -> plant inputs -> both step.
        assert_outputs(
            k,
            "AgvPlant",
            outputs(&mut p, &plant::INFO),
            plant_expected(&row.detail.unwrap(), &row.measured),
        );
        let mut counts = [0; 3];
        p.get_integer(&[pv("encoderLeft"), pv("encoderRight"), pv("gyroCounts")], &mut counts).unwrap();
        c.set_integer(&[cv("encoderLeft"), cv("encoderRight"), cv("gyroCounts")], &counts).unwrap();
        assert_outputs(k, "AgvController", outputs(&mut c, &controller::INFO), controller_expected(&row.control));
        let mut cmd = [0.0; 2];
        c.get_real(&[cv("wheelSpeedRightCmd"), cv("wheelSpeedLeftCmd")], &mut cmd).unwrap();
        p.set_real(&[pv("wheelSpeedRightCmd"), pv("wheelSpeedLeftCmd")], &cmd).unwrap();
        let t = k as f64 * TS;
        c.do_step(t, TS, true).unwrap();
        p.do_step(t, TS, true).unwrap();
    }
}

/// AgvSystem's own outputs, by name, from the native row.
fn system_expected(row: &agv_sim::Sample) -> Vec<(&'static str, f64)> {
    let (truth, c) = (row.truth, &row.control);
    let e = agv_controller::tracking::TrackingError::between(&truth, &c.reference.pose);
    let prefixed = |prefix: &str, list: Vec<(&'static str, f64)>| {
        list.into_iter().map(|(n, v)| (&*Box::leak(format!("{prefix}.{n}").into_boxed_str()), v)).collect::<Vec<_>>()
    };
    let mut all = prefixed("controller", controller_expected(c));
    all.extend(prefixed("plant", plant_expected(&row.detail.unwrap(), &row.measured)));
    all.extend([
        ("e1True", e.tangential),
        ("e2True", e.lateral),
        ("e3True", e.heading),
        ("drift", truth.distance(&c.estimate)),
        ("headingDrift", agv_core::angle::wrap_angle(truth.theta - c.estimate.theta)),
    ]);
    all
}

#[test]
fn the_system_fmu_is_the_native_closed_loop_to_the_bit_in_every_output() {
    let native = native_run(&Scenario::default()).unwrap();
    let import: Fmi2Import = fmi::import::from_path(fmu("2.0", "AgvSystem")).unwrap();
    let mut s = initialized_fmi2(&import, "system");
    for (k, row) in native.rows.iter().enumerate() {
        assert_outputs(k, "AgvSystem", outputs(&mut s, &system::INFO), system_expected(row));
        s.do_step(k as f64 * TS, TS, true).unwrap();
    }
}

#[test]
fn libcosim_closed_loop_from_the_system_structure_matches_native_jacobi_to_the_bit() {
    // The shipped structure runs the controller with commandDelaySamples = 1.
    let mut scenario = Scenario { coupling: Coupling::Jacobi, ..Default::default() };
    scenario.controller.command_delay_samples = 1;
    let native = native_run(&scenario).unwrap();
    let stop = native.rows.last().unwrap().control.time;
    let structure = fmu("2.0", "AgvController").with_file_name("OspSystemStructure.xml");
    let out = python_script("libcosim_closed_loop.py", &[structure.to_str().unwrap(), &format!("{stop}")]);
    let rows: Vec<Vec<f64>> = out
        .lines()
        .skip_while(|l| !l.starts_with("t,"))
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), native.rows.len(), "libcosim rows");
    for (k, (cosim, row)) in rows.iter().zip(&native.rows).enumerate() {
        let truth = [row.truth.x, row.truth.y, row.truth.theta];
        assert_eq!(
            [cosim[1], cosim[2], cosim[3]].map(f64::to_bits),
            truth.map(f64::to_bits),
            "sample {k}: plant pose {cosim:?} vs {truth:?}"
        );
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
        i.set_real(
            &[plant::INFO.vr("wheelSpeedRightCmd").unwrap(), plant::INFO.vr("wheelSpeedLeftCmd").unwrap()],
            &[20.0, 4.0],
        )
        .unwrap();
        i
    };
    let pose = |i: &mut fmi::fmi2::instance::InstanceCS| {
        let mut p = [0.0; 3];
        i.get_real(
            &[plant::INFO.vr("x").unwrap(), plant::INFO.vr("y").unwrap(), plant::INFO.vr("theta").unwrap()],
            &mut p,
        )
        .unwrap();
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

/// The poses an SSP master printed (t, x, y, theta per line), against the native rows at the same instants.
fn assert_poses(master: &str, set: &str, printed: &str, native: &agv_sim::Run) {
    let rows: Vec<Vec<f64>> = printed
        .lines()
        .skip_while(|l| !l.starts_with("t,"))
        .skip(1)
        .map(|l| {
            l.split(',')
                .map(|v| v.trim().parse().unwrap_or_else(|_| panic!("{master}, {set}: not a number: {v:?} in {l:?}")))
                .collect()
        })
        .collect();
    assert_eq!(rows.len() + 1, native.rows.len(), "{master}, {set}: rows");
    for (k, row) in rows.iter().enumerate() {
        let n = &native.rows[k + 1];
        assert_eq!(
            [row[1], row[2], row[3]].map(f64::to_bits),
            [n.truth.x, n.truth.y, n.truth.theta].map(f64::to_bits),
            "{master}, {set}, t = {}",
            row[0]
        );
    }
}

#[test]
fn the_shipped_ssp_runs_in_fmpy_and_libcosim_as_the_native_loop() {
    let ssp = fmu("2.0", "AgvController").with_file_name("AgvClosedLoop.ssp");
    // The sets of the SSP as native scenarios; every set runs the controller with commandDelaySamples = 1.
    type Set = (&'static str, fn(&mut Scenario));
    let sets: [Set; 5] = [
        ("paper", |_| {}),
        ("wet_floor", |s| {
            s.physics_plant.tire.mu_adhesion = 0.3;
            s.physics_plant.tire.mu_slide = 0.22;
        }),
        ("heavy_payload", |s| {
            s.physics_plant.body.payload_mass = 40.0;
            s.physics_plant.body.payload_x = 0.15;
            s.physics_plant.body.payload_y = 0.05;
        }),
        ("wheel_radius_error", |s| s.physics_plant.wheel_radius_right = 0.051 * 1.005),
        ("limited_profile", |s| {
            s.controller.speed_profile = SpeedProfile::Limited;
            s.controller.reference_speed = 0.2;
            s.physics_plant.tire.mu_adhesion = 0.2;
            s.physics_plant.tire.mu_slide = 0.15;
        }),
    ];
    for (set, apply) in sets {
        let mut scenario = Scenario::default();
        scenario.controller.command_delay_samples = 1;
        apply(&mut scenario);
        let native = native_run(&scenario).unwrap();
        let stop = native.rows.last().unwrap().control.time;
        let printed = python_script("ssp_closed_loop.py", &[ssp.to_str().unwrap(), set, &format!("{stop}"), "fmpy"]);
        assert_poses("fmpy", set, &printed, &native);
    }
    // The one encoder resolution of the package feeds both sides, in one unit: 6400 counts per wheel turn.
    let mut scenario = Scenario::default();
    scenario.controller.command_delay_samples = 1;
    scenario.controller.encoder_counts_per_rev = 6400;
    scenario.physics_plant.encoder_counts_per_rev = 6400;
    let native = native_run(&scenario).unwrap();
    let stop = native.rows.last().unwrap().control.time;
    let printed =
        python_script("ssp_closed_loop.py", &[ssp.to_str().unwrap(), "paper", &format!("{stop}"), "fmpy", "6400"]);
    let bound = printed.lines().find(|l| l.starts_with("bound:")).expect("the bound values");
    for value in ["controller.encoderCountsPerRev=6400", "plant.encoderCountsPerRev=6400"] {
        assert!(bound.split(' ').any(|v| v == value), "{value} not in {bound}");
    }
    assert_poses("fmpy", "paper at 6400 counts per wheel turn", &printed, &native);
    // libcosim runs it with the components' first bindings (the paper set), Jacobi; it reads no parameter mapping,
    // so the FMUs keep their own encoder defaults, which are the package's.
    let mut scenario = Scenario { coupling: Coupling::Jacobi, ..Default::default() };
    scenario.controller.command_delay_samples = 1;
    let native = native_run(&scenario).unwrap();
    let stop = native.rows.last().unwrap().control.time;
    let printed =
        python_script("ssp_closed_loop.py", &[ssp.to_str().unwrap(), "paper", &format!("{stop}"), "libcosim"]);
    assert_poses("libcosim", "paper", &printed, &native);
}

/// Sets `values` (by name) on an instantiated FMI 2 instance of the model `info`, initialises it.
fn initialized_with(
    import: &Fmi2Import,
    info: &ModelInfo,
    values: &[(&str, agv_fmi::variable::Value)],
) -> fmi::fmi2::instance::InstanceCS {
    use agv_fmi::variable::Value;
    let mut instance = import.instantiate_cs(info.name, false, true).unwrap();
    instance.setup_experiment(None, 0.0, None).unwrap();
    for (name, value) in values {
        let vr = [info.vr(name).unwrap_or_else(|| panic!("{} has no {name}", info.name))];
        match *value {
            Value::Real(v) => instance.set_real(&vr, &[v]).unwrap(),
            Value::Integer(v) => instance.set_integer(&vr, &[v]).unwrap(),
            Value::Boolean(v) => instance.set_boolean(&vr, &[v as i32]).unwrap(),
        };
    }
    instance.enter_initialization_mode().unwrap();
    instance.exit_initialization_mode().unwrap();
    instance
}

/// The absolute fixes between the two FMUs: a marker floor, three ceiling beacons and the measuring wheels on
/// both sides, every connection of the SSP and OSP structures exchanged Gauss-Seidel through the `fmi` crate,
/// give the native loop's every output to the bit, and the readings do reach the controller.
#[test]
fn the_fixes_pass_between_the_fmus_as_in_the_native_loop() {
    use agv_fmi::variable::Value;
    let grid = agv_fmu_floor::FloorGrid { spacing: 0.1, columns: 16, rows: 16, x: 0.0, y: 0.0 };
    let beacons = [(0.0, 2.0), (2.0, 0.0), (2.0, 2.0)].map(|(x, y)| agv_core::marker::Beacon { x, y, height: 2.5 });
    let mut scenario = Scenario::default();
    scenario.controller.estimator = agv_controller::estimator::Estimator::Ekf;
    scenario.controller.odometry_source = agv_controller::estimator::OdometrySource::Measuring;
    // The turn's and the travel's scale errors estimated: the fixes make the travel's observable.
    (scenario.controller.ekf_turn_scale_sigma, scenario.controller.ekf_turn_scale_walk) = (0.05, 0.02);
    scenario.controller.ekf_travel_scale_sigma = 0.01;
    scenario.physics_plant.marker_reader.enabled = true;
    scenario.physics_plant.beacon_receiver.enabled = true;
    scenario.physics_plant.measuring_wheels.enabled = true;
    scenario.markers = grid.markers();
    scenario.beacons = beacons.to_vec();
    let native = native_run(&scenario).unwrap();
    let last = native.rows.last().unwrap().measured;
    assert!(last.marker.count > 10 && last.beacons.count > 10 && last.measuring.right > 1000, "{last:?}");
    let filter = native.rows.last().unwrap().control.filter;
    assert!(filter.turn_scale != 0.0 && filter.travel_scale != 0.0, "{filter:?}");
    let mut floor = vec![
        ("markerGridSpacing", Value::Real(grid.spacing)),
        ("markerGridColumns", Value::Integer(16)),
        ("markerGridRows", Value::Integer(16)),
        ("beaconCount", Value::Integer(3)),
    ];
    let slots = [("beacon1X", "beacon1Y", "beacon1Height"), ("beacon2X", "beacon2Y", "beacon2Height")];
    let slots = slots.into_iter().chain([("beacon3X", "beacon3Y", "beacon3Height")]);
    for ((x, y, height), b) in slots.zip(beacons) {
        floor.extend([(x, Value::Real(b.x)), (y, Value::Real(b.y)), (height, Value::Real(b.height))]);
    }
    let controller_values = [
        ("estimator", Value::Integer(2)),
        ("odometrySource", Value::Integer(1)),
        ("ekfTurnScaleSigma", Value::Real(0.05)),
        ("ekfTurnScaleWalk", Value::Real(0.02)),
        ("ekfTravelScaleSigma", Value::Real(0.01)),
    ];
    let plant_values = [
        ("markerReaderEnabled", Value::Boolean(true)),
        ("beaconReceiverEnabled", Value::Boolean(true)),
        ("measuringWheelsEnabled", Value::Boolean(true)),
    ];
    let c_import: Fmi2Import = fmi::import::from_path(fmu("2.0", "AgvController")).unwrap();
    let p_import: Fmi2Import = fmi::import::from_path(fmu("2.0", "AgvPlant")).unwrap();
    let mut c = initialized_with(&c_import, &controller::INFO, &[&floor[..], &controller_values].concat());
    let mut p = initialized_with(&p_import, &plant::INFO, &[&floor[..], &plant_values].concat());
    let connections = agv_fmu::ssp::connections();
    let exchange = |from: &mut fmi::fmi2::instance::InstanceCS, to: &mut fmi::fmi2::instance::InstanceCS, side| {
        let (from_info, to_info) =
            if side == "plant" { (&*plant::INFO, &*controller::INFO) } else { (&*controller::INFO, &*plant::INFO) };
        for (_, _, name) in connections.iter().filter(|(f, _, _)| *f == side) {
            let (a, b) = ([from_info.vr(name).unwrap()], [to_info.vr(name).unwrap()]);
            match from_info.variables[a[0] as usize].ty {
                VarType::Real => {
                    let mut v = [0.0];
                    from.get_real(&a, &mut v).unwrap();
                    to.set_real(&b, &v).unwrap();
                }
                VarType::Integer => {
                    let mut v = [0];
                    from.get_integer(&a, &mut v).unwrap();
                    to.set_integer(&b, &v).unwrap();
                }
                VarType::Boolean => unreachable!("no Boolean signal between the FMUs"),
            }
        }
    };
    for (k, row) in native.rows.iter().enumerate() {
        let expected = plant_expected(&row.detail.unwrap(), &row.measured);
        assert_outputs(k, "AgvPlant", outputs(&mut p, &plant::INFO), expected);
        exchange(&mut p, &mut c, "plant");
        assert_outputs(k, "AgvController", outputs(&mut c, &controller::INFO), controller_expected(&row.control));
        exchange(&mut c, &mut p, "controller");
        let t = k as f64 * TS;
        c.do_step(t, TS, true).unwrap();
        p.do_step(t, TS, true).unwrap();
    }
}
