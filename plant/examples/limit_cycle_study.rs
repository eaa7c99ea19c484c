//! The physics step on the paper's limit cycle, open loop: the default matrix's oscillating cell (40 kg payload,
//! mu 0.3 / 0.225) driven as the saturated controller drives it, the turn-rate command at +-w_max and
//! alternating every sample at 0.2 m/s, for 10 s. Prints, at 1 ms down to 1/8 ms against 1/16 ms, the heading
//! the encoders miss, the heading's and the position's error, and a line of the 100 samples: `#` where a drive
//! wheel's slip ratio passed 0.3, `+` 0.1, `.` neither; and the work, the physics steps taken (sub-steps near the
//! tyre law's peak included) per step.
//!
//! `cargo run --release -p agv-plant --example limit_cycle_study [KEY=VALUE ...]`: each argument a TOML line
//! over the cell's parameters, as a scenario's `[physics_plant]` writes it, e.g. `speed_loop.kp=15`,
//! `speed_loop.supply_voltage=11` or `initial_pose.y=1e-6` (book/src/physics/verification.md).

use agv_core::kinematics::WheelSpeeds;
use agv_plant::Plant;
use agv_plant::{PhysicsParams, PhysicsPlant};

/// The cell's physics parameters with the arguments' lines over them.
const CELL: &str = "body.payload_mass = 40.0\ntire.mu_adhesion = 0.3\ntire.mu_slide = 0.225\n";

/// What one run ends with: the heading the encoders miss (rad), the pose (m, m, rad) and the spin line.
struct Outcome {
    missed: f64,
    x: f64,
    y: f64,
    theta: f64,
    spins: String,
    /// Physics steps taken, sub-steps included, per step of `dt`.
    work: f64,
}

/// One 10 s run at the physics step `dt` (s).
fn run(params: &PhysicsParams, dt: f64) -> Outcome {
    let mut plant = PhysicsPlant::new(PhysicsParams { physics_step: dt, ..params.clone() }).unwrap();
    // The paper's v_r and +-w_max, commanded through the geometry the plant is built with (eq. 4).
    let (v, w, half_track) = (0.2, 0.785, params.half_track);
    let (r_right, r_left) = (params.wheel_radius_right, params.wheel_radius_left);
    let mut spins = String::new();
    for k in 0..100 {
        let turn = if k % 2 == 0 { w } else { -w };
        let (right, left) = ((v + turn * half_track) / r_right, (v - turn * half_track) / r_left);
        let mut peak: f64 = 0.0;
        for _ in 0..100 {
            plant.step(0.001, WheelSpeeds { right, left });
            let wheels = &plant.truth().wheels;
            peak = peak.max(wheels.right.slip_ratio.abs()).max(wheels.left.slip_ratio.abs());
        }
        spins.push(if peak > 0.3 {
            '#'
        } else if peak > 0.1 {
            '+'
        } else {
            '.'
        });
    }
    let pose = plant.truth().pose;
    Outcome {
        missed: plant.missed_heading(),
        x: pose.x,
        y: pose.y,
        theta: pose.theta,
        spins,
        work: plant.physics_steps() as f64 / (10.0 / dt),
    }
}

fn main() {
    let overrides: Vec<String> = std::env::args().skip(1).map(|a| a.replacen('=', " = ", 1)).collect();
    // An argument naming one of the cell's own keys replaces that line (TOML refuses a key given twice).
    let key = |line: &str| line.split('=').next().unwrap_or("").trim().to_string();
    let cell = CELL.lines().filter(|line| !overrides.iter().any(|o| key(o) == key(line)));
    let text = format!("{}\n{}\n", cell.collect::<Vec<_>>().join("\n"), overrides.join("\n"));
    let params: PhysicsParams = toml::from_str(&text).unwrap_or_else(|e| panic!("{text}: {e}"));
    let reference = run(&params, 1e-3 / 16.0);
    println!("{} (1/16 ms)", reference.spins);
    for k in 0..4 {
        let dt = 1e-3 / f64::powi(2.0, k);
        let o = run(&params, dt);
        println!(
            "dt {:6.4} ms missed {:8.4} mrad (err {:8.4}) theta err {:8.4} mrad pos err {:7.3} mm, work {:.3}x",
            dt * 1e3,
            o.missed * 1e3,
            (o.missed - reference.missed) * 1e3,
            (o.theta - reference.theta) * 1e3,
            (o.x - reference.x).hypot(o.y - reference.y) * 1e3,
            o.work,
        );
        println!("{}", o.spins);
    }
}
