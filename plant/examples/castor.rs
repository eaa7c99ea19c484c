//! Debug: castor flip.
use agv_controller::kinematics::WheelSpeeds;
use agv_plant::{PhysicsParams, PhysicsPlant, Plant};
fn main() {
    let mut p = PhysicsPlant::new(PhysicsParams::default()).unwrap();
    for k in 0..80 {
        let w = if k < 20 { 2.0 } else { -2.0 };
        p.step(0.1, WheelSpeeds { right: w, left: w });
        let t = p.truth();
        println!("t={:.1} castor={:.4} F={:.3} v={:.4} vy={:.5} w={:.5} th={:.5}", p.time(), t.castor_angle, t.castor_lateral_force, t.forward_speed, t.lateral_speed, t.turn_rate, t.pose.theta);
    }
}
