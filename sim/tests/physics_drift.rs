//! The point of the project: on the paper's path the odometry drift of the physics plant stays at encoder-
//! quantum level at high friction, and grows, measurably, with lower friction, higher speed, a payload offset
//! and a wheel-radius mismatch.

use agv_core::dead_reckoning::OdometryMethod;
use agv_sim::{run, Scenario, Summary};

fn scenario(edit: impl FnOnce(&mut Scenario)) -> Scenario {
    let mut s = Scenario::default();
    // Exact-arc odometry: what remains is the plant's doing, not Euler's rule.
    s.controller.odometry_method = OdometryMethod::ExactArc;
    s.physics_plant.tire.mu_adhesion = 5.0;
    s.physics_plant.tire.mu_slide = 4.0;
    edit(&mut s);
    s
}

fn drift(s: &Scenario) -> (f64, f64) {
    let summary = Summary::of(&run(s).unwrap());
    (summary.final_position_drift, summary.final_heading_drift)
}

/// In the closed loop the encoder counts switch at slightly other instants with another step, and k2 = 4000
/// amplifies that: the final pose moves by about a millimetre (the open-loop plant test bounds the numerical
/// error itself at 0.05 mm).
#[test]
fn halving_the_physics_step_moves_the_closed_loop_end_by_less_than_2_mm() {
    let coarse = run(&Scenario::default()).unwrap();
    let mut fine_scenario = Scenario::default();
    fine_scenario.physics_plant.physics_step = 0.5e-3;
    let fine = run(&fine_scenario).unwrap();
    let (a, b) = (coarse.rows.last().unwrap().truth, fine.rows.last().unwrap().truth);
    let (ea, eb) = (coarse.rows.last().unwrap().control.estimate, fine.rows.last().unwrap().control.estimate);
    println!(
        "1 ms vs 0.5 ms: final pose {:.4} mm, {:.4} mrad apart; estimates {:.4} mm",
        a.distance(&b) * 1e3,
        (a.theta - b.theta) * 1e3,
        ea.distance(&eb) * 1e3
    );
    assert!(a.distance(&b) < 2e-3, "{} m", a.distance(&b));
    // One draw of a loop that amplifies count timing: 1.2 mrad apart on agv 0.4.0's plant, 0.7 on 0.3.0's.
    assert!((a.theta - b.theta).abs() < 2e-3, "{} rad", a.theta - b.theta);
}

#[test]
fn odometry_drift_is_encoder_level_at_high_friction_and_grows_with_each_disturbance() {
    let quantum = 2.0 * std::f64::consts::PI * 0.051 / 3200.0;
    let (base, base_heading) = drift(&scenario(|_| {}));
    println!("high friction: {:.3} mm ({:.1} quanta), {:.3} mrad", base * 1e3, base / quantum, base_heading * 1e3);
    assert!(base < 10.0 * quantum, "drift at high friction {base} m");
    let cases: [(&str, Scenario); 4] = [
        (
            "low friction (mu 0.3)",
            scenario(|s| {
                s.physics_plant.tire.mu_adhesion = 0.3;
                s.physics_plant.tire.mu_slide = 0.25;
            }),
        ),
        ("speed 0.2 m/s", scenario(|s| s.controller.reference_speed = 0.2)),
        (
            "20 kg payload 0.1 m to the left",
            scenario(|s| {
                s.physics_plant.body.payload_mass = 20.0;
                s.physics_plant.body.payload_y = 0.1;
            }),
        ),
        ("right wheel radius +0.5 %", scenario(|s| s.physics_plant.wheel_radius_right = 0.051 * 1.005)),
    ];
    for (name, s) in cases {
        let (d, h) = drift(&s);
        println!("{name}: {:.3} mm, {:.3} mrad", d * 1e3, h * 1e3);
        assert!(
            d > 2.0 * base.max(quantum) || h > 2.0 * base_heading.max(1e-4),
            "{name}: drift {d} m, {h} rad not above the baseline {base} m, {base_heading} rad"
        );
    }
}

#[test]
fn with_a_sample_of_command_delay_declared_a_jacobi_loop_ends_as_well_as_gauss_seidel() {
    use agv_sim::Coupling;
    // Draw k starts k um to the left: the distance to B is a draw of the loop, its median over draws is not.
    let run = |coupling, delay, draw: u32| {
        let mut s = agv_sim::Scenario { coupling, ..Default::default() };
        s.controller.command_delay_samples = delay;
        s.initial_pose = Some(agv_core::Pose::new(0.0, 1e-6 * f64::from(draw), 0.0));
        let summary = agv_sim::Summary::of(&agv_sim::run(&s).unwrap());
        (summary.final_goal_distance, summary.max_abs_e3)
    };
    let median = |coupling, delay| {
        let mut draws: Vec<(f64, f64)> = (0..5).map(|k| run(coupling, delay, k)).collect();
        let mut e3: Vec<f64> = draws.iter().map(|d| d.1).collect();
        draws.sort_by(|a, b| a.0.total_cmp(&b.0));
        e3.sort_by(f64::total_cmp);
        (draws[2].0, e3[2])
    };
    let gauss_seidel = median(Coupling::GaussSeidel, 0);
    let jacobi = median(Coupling::Jacobi, 0);
    let compensated = median(Coupling::Jacobi, 1);
    // One sample of delay uncompensated: the heading loop swings, and ends further from B.
    assert!(jacobi.0 > gauss_seidel.0 && jacobi.1 > 5.0 * gauss_seidel.1, "{jacobi:?} vs {gauss_seidel:?}");
    // Compensated: within 1.2x of the Gauss-Seidel loop in distance to B and max |e3|.
    assert!(
        compensated.0 <= 1.2 * gauss_seidel.0 && compensated.1 <= 1.2 * gauss_seidel.1,
        "{compensated:?} vs {gauss_seidel:?}"
    );
    // And the same whatever the coupling: the command no longer depends on the counts of its own instant.
    assert_eq!(run(Coupling::GaussSeidel, 1, 0), run(Coupling::Jacobi, 1, 0));
}
