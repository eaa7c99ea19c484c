//! Speed of the plants and of the paper's scenario. `cargo xtask bench` runs this and prints the table with the
//! real-time factors.

use agv::scenario::PlantKind;
use agv::{run, Scenario};
use agv_controller::kinematics::WheelSpeeds;
use agv_controller::{ControllerParams, SampledController};
use agv_plant::{PhysicsParams, PhysicsPlant, Plant};
use criterion::{black_box, criterion_group, criterion_main, Criterion};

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
}

criterion_group!(all, benches);
criterion_main!(all);
