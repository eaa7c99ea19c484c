//! The physics step's convergence through a hard stop, open loop: 40 kg of payload at 0.2 m/s on a floor of
//! mu 0.5 / 0.375, told to stop at once. The drives brake at the supply's limit, the wheels slip into the slide
//! and the chassis skids on past them; the skid (`PhysicsPlant::missed_travel`: the chassis' travel less the
//! wheels' r a) is what the encoders miss. `cargo run --release -p agv-plant --example stop_study` prints its
//! error at 1 ms down to 1/16 ms against 1/64 ms; with the argument `trace`, the first 60 ms of the stop at 1 ms
//! and at 1/32 ms.

use agv_core::kinematics::WheelSpeeds;
use agv_plant::Plant;
use agv_plant::{PhysicsParams, PhysicsPlant};

/// Seconds at 0.2 m/s before the stop.
const CRUISE: f64 = 2.0;

fn stopping_plant(physics_step: f64) -> PhysicsPlant {
    let mut p = PhysicsParams { physics_step, ..PhysicsParams::default() };
    p.body.payload_mass = 40.0;
    (p.tire.mu_adhesion, p.tire.mu_slide) = (0.5, 0.375);
    let mut plant = PhysicsPlant::new(p.clone()).unwrap();
    let w = 0.2 / p.wheel_radius_right;
    for _ in 0..(CRUISE / 0.1).round() as usize {
        plant.step(0.1, WheelSpeeds { right: w, left: w });
    }
    plant
}

fn skid_after_stop(physics_step: f64) -> f64 {
    let mut plant = stopping_plant(physics_step);
    plant.step(1.0, WheelSpeeds { right: 0.0, left: 0.0 });
    plant.missed_travel()
}

fn trace() {
    let mut coarse = stopping_plant(1e-3);
    let mut fine = stopping_plant(1e-3 / 32.0);
    println!("ms  chassis speed (m/s) 1 ms / 1/32 ms, right wheel's force (N), skid (mm)");
    for k in 1..=60 {
        for plant in [&mut coarse, &mut fine] {
            plant.step(1e-3, WheelSpeeds { right: 0.0, left: 0.0 });
        }
        let (a, b) = (coarse.truth(), fine.truth());
        println!(
            "{k:3} v {:.4} / {:.4}  F {:7.2} / {:7.2}  skid {:+.4} / {:+.4}",
            a.forward_speed,
            b.forward_speed,
            a.wheels.right.force_longitudinal,
            b.wheels.right.force_longitudinal,
            coarse.missed_travel() * 1e3,
            fine.missed_travel() * 1e3
        );
    }
}

fn main() {
    if std::env::args().nth(1).as_deref() == Some("trace") {
        return trace();
    }
    let reference = skid_after_stop(1e-3 / 64.0);
    println!("skid after the stop at 1/64 ms: {:.5} mm", reference * 1e3);
    for k in 0..5 {
        let dt = 1e-3 / f64::powi(2.0, k);
        let s = skid_after_stop(dt);
        println!("dt {:8.4} ms skid {:.5} mm (error {:+.5} mm)", dt * 1e3, s * 1e3, (s - reference) * 1e3);
    }
}
