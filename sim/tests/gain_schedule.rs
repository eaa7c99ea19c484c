//! The damping gain schedule: a small lateral offset on the ideal plant decays with the damping ratio and natural
//! frequency asked for, as measured from the response, not computed from the formula.
//!
//! The measurement: near the path the sampled loop is linear and of second order in (e2, e3), so the lateral
//! error obeys e2[k+1] = a1 e2[k] + a2 e2[k-1] (Cayley-Hamilton). A least-squares fit of a1, a2 over the logged
//! samples gives the poles z = roots of z^2 - a1 z - a2, and s = ln(z) / Ts gives omega_n = |s| and
//! zeta = -Re(s) / |s|.

use agv_controller::params::GainSchedule;
use agv_controller::spline::SplineEnd;
use agv_core::Pose;
use agv_sim::{run, Scenario};
use nalgebra::Complex;

/// The controller's lateral error (m) at each sample of a run on a straight 3 m path that starts `offset` m to the
/// side, at `speed` (m/s) under the damping schedule (`omega_n` rad/s, `zeta`). The encoders resolve 2^24
/// counts a turn, so that their quantisation does not blur the fit.
fn lateral_response(speed: f64, omega_n: f64, zeta: f64, offset: f64) -> Vec<f64> {
    let mut s = straight_line(speed, offset);
    s.controller.gain_schedule = GainSchedule::Damping;
    s.controller.natural_frequency = omega_n;
    s.controller.damping_ratio = zeta;
    lateral_error(&s)
}

/// The paper's scenario on a straight 3 m path at `speed` (m/s), starting `offset` m to the side, for 8 s.
fn straight_line(speed: f64, offset: f64) -> Scenario {
    let mut s = Scenario::paper();
    s.controller.start = SplineEnd::straight(Pose::new(0.0, 0.0, 0.0));
    s.controller.goal = SplineEnd::straight(Pose::new(3.0, 0.0, 0.0));
    s.controller.reference_speed = speed;
    s.controller.encoder_counts_per_rev = 1 << 24;
    s.ideal_plant.encoder_counts_per_rev = 1 << 24;
    s.initial_pose = Some(Pose::new(0.0, offset, 0.0));
    s.stop_time = Some(8.0);
    s
}

/// The controller's lateral error (m) at each sample of a run of `scenario`.
fn lateral_error(scenario: &Scenario) -> Vec<f64> {
    run(scenario).unwrap().rows.iter().map(|r| r.control.error.lateral).collect()
}

/// (zeta, omega_n rad/s) of the loop whose lateral error is `e2`, sampled every `ts` s, by the AR(2) fit while
/// the response stands above `floor` (m).
fn measured(e2: &[f64], ts: f64, floor: f64) -> (f64, f64) {
    let end = e2.iter().rposition(|e| e.abs() > floor).expect("a response above the floor");
    // Normal equations of e2[k+1] = a1 e2[k] + a2 e2[k-1], k = 1..end.
    let (mut m, mut b) = ([[0.0; 2]; 2], [0.0; 2]);
    for k in 1..end {
        let (x, y) = ([e2[k], e2[k - 1]], e2[k + 1]);
        for i in 0..2 {
            b[i] += x[i] * y;
            for j in 0..2 {
                m[i][j] += x[i] * x[j];
            }
        }
    }
    let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    let a1 = (b[0] * m[1][1] - b[1] * m[0][1]) / det;
    let a2 = (m[0][0] * b[1] - m[1][0] * b[0]) / det;
    let root = (Complex::new(a1 * a1 + 4.0 * a2, 0.0)).sqrt();
    let z = (Complex::new(a1, 0.0) + root) / 2.0;
    let s = z.ln() / ts;
    (-s.re / s.norm(), s.norm())
}

#[test]
fn a_lateral_offset_decays_with_the_damping_asked_for_at_any_speed() {
    // The defaults (omega_n 2 rad/s, zeta 0.8) at the issue's three speeds, and lighter damping.
    let cases = [(0.05, 2.0, 0.8), (0.1, 2.0, 0.8), (0.2, 2.0, 0.8), (0.1, 1.0, 0.2), (0.2, 1.2, 0.3)];
    for (speed, omega_n, zeta) in cases {
        let e2 = lateral_response(speed, omega_n, zeta, 1e-3);
        let (zeta_measured, omega_measured) = measured(&e2, 0.1, 1e-6);
        eprintln!("v_r {speed}: zeta {zeta_measured:.4} for {zeta}, omega_n {omega_measured:.4} for {omega_n}");
        assert!((zeta_measured / zeta - 1.0).abs() < 0.03, "v_r {speed}: zeta {zeta_measured:.4} for {zeta}");
        assert!(
            (omega_measured / omega_n - 1.0).abs() < 0.03,
            "v_r {speed}: omega_n {omega_measured:.4} for {omega_n}"
        );
    }
}

#[test]
fn the_fit_sees_the_continuous_design_miss_in_the_sampled_loop() {
    // The fit can fail: gains from the continuous formulas (k2 = (omega_n / v_r)^2, k3 = 2 zeta omega_n), run as
    // fixed gains, give the sampled loop a damping below 0.8 (0.757 by the discrete model).
    let mut s = straight_line(0.1, 1e-3);
    s.controller.k2 = (2.0f64 / 0.1).powi(2);
    s.controller.k3 = 2.0 * 0.8 * 2.0;
    let e2 = lateral_error(&s);
    let (zeta, omega_n) = measured(&e2, 0.1, 1e-6);
    assert!((zeta - 0.757).abs() < 0.01 && (omega_n - 2.17).abs() < 0.03, "zeta {zeta:.4}, omega_n {omega_n:.4}");
}

#[test]
fn the_fixed_gains_are_underdamped_as_the_issue_says() {
    // The paper's k2 = 4000, k3 = 1 at 0.05 m/s: omega_n = 3.16 rad/s, zeta = 0.158.
    let mut s = Scenario::paper();
    s.controller.gain_schedule = GainSchedule::Fixed;
    let gains = s.controller.gains();
    let omega_n = 0.05 * gains.k2.sqrt();
    assert!((omega_n - 3.162).abs() < 1e-3 && (gains.k3 / (2.0 * omega_n) - 0.158).abs() < 1e-3);
}
