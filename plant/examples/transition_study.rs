//! Where the physics step's error arises, open loop: a straight start, a turn of wheel speeds (1 + A, 1 - A) times
//! the paper's, the reverse turn, and straight again, each 0.1 s command held. It prints the heading the
//! encoders miss (true heading less the wheel angles') against a 1/64 ms step, in mrad, after the first 0.1 s,
//! after 0.5 s and at the end of each phase, at 1 ms and 0.25 ms:
//! `cargo run --release -p agv-plant --example transition_study [A]` (default 0.3). Variables change one part at a
//! time: STOP=1 ends at standstill instead of straight; ROTOR=F scales the rotor inertia by F; KP=K sets the
//! speed loop's gain; VADH=V the tyre's adhesion slip velocity (its sliding one 3 V); ETA=E the gear efficiency.

use agv_core::kinematics::WheelSpeeds;
use agv_plant::Plant;
use agv_plant::{PhysicsParams, PhysicsPlant};

/// The missed heading at the reporting points of a run at step `dt` (s) with turn amplitude `a`.
fn run(dt: f64, a: f64) -> Vec<f64> {
    let mut p = PhysicsParams { physics_step: dt, ..PhysicsParams::default() };
    if let Ok(j) = std::env::var("ROTOR") {
        p.drive.rotor_inertia *= j.parse::<f64>().unwrap();
    }
    if let Ok(k) = std::env::var("KP") {
        p.speed_loop.kp = k.parse().unwrap();
    }
    if let Ok(v) = std::env::var("VADH") {
        p.tire.v_adhesion_min = v.parse().unwrap();
        p.tire.v_slide_min = 3.0 * p.tire.v_adhesion_min;
    }
    if let Ok(e) = std::env::var("ETA") {
        p.drive.gear_efficiency = e.parse().unwrap();
    }
    let mut plant = PhysicsPlant::new(p).unwrap();
    let w = 0.05 / 0.051;
    let last = if std::env::var("STOP").is_ok() { 0.0 } else { w };
    let (outer, inner) = ((1.0 + a) * w, (1.0 - a) * w);
    let phases = [(2.0, w, w), (5.0, outer, inner), (3.0, inner, outer), (2.0, last, last)];
    let mut out = Vec::new();
    for (dur, r, l) in phases {
        for k in 0..(dur / 0.1_f64).round() as usize {
            plant.step(0.1, WheelSpeeds { right: r, left: l });
            if k == 0 || k == 4 {
                out.push(plant.missed_heading());
            }
        }
        out.push(plant.missed_heading());
    }
    out
}

fn main() {
    let a: f64 = std::env::args().nth(1).map_or(0.3, |s| s.parse().unwrap());
    let reference = run(1e-3 / 64.0, a);
    for dt in [1e-3, 2.5e-4] {
        let v = run(dt, a);
        let errs: Vec<String> = v.iter().zip(&reference).map(|(a, b)| format!("{:+.4}", (a - b) * 1e3)).collect();
        println!("dt {:.4} ms: {}", dt * 1e3, errs.join(" "));
    }
    println!("ref: {}", reference.iter().map(|x| format!("{:+.4}", x * 1e3)).collect::<Vec<_>>().join(" "));
}
