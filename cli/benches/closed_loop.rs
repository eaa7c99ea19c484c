//! Speed of the plants and of the paper's scenario. `cargo xtask bench` runs this and prints the table with the
//! real-time factors.

use agv::scenario::PlantKind;
use agv::{run, Scenario};
use agv_controller::kinematics::WheelSpeeds;
use agv_controller::{ControllerParams, SampledController};
use agv_plant::{PhysicsParams, PhysicsPlant, Plant};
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

    let mut group = c.benchmark_group("paper scenario 49 s");
    group.sample_size(10);
    group.bench_function("physics plant", |b| b.iter(|| run(black_box(&Scenario::default())).unwrap()));
    let ideal = Scenario { plant: PlantKind::Ideal, ..Default::default() };
    group.bench_function("ideal plant", |b| b.iter(|| run(black_box(&ideal)).unwrap()));
    group.finish();

    // The matrix runner: 20 paper-path physics cases over rayon's two threads (a core each here).
    let spec = agv::matrix::Spec::from_toml("[base]\nplant = \"physics\"\n[axes]\n\"initial_pose.y\" = { range = { start = 0.0, stop = 0.01, num = 20 } }").unwrap();
    let cases = agv::matrix::plan(&spec).unwrap();
    let pool = rayon::ThreadPoolBuilder::new().num_threads(2).build().unwrap();
    let mut group = c.benchmark_group("matrix");
    group.sample_size(10);
    group.bench_function("20 physics cases 2 jobs", |b| b.iter(|| pool.install(|| cases.par_iter().map(|case| agv::matrix::runner::execute(case, &agv::matrix::engine::Engine::Native).0).collect::<Vec<_>>())));
    group.finish();
    fmu_engine(c);
}

/// The paper scenario through the FMUs (`--engine fmu`), FMI 2 and 3, against the native row above.
#[cfg(feature = "fmu-engine")]
fn fmu_engine(c: &mut Criterion) {
    use agv::matrix::engine::{Engine, EngineChoice};
    let fmu_dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/fmu");
    let mut group = c.benchmark_group("fmu engine 49 s");
    group.sample_size(10);
    for version in [2u8, 3] {
        let engine = Engine::load(&EngineChoice::Fmu { fmu_dir: fmu_dir.clone(), fmi_version: version, controller_fmu: None }, &Default::default()).expect("the FMUs: run `cargo xtask fmu` first");
        group.bench_function(format!("fmi{version}"), |b| b.iter(|| engine.run(black_box(&Scenario::default())).unwrap()));
    }
    group.finish();
}

#[cfg(not(feature = "fmu-engine"))]
fn fmu_engine(_: &mut Criterion) {}

criterion_group!(all, benches);
criterion_main!(all);
