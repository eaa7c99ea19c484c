//! Runs the physics plant for 60 simulated seconds (for profilers).
use agv_core::kinematics::WheelSpeeds;
use agv_plant::{PhysicsParams, PhysicsPlant, Plant};
fn main() {
    let mut p = PhysicsPlant::new(PhysicsParams::default()).unwrap();
    let t = std::time::Instant::now();
    for _ in 0..600 {
        p.step(0.1, WheelSpeeds { right: 1.2, left: 0.8 });
    }
    println!("{:?} per step", t.elapsed() / 60_000);
}
