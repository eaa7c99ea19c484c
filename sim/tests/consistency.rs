//! The EKF's consistency statistics in trajectory.csv and the summary: the gyro innovation with its variance and
//! NIS, and the pose NEES against the ground truth, only for the EKF.

use agv_controller::estimator::Estimator;
use agv_sim::{log, run, PlantKind, Scenario, Summary};

fn ekf_run() -> agv_sim::Run {
    let mut s = Scenario { plant: PlantKind::Physics, stop_time: Some(20.0), ..Default::default() };
    s.controller.estimator = Estimator::Ekf;
    run(&s).unwrap()
}

/// e^T P^-1 e by the adjugate, written apart from the code under test.
fn nees_by_adjugate(e: [f64; 3], p: [[f64; 3]; 3]) -> f64 {
    let cof = |i: usize, j: usize| {
        let (r, c) = ([(i + 1) % 3, (i + 2) % 3], [(j + 1) % 3, (j + 2) % 3]);
        p[r[0]][c[0]] * p[r[1]][c[1]] - p[r[0]][c[1]] * p[r[1]][c[0]]
    };
    let det: f64 = (0..3).map(|j| p[0][j] * cof(0, j)).sum();
    (0..3).map(|i| (0..3).map(|j| e[i] * cof(j, i) / det * e[j]).sum::<f64>()).sum()
}

#[test]
fn ekf_rows_carry_the_innovation_its_nis_and_the_pose_nees() {
    let run = ekf_run();
    let text = log::csv(&run);
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let column = |name: &str| header.iter().position(|c| *c == name).unwrap_or_else(|| panic!("no {name}"));
    let (nis, nees, innovation, variance) =
        (column("nis"), column("nees"), column("innovation"), column("innovation_variance"));
    let rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
    let mut checked = 0;
    for (row, logged) in run.rows.iter().zip(&rows) {
        if row.control.innovation.variance == 0.0 {
            assert_eq!(logged[nis], 0.0, "before the path");
            continue;
        }
        let i = logged[innovation];
        assert_eq!(logged[nis].to_bits(), (i * i / logged[variance]).to_bits());
        let (t, est, p) = (&row.truth, &row.control.estimate, &row.control.filter.covariance);
        let e = [t.x - est.x, t.y - est.y, t.theta - est.theta];
        let block = [[p[0][0], p[0][1], p[0][2]], [p[1][0], p[1][1], p[1][2]], [p[2][0], p[2][1], p[2][2]]];
        if logged[nees].is_finite() {
            let expected = nees_by_adjugate(e, block);
            assert!((logged[nees] - expected).abs() <= 1e-6 * expected.abs().max(1e-9), "{} {expected}", logged[nees]);
            checked += 1;
        }
    }
    assert!(checked > 100, "only {checked} rows with a NEES");
    let consistency = Summary::of(&run).ekf_consistency.expect("an EKF run has its consistency");
    assert!(consistency.mean_nees > 0.0 && consistency.mean_nis > 0.0, "{consistency:?}");
}

#[test]
fn other_estimators_have_no_ekf_columns() {
    let s = Scenario { stop_time: Some(3.0), ..Scenario::paper() };
    let run = run(&s).unwrap();
    assert!(!log::csv(&run).lines().next().unwrap().contains("nees"));
    assert!(Summary::of(&run).ekf_consistency.is_none());
}
