//! The physics step's convergence, open loop (no controller, so no chaos): a start, two turns and a stop, and the
//! heading the encoders miss (true heading less the wheel angles'), at 1 ms down to 1/32 ms against 1/64 ms. With
//! an argument, `cargo run --release -p agv-plant --example step_study VARIANT`, one stiff part is taken out at a
//! time: VARIANT is one of nofric, castor_inertia, no_inductance, soft_tire, no_castor_drag.

use agv_core::kinematics::WheelSpeeds;
use agv_plant::Plant;
use agv_plant::{PhysicsParams, PhysicsPlant};

fn run(dt: f64, mutate: &dyn Fn(&mut PhysicsParams)) -> (f64, f64, f64, f64) {
    let mut p = PhysicsParams { physics_step: dt, ..PhysicsParams::default() };
    mutate(&mut p);
    let mut plant = PhysicsPlant::new(p.clone()).unwrap();
    let w = 0.05 / 0.051;
    let phases = [(2.0, w, w), (5.0, 1.3 * w, 0.7 * w), (3.0, 0.6 * w, 1.4 * w), (2.0, 0.0, 0.0)];
    for (dur, r, l) in phases {
        for _ in 0..(dur / 0.1_f64).round() as usize {
            plant.step(0.1, WheelSpeeds { right: r, left: l });
        }
    }
    let t = plant.truth();
    let n = p.drive.gear_ratio;
    let ar = t.wheels.right.motor_angle / n;
    let al = t.wheels.left.motor_angle / n;
    let dist = 0.5 * (p.wheel_radius_right * ar + p.wheel_radius_left * al);
    (plant.missed_heading(), t.pose.x, t.pose.y, dist)
}

fn main() {
    let which = std::env::args().nth(1).unwrap_or_default();
    let mutate: Box<dyn Fn(&mut PhysicsParams)> = match which.as_str() {
        "nofric" => Box::new(|p| p.castor.swivel_friction = 0.0),
        "castor_inertia" => Box::new(|p| p.castor.inertia = 5e-3),
        "heavy_rotor" => Box::new(|p| p.drive.rotor_inertia *= 10.0),
        "slow_loop" => Box::new(|p| p.speed_loop.kp = 5.0),
        "no_inductance" => Box::new(|p| p.drive.inductance = 0.0),
        "soft_tire" => Box::new(|p| {
            p.tire.v_adhesion_min = 0.05;
            p.tire.v_slide_min = 0.15;
        }),
        "eff1" => Box::new(|p| p.drive.gear_efficiency = 1.0),
        "no_transfer" => Box::new(|p| p.body.com_height = 0.0),
        "no_coulomb" => Box::new(|p| p.drive.coulomb_friction = 0.0),
        "no_loadsens" => Box::new(|p| p.tire.load_sensitivity = 0.0),
        "no_castor_drag" => Box::new(|p| {
            p.castor.swivel_friction = 0.0;
            p.castor.rolling_resistance = 0.0;
        }),
        _ => Box::new(|_| {}),
    };
    let reference = run(1e-3 / 64.0, &*mutate);
    for k in 0..6 {
        let dt = 1e-3 / f64::powi(2.0, k);
        let (h, x, y, d) = run(dt, &*mutate);
        println!(
            "dt {:8.4} ms heading drift {:9.5} mrad (err {:8.5})  x {:9.6} y {:9.6} (err {:7.4} mm) dist {:.6}",
            dt * 1e3,
            h * 1e3,
            (h - reference.0) * 1e3,
            x,
            y,
            ((x - reference.1).hypot(y - reference.2)) * 1e3,
            d
        );
    }
    println!("ref heading drift {:.5} mrad", reference.0 * 1e3);
}
