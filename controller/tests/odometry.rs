//! Odometry update rules: exactness of the arc rule, the leading error of Euler's (eq. 13), encoder wrap-around.

use agv_controller::odometry::Odometry;
use agv_core::counts::EncoderCounts;
use agv_core::dead_reckoning::advance;
use agv_core::dead_reckoning::OdometryMethod;
use agv_core::kinematics::DriveGeometry;
use agv_core::Pose;

#[test]
fn exact_arc_reproduces_constant_curvature_arcs() {
    for radius in [0.05, 0.3, 2.0, 1e4] {
        let dtheta = 0.05;
        let mut pose = Pose::new(0.0, 0.0, 0.0);
        for k in 1..=100 {
            pose = advance(pose, radius * dtheta, dtheta, OdometryMethod::ExactArc);
            let theta = k as f64 * dtheta;
            let (x, y) = (radius * theta.sin(), radius * (1.0 - theta.cos()));
            let scale = radius.max(1.0);
            assert!(
                (pose.x - x).abs() < 1e-12 * scale && (pose.y - y).abs() < 1e-12 * scale,
                "R = {radius}, k = {k}: ({}, {}) vs ({x}, {y})",
                pose.x,
                pose.y
            );
            assert!((pose.theta - theta).abs() < 1e-12);
        }
    }
    // A straight line is the limit dtheta -> 0.
    let p = advance(Pose::new(1.0, 2.0, 0.3), 0.5, 0.0, OdometryMethod::ExactArc);
    assert!((p.x - (1.0 + 0.5 * 0.3f64.cos())).abs() < 1e-15 && (p.y - (2.0 + 0.5 * 0.3f64.sin())).abs() < 1e-15);
}

#[test]
fn euler_error_is_ds_dtheta_over_two_and_midpoint_ds_dtheta2_over_24() {
    for (ds, dtheta) in [(0.005, 0.002), (0.01, 0.01), (0.002, -0.004)] {
        let start = Pose::new(0.3, -0.2, 0.7);
        let exact = advance(start, ds, dtheta, OdometryMethod::ExactArc);
        let euler = advance(start, ds, dtheta, OdometryMethod::Euler);
        let midpoint = advance(start, ds, dtheta, OdometryMethod::Midpoint);
        let euler_error = exact.distance(&euler);
        let predicted = ds * dtheta.abs() / 2.0;
        assert!(
            (euler_error / predicted - 1.0).abs() < 2.0 * dtheta.abs(),
            "Euler error {euler_error} vs ds dtheta / 2 = {predicted}"
        );
        let midpoint_error = exact.distance(&midpoint);
        let predicted = ds * dtheta * dtheta / 24.0;
        assert!((midpoint_error / predicted - 1.0).abs() < 0.01, "midpoint error {midpoint_error} vs {predicted}");
    }
}

#[test]
fn encoder_wrap_around_does_not_disturb_the_estimate() {
    let geometry = DriveGeometry::symmetric(0.051, 0.12);
    let mut plain = Odometry::new(Pose::default());
    let mut wrapped = Odometry::new(Pose::default());
    let offset = i32::MAX - 1000;
    for k in 0..400i32 {
        let counts = EncoderCounts { left: 17 * k, right: 23 * k };
        let shifted =
            EncoderCounts { left: counts.left.wrapping_add(offset), right: counts.right.wrapping_add(offset) };
        plain.update(counts, 3200, &geometry, OdometryMethod::Euler);
        wrapped.update(shifted, 3200, &geometry, OdometryMethod::Euler);
    }
    // The shifted counters passed i32::MAX and wrapped to negative numbers; the estimates agree to the bit.
    assert!((23 * 399i32).wrapping_add(offset) < 0);
    assert_eq!(plain.pose, wrapped.pose);
    assert!(plain.pose.x > 0.1);
}
