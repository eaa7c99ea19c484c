//! What the physics plant must show, each against an independent expectation.
#![allow(clippy::field_reassign_with_default)]

use agv_core::kinematics::WheelSpeeds;
use agv_plant::gyro::{GyroGrade, GyroParams};
use agv_plant::physics::params::{FrictionZone, ZoneShape};
use agv_plant::{IdealPlant, IdealPlantParams, PhysicsParams, PhysicsPlant, Plant};
use std::f64::consts::PI;

fn grippy() -> PhysicsParams {
    let mut p = PhysicsParams::default();
    p.tire.mu_adhesion = 5.0;
    p.tire.mu_slide = 4.0;
    p
}

/// A smooth wheel-speed profile (rad/s): both wheels rise and fall as sin^2, with a turn in the middle.
fn profile(t: f64, duration: f64) -> WheelSpeeds {
    let envelope = (PI * (t / duration).clamp(0.0, 1.0)).sin().powi(2);
    let turn = 0.3 * (2.0 * PI * t / duration).sin();
    WheelSpeeds { right: envelope * (1.0 + turn), left: envelope * (1.0 - turn) }
}

#[test]
fn no_slip_limit_matches_the_ideal_plant_to_a_few_encoder_quanta() {
    let duration = 20.0;
    let mut physics = PhysicsPlant::new(grippy()).unwrap();
    let mut ideal = IdealPlant::new(IdealPlantParams::default()).unwrap();
    let dt = 0.01;
    for k in 0..((duration + 2.0) / dt) as usize {
        let speeds = profile(k as f64 * dt, duration);
        physics.step(dt, speeds);
        ideal.step(dt, speeds);
    }
    let (a, b) = (physics.pose(), ideal.pose());
    // One encoder count is 2 pi r / 3200 = 0.1 mm of wheel travel.
    let quantum = 2.0 * PI * 0.051 / 3200.0;
    let distance = a.distance(&b);
    println!(
        "after {:.3} m: {:.4} mm apart ({:.1} quanta), heading {:.4} mrad",
        b.x.hypot(b.y),
        distance * 1e3,
        distance / quantum,
        (a.theta - b.theta) * 1e3
    );
    assert!(b.x.hypot(b.y) > 0.4, "the profile must travel: {b:?}");
    assert!(distance < 5.0 * quantum, "{distance} m apart");
    assert!((a.theta - b.theta).abs() < 5.0 * quantum / 0.24, "heading {} vs {}", a.theta, b.theta);
    let (ca, cb) = (physics.encoder_counts(), ideal.encoder_counts());
    assert!((ca.left - cb.left).abs() <= 3 && (ca.right - cb.right).abs() <= 3, "{ca:?} vs {cb:?}");
}

#[test]
fn speed_loop_step_response_is_the_analytic_first_order() {
    let mut p = PhysicsParams::default();
    p.drive.coulomb_friction = 0.0;
    p.castor.rolling_resistance = 0.0;
    p.castor.swivel_friction = 0.0;
    p.speed_loop.kp = 5.0;
    let d = &p.drive;
    // One drive carries the wheel, the reflected rotor and half the robot's mass (straight run).
    let mass = p.body.mass + p.castor.mass;
    let inertia = d.wheel_inertia + d.gear_ratio.powi(2) * d.rotor_inertia + 0.5 * mass * p.wheel_radius_right.powi(2);
    let damping = d.gear_ratio.powi(2)
        * d.gear_efficiency
        * (d.torque_constant * d.torque_constant / d.resistance + d.viscous_friction);
    let gain = d.gear_ratio * d.gear_efficiency * d.torque_constant / d.resistance / damping;
    let tau_mech = inertia / damping;
    // Pole cancellation makes the closed loop first order with tau = Ti / (Kp K).
    p.speed_loop.integral_time = tau_mech;
    let tau = tau_mech / (p.speed_loop.kp * gain);
    let mut plant = PhysicsPlant::new(p).unwrap();
    let setpoint = 0.5;
    let dt = 1e-3;
    let mut crossing = None;
    for k in 1..=2000 {
        plant.step(dt, WheelSpeeds { right: setpoint, left: setpoint });
        let w = plant.truth().wheels.right.speed;
        if crossing.is_none() && w >= (1.0 - (-1.0f64).exp()) * setpoint {
            crossing = Some(k as f64 * dt);
        }
    }
    let measured = crossing.expect("the wheel never reached 63 % of the setpoint");
    let steady = plant.truth().wheels.right.speed;
    println!("tau: measured {measured:.4} s, analytic {tau:.4} s; steady {steady:.5} of {setpoint}");
    assert!((measured / tau - 1.0).abs() < 0.05, "time constant {measured} vs {tau}");
    assert!((steady / setpoint - 1.0).abs() < 0.05, "steady state {steady} vs {setpoint}");
}

#[test]
fn locked_wheels_slide_to_a_stop_at_mu_g() {
    let p = PhysicsParams::default();
    let mut plant = PhysicsPlant::new(p.clone()).unwrap();
    plant.set_velocity(0.8, 0.0, 0.0);
    plant.set_brake(true);
    let loads = plant.normal_loads();
    let mass = p.body.mass + p.castor.mass;
    // Both wheels slide at mu_slide; the castor keeps rolling, with its rolling resistance.
    let expected = (p.tire.mu_slide * (loads.left + loads.right) + p.castor.rolling_resistance * loads.castor) / mass;
    let mut times = Vec::new();
    let mut t = 0.0;
    let dt = 1e-3;
    for _ in 0..1000 {
        plant.step(dt, WheelSpeeds::default());
        t += dt;
        let v = plant.truth().forward_speed;
        for (i, mark) in [0.6, 0.3].iter().enumerate() {
            if times.len() == i && v <= *mark {
                times.push(t);
            }
        }
    }
    assert_eq!(times.len(), 2, "did not slow through 0.6 and 0.3 m/s");
    let deceleration = 0.3 / (times[1] - times[0]);
    println!(
        "deceleration {deceleration:.4} m/s^2, expected {expected:.4} (mu_slide g = {:.4})",
        p.tire.mu_slide * p.gravity
    );
    assert!((deceleration / expected - 1.0).abs() < 0.05, "{deceleration} vs {expected}");
    assert!(plant.truth().forward_speed.abs() < 1e-3, "still moving: {}", plant.truth().forward_speed);
}

/// Mean |slip angle| of both wheels in a steady turn of radius `radius` at `speed`.
fn turning_slip(params: PhysicsParams, speed: f64, radius: f64) -> (f64, f64) {
    let b = params.half_track;
    let r = params.wheel_radius_right;
    let w = speed / radius;
    let setpoints = WheelSpeeds { right: (speed + b * w) / r, left: (speed - b * w) / r };
    let mut plant = PhysicsPlant::new(params).unwrap();
    for _ in 0..60 {
        plant.step(0.1, setpoints);
    }
    let t = plant.truth();
    let slip = 0.5 * (t.wheels.right.slip_angle.abs() + t.wheels.left.slip_angle.abs());
    // Achieved radius from the pose rates.
    (slip, t.forward_speed / t.turn_rate)
}

#[test]
fn lateral_slip_grows_with_speed_and_payload_and_a_slippery_zone_slides() {
    let base = PhysicsParams::default();
    let slips: Vec<f64> = [0.1, 0.3, 0.6].iter().map(|&v| turning_slip(base.clone(), v, 0.5).0).collect();
    println!("slip angles at 0.1, 0.3, 0.6 m/s: {slips:?}");
    assert!(slips[0] < slips[1] && slips[1] < slips[2], "{slips:?}");
    let mut loaded = base.clone();
    loaded.body.payload_mass = 30.0;
    let heavy = turning_slip(loaded, 0.6, 0.5).0;
    println!("with 30 kg payload: {heavy}");
    assert!(heavy > slips[2], "{heavy} vs {}", slips[2]);
    // A low-friction floor everywhere the robot goes: it cannot hold the 0.5 m radius at 0.6 m/s
    // (0.72 m/s^2 needed, mu g = 0.49 m/s^2).
    let mut wet = base.clone();
    wet.zones.push(FrictionZone {
        shape: ZoneShape::Circle { x: 0.0, y: 0.0, radius: 50.0 },
        mu_adhesion: 0.05,
        mu_slide: 0.04,
    });
    let (wet_slip, wet_radius) = turning_slip(wet, 0.6, 0.5);
    let (_, dry_radius) = turning_slip(base, 0.6, 0.5);
    println!("radius dry {dry_radius:.3} m, wet {wet_radius:.3} m, wet slip angle {wet_slip:.3}");
    assert!((dry_radius - 0.5).abs() < 0.05, "dry radius {dry_radius}");
    assert!(!(0.0..=0.6).contains(&wet_radius) || wet_slip > 0.1, "wet: radius {wet_radius}, slip {wet_slip}");
}

#[test]
fn castor_aligns_behind_its_swivel_and_flips_on_reversal() {
    let mut p = PhysicsParams::default();
    p.castor.initial_angle = PI / 2.0;
    let mut plant = PhysicsPlant::new(p).unwrap();
    let forward = WheelSpeeds { right: 2.0, left: 2.0 };
    for _ in 0..20 {
        plant.step(0.1, forward);
    }
    let aligned = plant.truth().castor_angle;
    println!("castor after 2 s forward from 90 deg: {aligned:.4} rad");
    assert!(aligned.abs() < 0.05, "{aligned}");
    // Trailing straight is an unstable equilibrium when reversing: the small residual angle grows at about
    // v / trail, then the castor swings round.
    for _ in 0..60 {
        plant.step(0.1, WheelSpeeds { right: -2.0, left: -2.0 });
    }
    let flipped = plant.truth().castor_angle;
    println!("after 6 s backward: {flipped:.4} rad");
    assert!(flipped.abs() > PI - 0.1, "{flipped}");
}

#[test]
fn a_wheel_radius_mismatch_bends_a_straight_run_as_the_geometry_predicts() {
    let mut p = grippy();
    p.wheel_radius_right = 0.051 * 1.01;
    let (rr, rl, b) = (p.wheel_radius_right, p.wheel_radius_left, p.half_track);
    let mut plant = PhysicsPlant::new(p).unwrap();
    let omega = 2.0;
    for _ in 0..100 {
        plant.step(0.1, WheelSpeeds { right: omega, left: omega });
    }
    // Both wheels at omega: w = (r_R - r_L) omega / (2 b), v = (r_R + r_L) omega / 2.
    let predicted_rate = (rr - rl) * omega / (2.0 * b);
    let rate = plant.truth().turn_rate;
    let heading = plant.pose().theta;
    println!("turn rate {rate:.6} rad/s, predicted {predicted_rate:.6}; heading after 10 s {heading:.4}");
    assert!((rate / predicted_rate - 1.0).abs() < 0.05, "{rate} vs {predicted_rate}");
    assert!(heading > 0.8 * predicted_rate * 10.0, "{heading}");
}

#[test]
fn saved_plant_continues_bit_identically() {
    // A noisy gyro: its generator's state is in the bytes, so the restored plant reads the same words.
    let gyro = GyroParams { grade: GyroGrade::Mpu6050, seed: 7, ..Default::default() };
    let mut plant = PhysicsPlant::new(PhysicsParams { gyro, ..Default::default() }).unwrap();
    for k in 0..30 {
        plant.step(0.1, profile(k as f64 * 0.1, 6.0));
    }
    let bytes = plant.save();
    let mut restored = PhysicsPlant::load(&bytes).unwrap();
    for k in 30..60 {
        let s = profile(k as f64 * 0.1, 6.0);
        plant.step(0.1, s);
        restored.step(0.1, s);
        assert_eq!(plant.truth(), restored.truth(), "diverged at step {k}");
    }
    assert_ne!(plant.truth().gyro, 0, "the gyro read the turns");
    println!("state: {} bytes", bytes.len());
    assert!(PhysicsPlant::load(&bytes[..bytes.len() / 2]).is_err());
    assert!(PhysicsPlant::load(&[7u8; 64]).is_err());
}

#[test]
fn invalid_parameters_are_refused_by_name() {
    let mut p = PhysicsParams::default();
    p.wheel_radius_left = -1.0;
    assert_eq!(PhysicsPlant::new(p).err().unwrap().name, "wheel_radius_left");
    let mut p = PhysicsParams::default();
    p.physics_step = f64::NAN;
    assert_eq!(PhysicsPlant::new(p).err().unwrap().name, "physics_step");
    for substeps in [0, 65] {
        let p = PhysicsParams { peak_substeps: substeps, ..PhysicsParams::default() };
        assert_eq!(PhysicsPlant::new(p).err().unwrap().name, "peak_substeps");
    }
    let mut p = PhysicsParams::default();
    p.body.payload_mass = 50.0;
    p.body.payload_x = 1.0;
    assert_eq!(PhysicsPlant::new(p).err().unwrap().name, "body");
    // A sliding coefficient above the adhesion one (the default 0.6 against 0.12) names both fields.
    let mut p = PhysicsParams::default();
    p.tire.mu_adhesion = 0.12;
    let e = PhysicsPlant::new(p).err().unwrap();
    assert_eq!(e.name, "tire.mu_slide");
    assert!(e.reason.contains("tire.mu_adhesion"), "{}", e.reason);
    let mut p = PhysicsParams::default();
    p.tire.mu_slide = 0.8;
    assert!(PhysicsPlant::new(p).is_ok(), "equal coefficients are a flat law, allowed");
}

#[test]
fn halving_the_physics_step_changes_a_turn_by_less_than_0_05_mm() {
    let run = |dt: f64| {
        let mut p = PhysicsParams::default();
        p.physics_step = dt;
        let mut plant = PhysicsPlant::new(p).unwrap();
        for _ in 0..100 {
            plant.step(0.1, WheelSpeeds { right: 1.0, left: 0.6 });
        }
        *plant.truth()
    };
    let (a, b, c) = (run(1e-3), run(0.5e-3), run(0.25e-3));
    let (d1, d2) = (a.pose.distance(&b.pose), b.pose.distance(&c.pose));
    println!(
        "10 s turn: 1 ms vs 0.5 ms {:.4} mm, 0.5 vs 0.25 ms {:.4} mm; castor {:.4} {:.4} {:.4}",
        d1 * 1e3,
        d2 * 1e3,
        a.castor_angle,
        b.castor_angle,
        c.castor_angle
    );
    assert!(d1 < 5e-5, "{d1} m");
    assert!((a.pose.theta - b.pose.theta).abs() < 2e-4);
    // First order: the difference halves with the step.
    assert!(d2 < 0.7 * d1, "{d2} vs {d1}");
    // The wheels, as the chassis, lead the continuous motion by half a step of speed while they move: 0.25 ms of
    // a 1 rad/s wheel is an eighth of a count, which may cross one.
    for (x, y) in [(a.encoders.right, b.encoders.right), (a.encoders.left, b.encoders.left)] {
        assert!((x - y).abs() <= 1, "{:?} vs {:?}", a.encoders, b.encoders);
    }
}

#[test]
fn the_encoders_count_the_chassis_s_motion_through_a_change_of_speed_at_any_step() {
    // Straight for 2 s, then a turn of wheel speeds 1.3 and 0.7 times the paper's; 0.1 s into the turn. When the
    // wheel angle was integrated by the trapezoid and the chassis by rapier's semi-implicit Euler, the encoders
    // lagged by half a step of the turn-rate change: 0.062 mrad at 1 ms, 0.015 at 0.25 ms, against 1/64 ms.
    let missed = |dt: f64| {
        let p = PhysicsParams { physics_step: dt, ..PhysicsParams::default() };
        let mut plant = PhysicsPlant::new(p).unwrap();
        let w = 0.05 / 0.051;
        for k in 0..21 {
            let (right, left) = if k < 20 { (w, w) } else { (1.3 * w, 0.7 * w) };
            plant.step(0.1, WheelSpeeds { right, left });
        }
        plant.missed_heading()
    };
    let reference = missed(1e-3 / 16.0);
    for dt in [1e-3, 2.5e-4] {
        let error = missed(dt) - reference;
        assert!(error.abs() < 5e-6, "{dt} s: {error} rad against the 1/16 ms step");
    }
}

#[test]
fn a_hard_stop_skids_the_same_at_any_physics_step() {
    // 40 kg at 0.2 m/s on mu 0.5 / 0.375, told to stop at once: the drives brake at the supply's limit, the
    // wheels slip into the slide and the chassis skids on, 5.66 mm further than the wheels roll (start and stop).
    // With the law linearised once about the step's start slip, its stiffness held at half the secant past the
    // peak kept the wheels near the peak too long, and the skid was 0.65 mm short at 1 ms against 1/16 ms, 0.15
    // at 0.25 ms; solved to convergence (Newton), 0.008 and 0.001 mm (`plant/examples/stop_study.rs`); with the
    // sub-steps near the law's peak (0.6.0), 0.020 and 0.002 mm; sub-stepped where the grip breaks or is about to
    // (0.7.0, and where it has just come back, 0.8.0), 0.018 and 0.016 mm against 1/64 ms.
    let skid = |dt: f64| {
        let mut p = PhysicsParams { physics_step: dt, ..PhysicsParams::default() };
        p.body.payload_mass = 40.0;
        (p.tire.mu_adhesion, p.tire.mu_slide) = (0.5, 0.375);
        let w = 0.2 / p.wheel_radius_right;
        let mut plant = PhysicsPlant::new(p).unwrap();
        for k in 0..23 {
            let speed = if k < 20 { w } else { 0.0 };
            plant.step(0.1, WheelSpeeds { right: speed, left: speed });
        }
        plant.missed_travel()
    };
    let reference = skid(1e-3 / 16.0);
    assert!(reference > 5e-3, "the chassis skids {reference} m past the wheels");
    for dt in [1e-3, 2.5e-4] {
        let error = skid(dt) - reference;
        assert!(error.abs() < 5e-5, "{dt} s: {error} m against the 1/16 ms step");
    }
}

#[test]
fn backlash_makes_the_encoders_count_a_reversal_the_wheels_never_made() {
    let beta = 2f64.to_radians();
    // Odometry minus truth along x, while moving forward (after 2 s) and then backward (after 2 s more).
    let run = |backlash: f64| {
        let mut p = grippy();
        p.drive.backlash = backlash;
        let mut plant = PhysicsPlant::new(p).unwrap();
        let error = |plant: &PhysicsPlant| {
            let c = plant.encoder_counts();
            0.5 * (c.left + c.right) as f64 / 3200.0 * 2.0 * PI * 0.051 - plant.pose().x
        };
        for _ in 0..20 {
            plant.step(0.1, WheelSpeeds { right: 2.0, left: 2.0 });
        }
        let forward = error(&plant);
        for _ in 0..20 {
            plant.step(0.1, WheelSpeeds { right: -2.0, left: -2.0 });
        }
        (forward, error(&plant))
    };
    let (f0, b0) = run(0.0);
    let (f1, b1) = run(beta);
    // The reversal moves the gap from +beta/2 to -beta/2: the motor, and its encoder, turn beta more than the
    // wheel, which odometry takes for r beta of travel; the impact of the teeth adds a slip transient.
    let expected = -0.051 * beta;
    println!(
        "reversal: rigid {:.4} mm, backlash 2 deg {:.4} mm (-r beta = {:.4} mm)",
        (b0 - f0) * 1e3,
        (b1 - f1) * 1e3,
        expected * 1e3
    );
    assert!((b0 - f0).abs() < 0.2e-3, "rigid: {}", b0 - f0);
    assert!(((b1 - f1) - (b0 - f0) - expected).abs() < 0.25 * expected.abs(), "{} vs {expected}", b1 - f1);
}

#[test]
fn load_transfers_to_the_wheels_when_accelerating_and_to_the_outer_wheel_in_a_turn() {
    let mut p = PhysicsParams::default();
    p.body.com_height = 0.15;
    let mass = p.body.mass;
    let mut plant = PhysicsPlant::new(p.clone()).unwrap();
    let rest = plant.normal_loads();
    // Full forward acceleration: the castor unloads by m a h / l.
    plant.step(0.02, WheelSpeeds { right: 10.0, left: 10.0 });
    let accelerating = plant.normal_loads();
    let a = plant.truth().forward_speed / 0.02;
    println!("rest {rest:?}; accelerating at about {a:.2} m/s^2: {accelerating:?}");
    assert!(accelerating.castor < rest.castor - 0.5 * mass * a * 0.15 / 0.25, "{accelerating:?}");
    assert!(accelerating.right > rest.right && accelerating.left > rest.left);
    let total = |l: agv_plant::physics::NormalLoads| l.right + l.left + l.castor;
    assert!((total(accelerating) - total(rest)).abs() < 1e-9, "the weight is the same");
    // A steady left turn: the right (outer) wheel carries more.
    let mut plant = PhysicsPlant::new(p).unwrap();
    for _ in 0..30 {
        plant.step(0.1, WheelSpeeds { right: 12.0, left: 6.0 });
    }
    let turning = plant.normal_loads();
    println!("turning left at {:.3} m/s: {turning:?}", plant.truth().forward_speed);
    assert!(turning.right > turning.left + 1.0, "{turning:?}");
}

#[test]
fn the_gyro_reads_the_true_yaw_and_its_seed_alone_changes_its_noise() {
    let run = |seed: u64, grade: GyroGrade| {
        let gyro = GyroParams { grade, seed, ..Default::default() };
        let mut plant = PhysicsPlant::new(PhysicsParams { gyro, ..Default::default() }).unwrap();
        for k in 0..50 {
            plant.step(0.1, profile(k as f64 * 0.1, 6.0));
        }
        let m = plant.gyro().model();
        let angle = f64::from(plant.truth().gyro).to_radians() / (m.lsb_per_dps * m.output_rate);
        (angle, plant.truth().pose)
    };
    let (ideal, pose) = run(0, GyroGrade::Ideal);
    // The ideal gyro integrates the chassis' true yaw to its quantisation.
    assert!((ideal - pose.theta).abs() < 1e-4, "{ideal} vs {}", pose.theta);
    let (a, pose_a) = run(1, GyroGrade::Adis16448);
    let (b, pose_b) = run(2, GyroGrade::Adis16448);
    assert_eq!(pose_a, pose_b, "the gyro does not touch the physics");
    assert_ne!(a, b);
    // 5 s of an ADIS16448-class part: 0.2 deg/s of turn-on bias (1 deg) dominates its error.
    assert!(((a - pose.theta).to_degrees() - 1.0).abs() < 0.2, "{}", (a - pose.theta).to_degrees());
}

/// The heading the encoders miss over a start, two turns and a stop (open loop, no controller to chaos): the
/// true heading less the one the wheel angles give (rad).
fn missed_heading(physics_step: f64) -> f64 {
    let p = PhysicsParams { physics_step, ..PhysicsParams::default() };
    let mut plant = PhysicsPlant::new(p.clone()).unwrap();
    let w = 0.05 / p.wheel_radius_right;
    for (seconds, right, left) in [(2.0, w, w), (5.0, 1.3 * w, 0.7 * w), (3.0, 0.6 * w, 1.4 * w), (2.0, 0.0, 0.0)] {
        for _ in 0..(seconds * 10.0) as usize {
            plant.step(0.1, WheelSpeeds { right, left });
        }
    }
    plant.missed_heading()
}

#[test]
fn the_default_physics_step_has_converged_on_the_heading_the_encoders_miss() {
    // The drift that the no-slip assumption hides is mostly heading: lateral and differential slip in the
    // turns and in the hard speed steps between them. At 1 ms it must be within 4 % of a 16x finer step's (2.1 mrad
    // here; 3.5 % measured, and halving with each halving of the step). With the secant tyre stiffness it was
    // 2.5 % but not convergent: 1/2 and 1/4 ms erred more than 1 ms, the error set by how the secant lagged the
    // force in the steps rather than by the step.
    let (default, half, fine) = (missed_heading(1e-3), missed_heading(0.5e-3), missed_heading(1e-3 / 16.0));
    assert!(fine.abs() > 1e-3, "the turns slip: {fine} rad");
    assert!(((default - fine) / fine).abs() < 0.04, "1 ms {default} rad against 1/16 ms {fine} rad");
    assert!((half - fine).abs() < 0.85 * (default - fine).abs(), "1/2 ms {half} closer to 1/16 ms than 1 ms");
}

#[test]
fn a_steady_turn_slips_the_same_at_any_physics_step() {
    // In a steady turn the slip is set by the forces the turn needs, not by the step. The solve must predict each
    // contact's slip at the end of the step in the turned body frame: without that, the inner wheel's steady slip
    // was 1.1 % larger at 1 ms than at 1/16 ms.
    let slip = |physics_step: f64| {
        let p = PhysicsParams { physics_step, ..PhysicsParams::default() };
        let mut plant = PhysicsPlant::new(p.clone()).unwrap();
        let w = 0.05 / p.wheel_radius_right;
        for _ in 0..40 {
            plant.step(0.1, WheelSpeeds { right: 1.3 * w, left: 0.7 * w });
        }
        let t = plant.truth().wheels;
        (t.right.slip_velocity, t.left.slip_velocity)
    };
    let (default, fine) = (slip(1e-3), slip(1e-3 / 16.0));
    assert!(default.1.abs() > 5e-5, "the inner wheel slips: {default:?}");
    for (a, b) in [(default.0, fine.0), (default.1, fine.1)] {
        assert!((a - b).abs() < 2e-3 * b.abs(), "1 ms {a} m/s against 1/16 ms {b} m/s");
    }
}

#[test]
fn the_brush_tyre_holds_a_pull_at_standstill_where_the_regularised_law_creeps() {
    use agv_plant::physics::params::TireModel;
    // Braked wheels, 30 N forward on the chassis: below the wheels' grip (2 x 0.8 x 67 N), so a real tyre holds.
    let moved = |model: TireModel| {
        let mut p = PhysicsParams::default();
        p.tire.model = model;
        let mut plant = PhysicsPlant::new(p).unwrap();
        plant.set_brake(true);
        plant.set_test_force(30.0, 0.0);
        let mut at = Vec::new();
        for _ in 0..2 {
            for _ in 0..50 {
                plant.step(0.1, WheelSpeeds { right: 0.0, left: 0.0 });
            }
            at.push(plant.truth().pose.x);
        }
        (at[0], at[1])
    };
    let (regularised_5s, regularised_10s) = moved(TireModel::Regularised);
    let (brush_5s, brush_10s) = moved(TireModel::Brush);
    // The slip-velocity law has no force without slip: it creeps at F / k, about 1.4 mm/s.
    assert!(regularised_10s - regularised_5s > 3e-3, "{regularised_5s} -> {regularised_10s}");
    // The brush deflects its tread (about F L / C = 0.13 mm a wheel) and stays.
    assert!(brush_5s > 0.0 && brush_5s < 5e-4, "{brush_5s}");
    assert!((brush_10s - brush_5s).abs() < 1e-6, "creeps: {brush_5s} -> {brush_10s}");
}

/// The default matrix's oscillating cell driven open loop as the saturated controller drives it: 40 kg payload,
/// mu 0.3 / 0.225, the turn-rate command at +-w_max alternating every 0.1 s sample at 0.2 m/s, for `seconds`.
/// Returns the heading the encoders miss (rad), the final position (m) and how many samples spun a drive wheel
/// past a slip ratio of 0.3.
fn limit_cycle(physics_step: f64, seconds: f64) -> (f64, (f64, f64), usize) {
    let mut p = PhysicsParams { physics_step, ..PhysicsParams::default() };
    (p.body.payload_mass, p.tire.mu_adhesion, p.tire.mu_slide) = (40.0, 0.3, 0.225);
    let mut plant = PhysicsPlant::new(p.clone()).unwrap();
    let (v, w) = (0.2, 0.785);
    let mut spinning = 0;
    for k in 0..(seconds * 10.0).round() as usize {
        let turn = if k % 2 == 0 { w } else { -w };
        let right = (v + turn * p.half_track) / p.wheel_radius_right;
        let left = (v - turn * p.half_track) / p.wheel_radius_left;
        let mut peak: f64 = 0.0;
        for _ in 0..100 {
            plant.step(1e-3, WheelSpeeds { right, left });
            let wheels = plant.truth().wheels;
            peak = peak.max(wheels.right.slip_ratio.abs()).max(wheels.left.slip_ratio.abs());
        }
        spinning += usize::from(peak > 0.3);
    }
    let pose = plant.truth().pose;
    (plant.missed_heading(), (pose.x, pose.y), spinning)
}

#[test]
fn a_wheel_breaking_grip_spins_the_same_at_the_default_step() {
    // Past the regularised law's peak its force falls, so a breaking wheel's slip is unstable, on a time scale of
    // the step; when it starts to run away decides how far the wheel spins. Every reversal of the turn spins a
    // wheel here. In one 1 ms step near the peak the missed heading erred 13 mrad of 46 over 10 s (28 %), the
    // position 17 mm, and the error did not fall steadily with the step; sub-stepped there
    // (`peak_substeps`), 2.1 mrad and 2.9 mm with 0.6.0's rule, 2.4 and 3.0 with 0.7.0's (where the grip breaks
    // or is about to), 2.4 and 3.0 with 0.8.0's (or has just come back), falling in order with the step (0.5 mrad
    // and 0.5 mm at 0.5 ms).
    let (default, fine) = (limit_cycle(1e-3, 10.0), limit_cycle(1e-3 / 16.0, 10.0));
    assert!(fine.2 >= 95, "a wheel spins at the reversals: {} of 100 samples", fine.2);
    assert!(fine.0 < -0.03, "the spins miss heading: {} rad", fine.0);
    let heading_error = ((default.0 - fine.0) / fine.0).abs();
    assert!(heading_error < 0.06, "1 ms missed {} rad against 1/16 ms {} rad", default.0, fine.0);
    let position_error = (default.1 .0 - fine.1 .0).hypot(default.1 .1 - fine.1 .1);
    assert!(position_error < 4e-3, "1 ms ends {position_error} m from 1/16 ms");
}
