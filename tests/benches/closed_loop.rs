//! Speed of the plants and of the paper's scenario. `cargo xtask bench` runs this and prints the table with the
//! real-time factors.

use agv_controller::profile::SpeedProfile;
use agv_controller::{ControllerParams, SampledController};
use agv_core::kinematics::WheelSpeeds;
use agv_matrix::{Engine, NativeEngine};
use agv_plant::{PhysicsParams, PhysicsPlant, Plant};
use agv_sim::{run, PlantKind, Scenario};
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use rayon::prelude::*;

fn benches(c: &mut Criterion) {
    let mut plant = PhysicsPlant::new(PhysicsParams::default()).unwrap();
    let setpoints = WheelSpeeds { right: 1.2, left: 0.8 };
    plant.set_setpoints(setpoints);
    c.bench_function("physics plant step 1 ms", |b| b.iter(|| plant.step(black_box(1e-3), setpoints)));

    let controller = SampledController::new(ControllerParams::default()).unwrap();
    let counts = plant.encoder_counts();
    c.bench_function("controller sample", |b| b.iter(|| black_box(controller.preview(black_box(counts)))));
    // The limited speed profile: planned once when the controller is built, then only interpolated per sample.
    let limited = ControllerParams { speed_profile: SpeedProfile::Limited, ..Default::default() };
    c.bench_function("limited profile plan, paper path", |b| {
        b.iter(|| SampledController::new(black_box(limited.clone())).unwrap())
    });
    let on_profile = SampledController::new(limited).unwrap();
    c.bench_function("controller sample, limited profile", |b| {
        b.iter(|| black_box(on_profile.preview(black_box(counts))))
    });

    let mut group = c.benchmark_group("paper scenario 49 s");
    group.sample_size(10);
    group.bench_function("physics plant", |b| b.iter(|| run(black_box(&Scenario::default())).unwrap()));
    let ideal = Scenario { plant: PlantKind::Ideal, ..Default::default() };
    group.bench_function("ideal plant", |b| b.iter(|| run(black_box(&ideal)).unwrap()));
    group.finish();

    // A long mission: the warehouse loop (102.9 m, 548.9 s with its stations), EKF, markers and beacons.
    let text = include_str!("../../docs/missions/warehouse_markers.toml");
    let mission = Scenario::from_toml(text).unwrap();
    let mut group = c.benchmark_group("warehouse mission 549 s");
    group.sample_size(10);
    group.bench_function("EKF, markers and beacons", |b| b.iter(|| run(black_box(&mission)).unwrap()));
    group.finish();

    // The matrix runner: 20 paper-path physics cases over rayon's two threads (a core each here).
    let spec = agv_matrix::Spec::from_toml(
        "[base]\nplant = \"physics\"\n[axes]\n\"initial_pose.y\" = { range = { start = 0.0, stop = 0.01, num = 20 } }",
    )
    .unwrap();
    let cases = agv_matrix::plan(&spec).unwrap();
    let pool = rayon::ThreadPoolBuilder::new().num_threads(2).build().unwrap();
    let mut group = c.benchmark_group("matrix");
    group.sample_size(10);
    group.bench_function("20 physics cases 2 jobs", |b| {
        b.iter(|| {
            pool.install(|| {
                cases
                    .par_iter()
                    .map(|case| agv_matrix::runner::execute(case, &NativeEngine, None).0)
                    .collect::<Vec<_>>()
            })
        })
    });
    group.finish();
    fmu_engine(c);
    rapier_joint_assembly(c);
}

/// Where the physics step's rapier time goes: the plant's world (chassis and castor on a revolute joint with a
/// friction motor) stepped with forces set on both bodies every step, as the plant does, and untouched. Any
/// mutable access to a jointed body makes rapier 0.36 rebuild its joint assembly in the next step.
fn rapier_joint_assembly(c: &mut Criterion) {
    use rapier2d_f64::prelude::*;
    let world = || {
        let mut world = PhysicsWorld::new();
        world.gravity = Vector::ZERO;
        world.integration_parameters.dt = 1e-3;
        world.integration_parameters.num_solver_iterations = 1;
        let mass = |m, i| MassProperties::new(Vector::ZERO, m, i);
        let chassis = world
            .bodies
            .insert(RigidBodyBuilder::dynamic().additional_mass_properties(mass(20.0, 0.4)).can_sleep(false).build());
        let castor = world.bodies.insert(
            RigidBodyBuilder::dynamic()
                .translation(Vector::new(-0.2, 0.0))
                .additional_mass_properties(mass(0.2, 4e-5))
                .can_sleep(false)
                .build(),
        );
        let joint = RevoluteJointBuilder::new()
            .local_anchor1(Vector::new(-0.2, 0.0))
            .motor_model(MotorModel::ForceBased)
            .motor_velocity(0.0, 1e3)
            .motor_max_force(0.05);
        world.impulse_joints.insert(chassis, castor, joint, true);
        (world, chassis, castor)
    };
    let mut group = c.benchmark_group("rapier step chassis and castor joint");
    let (mut forced, chassis, castor) = world();
    group.bench_function("forces set each step", |b| {
        b.iter(|| {
            for (handle, force) in [(chassis, Vector::new(1.0, 0.2)), (castor, Vector::new(0.0, 0.01))] {
                let body = &mut forced.bodies[handle];
                body.reset_forces(false);
                body.add_force(black_box(force), false);
            }
            forced.step();
        })
    });
    let (mut untouched, _, _) = world();
    group.bench_function("untouched", |b| b.iter(|| untouched.step()));
    group.finish();
}

/// The paper scenario through the FMUs (`--engine fmu`), FMI 2 and 3, against the native row above.
fn fmu_engine(c: &mut Criterion) {
    use agv_fmu_engine::{FmuEngine, FmuEngineOptions};
    let fmu_dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/fmu");
    let mut group = c.benchmark_group("fmu engine 49 s");
    group.sample_size(10);
    for version in [2u8, 3] {
        let options = FmuEngineOptions {
            fmu_dir: fmu_dir.clone(),
            fmi_version: version,
            controller_fmu: None,
            controller_parameters: Default::default(),
        };
        let engine = FmuEngine::new(&options).expect("the FMUs: run `cargo xtask fmu` first");
        group.bench_function(format!("fmi{version}"), |b| {
            b.iter(|| engine.run(black_box(&Scenario::default())).unwrap())
        });
    }
    group.finish();
}

criterion_group!(all, benches);
criterion_main!(all);
