//! The control law on the continuous-time loop (dV/dt <= 0) and in the sampled loop (convergence).

use agv_controller::tracking::TrackingError;
use agv_controller::{law::control, law::lyapunov_rate};
use agv_controller::{ControllerParams, SampledController};
use agv_core::Pose;

/// Robot velocity of the unicycle (eq. 3) under the continuous, unlimited law of eq. 10.
fn closed_loop_rate(
    params: &ControllerParams,
    traj: &agv_controller::trajectory::Trajectory,
    t: f64,
    q: &Pose,
) -> [f64; 3] {
    let r = traj.at(t);
    let e = TrackingError::between(q, &r.pose);
    let (v, w) = control(&params.gains(), &e, r.speed, r.turn_rate);
    [v * q.theta.cos(), v * q.theta.sin(), w]
}

#[test]
fn lyapunov_function_never_rises_in_continuous_time() {
    let params = ControllerParams::default();
    let traj = params.trajectory().unwrap();
    let gains = params.gains();
    let offsets = [(0.01, 0.0, 0.0), (0.0, 0.005, 0.0), (0.0, 0.0, 0.3), (-0.01, 0.003, -0.2), (0.02, -0.004, 0.5)];
    let dt = 1e-3;
    for (dx, dy, dtheta) in offsets {
        let mut q = Pose::new(dx, dy, dtheta);
        let mut t = 0.0;
        let v0 = TrackingError::between(&q, &traj.at(0.0).pose).lyapunov(gains.k2);
        let mut previous = v0;
        // 30 s: the reference is still moving (duration ~44 s), which e2 -> 0 needs.
        for _ in 0..30_000 {
            // dV/dt from eq. 7 and 9 at this instant: never positive.
            let r = traj.at(t);
            let e = TrackingError::between(&q, &r.pose);
            let (v, w) = control(&gains, &e, r.speed, r.turn_rate);
            let rate = lyapunov_rate(&gains, &e, v, w, r.speed, r.turn_rate);
            assert!(rate <= 1e-15, "dV/dt = {rate} > 0 at t = {t} from offset {dx},{dy},{dtheta}");
            // RK4 step of the robot pose.
            let add = |q: &Pose, k: &[f64; 3], h: f64| Pose::new(q.x + h * k[0], q.y + h * k[1], q.theta + h * k[2]);
            let k1 = closed_loop_rate(&params, &traj, t, &q);
            let k2 = closed_loop_rate(&params, &traj, t + dt / 2.0, &add(&q, &k1, dt / 2.0));
            let k3 = closed_loop_rate(&params, &traj, t + dt / 2.0, &add(&q, &k2, dt / 2.0));
            let k4 = closed_loop_rate(&params, &traj, t + dt, &add(&q, &k3, dt));
            for i in 0..3 {
                let d = dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
                match i {
                    0 => q.x += d,
                    1 => q.y += d,
                    _ => q.theta += d,
                }
            }
            t += dt;
            let value = TrackingError::between(&q, &traj.at(t).pose).lyapunov(gains.k2);
            assert!(value <= previous * (1.0 + 1e-9) + 1e-18, "V rose from {previous} to {value} at t = {t}");
            previous = value;
        }
        assert!(previous < 1e-4 * v0, "V fell only from {v0} to {previous} from offset {dx},{dy},{dtheta}");
    }
}

#[test]
fn sampled_loop_converges_from_unsaturated_offsets() {
    for (dx, dy, dtheta) in [(0.005, 0.0, 0.0), (0.0, 0.0015, 0.0), (0.0, 0.0, 0.1), (-0.004, -0.001, 0.05)] {
        let start = Pose::new(dx, dy, dtheta);
        let params = ControllerParams { initial_estimate: start, ..Default::default() };
        let mut controller = SampledController::new(params.clone()).unwrap();
        // A robot that moves exactly as commanded, with the pose itself fed back (no encoder effects here).
        let mut pose = start;
        let odometry_free = |c: &mut SampledController, pose: &Pose| {
            let mut state = c.state().clone();
            state.odometry.pose = *pose;
            c.set_state(state);
        };
        let ts = params.sample_time;
        let first = TrackingError::between(&start, &controller.trajectory().at(0.0).pose);
        let mut last_window = [0.0f64; 3];
        let samples = (controller.trajectory().duration() / ts) as usize;
        for k in 0..samples {
            odometry_free(&mut controller, &pose);
            let counts = agv_core::counts::EncoderCounts::default();
            let out = controller.sample(counts);
            assert!(!out.limits.any(), "a limit was active at t = {} from offset {dx},{dy},{dtheta}", out.time);
            pose = agv_core::dead_reckoning::advance(
                pose,
                out.speed * ts,
                out.turn_rate * ts,
                agv_core::dead_reckoning::OdometryMethod::ExactArc,
            );
            if k as f64 * ts > controller.trajectory().duration() - 10.0 {
                let e = out.error;
                last_window = [
                    last_window[0].max(e.tangential.abs()),
                    last_window[1].max(e.lateral.abs()),
                    last_window[2].max(e.heading.abs()),
                ];
            }
        }
        let initial = [first.tangential.abs(), first.lateral.abs(), first.heading.abs()];
        // Converged: in the last 10 s of the trajectory, each error is a small fraction of its start value, or at
        // the level that sampling the paper's path leaves from a perfect start (e1 < 0.1 mm, e2 < 0.1 mm, e3 < 10
        // mrad).
        let floor = [1e-4, 1e-4, 1e-2];
        for i in 0..3 {
            assert!(
                last_window[i] <= (0.1 * initial[i]).max(floor[i]),
                "e{} still {} (start {}) from offset {dx},{dy},{dtheta}",
                i + 1,
                last_window[i],
                initial[i]
            );
        }
    }
}
