//! The physics step on the paper's limit cycle, open loop: the default matrix's oscillating cell (40 kg payload,
//! mu 0.3 / 0.225) driven as the saturated controller drives it, the turn-rate command at +-w_max and
//! alternating every sample at 0.2 m/s, for 10 s. Prints, at 1 ms down to 1/8 ms against 1/16 ms, the heading
//! the encoders miss, the heading's and the position's error, and a line of the 100 samples: `#` where a drive
//! wheel's slip ratio passed 0.3, `+` 0.1, `.` neither. `cargo run --release -p agv-plant --example
//! limit_cycle_study VARIANT`: VARIANT changes one part (see `main`), `offset` starts 1 um off.

use agv_core::kinematics::WheelSpeeds;
use agv_plant::Plant;
use agv_plant::{PhysicsParams, PhysicsPlant};

/// One 10 s run at the physics step `dt` (s): the missed heading (rad), the pose (m, m, rad) and the spin line.
fn run(dt: f64, mutate: &dyn Fn(&mut PhysicsParams)) -> (f64, f64, f64, f64, String) {
    let mut p = PhysicsParams { physics_step: dt, ..PhysicsParams::default() };
    p.body.payload_mass = 40.0;
    p.tire.mu_adhesion = 0.3;
    p.tire.mu_slide = 0.225;
    mutate(&mut p);
    let mut plant = PhysicsPlant::new(p).unwrap();
    let (v, w, b, r) = (0.2, 0.785, 0.12, 0.051);
    let fast = (v + w * b) / r;
    let slow = (v - w * b) / r;
    let mut pattern = String::new();
    for k in 0..100 {
        let s =
            if k % 2 == 0 { WheelSpeeds { right: fast, left: slow } } else { WheelSpeeds { right: slow, left: fast } };
        let mut peak: f64 = 0.0;
        for _ in 0..100 {
            plant.step(0.001, s);
            let wheels = &plant.truth().wheels;
            peak = peak.max(wheels.right.slip_ratio.abs()).max(wheels.left.slip_ratio.abs());
        }
        pattern.push(if peak > 0.3 {
            '#'
        } else if peak > 0.1 {
            '+'
        } else {
            '.'
        });
    }
    let t = plant.truth();
    (plant.missed_heading(), t.pose.x, t.pose.y, t.pose.theta, pattern)
}

fn main() {
    let which = std::env::args().nth(1).unwrap_or_default();
    let mutate: Box<dyn Fn(&mut PhysicsParams)> = match which.as_str() {
        "nofric" => Box::new(|p| p.castor.swivel_friction = 0.0),
        "heavy_rotor" => Box::new(|p| p.drive.rotor_inertia *= 10.0),
        "slow_loop" => Box::new(|p| p.speed_loop.kp = 5.0),
        "offset" => Box::new(|p| p.initial_pose.y = 1e-6),
        "v11" => Box::new(|p| p.speed_loop.supply_voltage = 11.0),
        "v13" => Box::new(|p| p.speed_loop.supply_voltage = 13.0),
        "kp15" => Box::new(|p| p.speed_loop.kp = 15.0),
        "kp30" => Box::new(|p| p.speed_loop.kp = 30.0),
        "kp10" => Box::new(|p| p.speed_loop.kp = 10.0),
        "no_integral" => Box::new(|p| p.speed_loop.integral_time = 1e6),
        "low_voltage" => Box::new(|p| p.speed_loop.supply_voltage = 6.0),
        "high_voltage" => Box::new(|p| p.speed_loop.supply_voltage = 24.0),
        "no_inductance" => Box::new(|p| p.drive.inductance = 0.0),
        "soft_tire" => Box::new(|p| {
            p.tire.v_adhesion_min = 0.05;
            p.tire.v_slide_min = 0.15;
        }),
        "flat" => Box::new(|p| p.tire.mu_slide = p.tire.mu_adhesion),
        "eff1" => Box::new(|p| p.drive.gear_efficiency = 1.0),
        "no_transfer" => Box::new(|p| p.body.com_height = 0.0),
        "no_coulomb" => Box::new(|p| p.drive.coulomb_friction = 0.0),
        "no_loadsens" => Box::new(|p| p.tire.load_sensitivity = 0.0),
        "dry" => Box::new(|p| {
            p.tire.mu_adhesion = 0.8;
            p.tire.mu_slide = 0.6;
        }),
        "no_castor_drag" => Box::new(|p| {
            p.castor.swivel_friction = 0.0;
            p.castor.rolling_resistance = 0.0;
        }),
        _ => Box::new(|_| {}),
    };
    let reference = run(1e-3 / 16.0, &*mutate);
    println!("    {} (1/16 ms)", reference.4);
    for k in 0..4 {
        let dt = 1e-3 / f64::powi(2.0, k);
        let (h, x, y, th, pattern) = run(dt, &*mutate);
        println!(
            "{which:>14} dt {:6.4} ms missed {:8.4} mrad (err {:8.4}) theta err {:8.4} mrad pos err {:7.3} mm",
            dt * 1e3,
            h * 1e3,
            (h - reference.0) * 1e3,
            (th - reference.3) * 1e3,
            ((x - reference.1).hypot(y - reference.2)) * 1e3,
        );
        println!("    {pattern}");
    }
}
