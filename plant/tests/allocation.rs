//! Over a whole case, the physics plant allocates nothing beyond what rapier's own step does: its allocations
//! per physics step, counted with a global allocator, equal those of a copy of its rapier world stepped bare. (rapier2d
//! 0.36.1 rebuilds its `StageSync` cursors, one small `Vec`, on every step:
//! `dynamics/solver/staged_island_solver/init.rs`, `self.sync = StageSync::new(num_workers)`; debug builds add
//! its solver-graph validation. Both are rapier's; the plant's share is what this test holds at zero.)

use agv_alloc_count::{allocations, Counting};
use agv_core::kinematics::WheelSpeeds;
use agv_plant::{PhysicsParams, PhysicsPlant, Plant};
use rapier2d_f64::prelude::*;

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Without libtest's harness (`harness = false`): the count is the whole process's, and libtest's own thread
/// may allocate while a test runs; once in a clean-clone CI run it added 4 allocations to the count.
fn main() {
    the_plant_adds_no_allocation_to_rapiers_step_over_a_whole_case();
    println!("the_plant_adds_no_allocation_to_rapiers_step_over_a_whole_case: ok");
}

/// Allocations of `steps` calls of `step`, after `warm_up` calls not counted.
fn count(warm_up: usize, steps: usize, mut step: impl FnMut(usize)) -> usize {
    for k in 0..warm_up {
        step(k);
    }
    let before = allocations();
    for k in warm_up..warm_up + steps {
        step(k);
    }
    allocations() - before
}

/// Allocations per step of a copy of the plant's own rapier world, stepped bare for `steps` steps with a force
/// reset and added every step, as the plant adds its tyre forces (without waking the bodies).
fn rapier_per_step(plant: &PhysicsPlant, steps: usize) -> f64 {
    let bytes = bincode::serialize(plant.rapier_world()).unwrap();
    let mut world: PhysicsWorld = bincode::deserialize(&bytes).unwrap();
    let chassis = world.bodies.iter().next().unwrap().0;
    count(10, steps, |k| {
        let body = &mut world.bodies[chassis];
        body.reset_forces(false);
        body.reset_torques(false);
        body.add_force_at_point(Vector::new(1.0, 0.1 * (k as f64 * 1e-3).sin()), Vector::new(0.0, 0.1), false);
        world.step();
    }) as f64
        / steps as f64
}

fn the_plant_adds_no_allocation_to_rapiers_step_over_a_whole_case() {
    let mut plant = PhysicsPlant::new(PhysicsParams::default()).unwrap();
    // 60 s of samples at Ts = 0.1 s: start, turns both ways, a stop, as a case drives them.
    let samples = 600;
    let mut steps = 0;
    let allocations = count(1, samples, |k| {
        let t = k as f64 * 0.1;
        let turn = 0.3 * (t / 7.0).sin();
        let speed = if t > 50.0 { 0.0 } else { 2.0 };
        let before = plant.physics_steps();
        plant.step(0.1, WheelSpeeds { right: speed + turn, left: speed - turn });
        if k > 0 {
            // The first sample is count's warm-up, not counted.
            steps += plant.physics_steps() - before;
        }
    });
    // Per physics step taken, the sub-steps near the tyre law's peak included: each is one rapier step.
    let per_step = allocations as f64 / steps as f64;
    let rapier = rapier_per_step(&plant, 10_000);
    assert_eq!(per_step, rapier, "the plant allocates {per_step} a physics step, rapier's own step {rapier}");
}
