//! Debug: constant setpoints, print the truth.
use agv_controller::kinematics::WheelSpeeds;
use agv_plant::{PhysicsParams, PhysicsPlant, Plant};
fn main() {
    let args: Vec<f64> = std::env::args().skip(1).map(|a| a.parse().unwrap()).collect();
    let (r, l) = (args.first().copied().unwrap_or(1.0), args.get(1).copied().unwrap_or(1.0));
    let mut p = PhysicsPlant::new(PhysicsParams::default()).unwrap();
    for k in 0..50 {
        p.step(0.1, WheelSpeeds { right: r, left: l });
        let t = p.truth();
        if k % 10 == 9 {
            println!("t={:.1} pose=({:.4},{:.4},{:.4}) v={:.5} vy={:.5} w={:.5} castor={:.3} Fcl={:.3}", p.time(), t.pose.x, t.pose.y, t.pose.theta, t.forward_speed, t.lateral_speed, t.turn_rate, t.castor_angle, t.castor_lateral_force);
            for w in &t.wheels { println!("   wheel {:.4} slip {:.6} angle {:.6} fx {:.3} fy {:.3}", w.speed, w.slip_velocity, w.slip_angle, w.force_longitudinal, w.force_lateral); }
        }
    }
}
