//! The boundary search on a known threshold and on a non-monotone law, and a run that blows up.

use agv_matrix::boundary::{self, Bracket};
use agv_matrix::ledger::{Record, Status};
use agv_matrix::{plan, NativeEngine, Spec};
use agv_sim::Metrics;

fn template_metrics() -> Metrics {
    let run = agv_sim::run(&agv_sim::Scenario { stop_time: Some(0.5), ..agv_sim::Scenario::paper() }).unwrap();
    Metrics::of(&run)
}

#[test]
fn bisection_finds_a_known_threshold_and_reports_non_monotone_brackets() {
    // On the ideal plant the last sample is at floor(stop / Ts) Ts: simulated_time <= 3 passes for stop < 3.1.
    let text = "[base]\nplant = \"ideal\"\n[criteria]\nsimulated_time = 3.0\nfinal_goal_distance = \
        inf\nfinal_heading_error = inf\nmax_lateral_error = inf\nfinal_position_drift = inf\n[boundary]\naxis = \
        \"stop_time\"\nlo = 1.0\nhi = 6.0\ntolerance = 0.01";
    let spec = Spec::from_toml(text).unwrap();
    let cases = plan(&spec).unwrap();
    let evaluate = |case: &agv_matrix::case::Case| Ok(agv_matrix::runner::execute(case, &NativeEngine, None).0);
    let found = boundary::search(&spec, &cases, &evaluate).unwrap();
    match found[0].bracket {
        Bracket::Found { passing, failing } => {
            assert!(passing < 3.1 && failing >= 3.1 - 1e-9 && failing - passing <= 0.01, "{passing} .. {failing}");
        }
        ref other => panic!("{other:?}"),
    }
    // A synthetic case law: passes below 0.3 and between 0.8 and 0.95; the grid's 0.9 contradicts the bracket.
    let text = "[axes]\n\"controller.k1\" = { values = [0.1, 0.55, 0.9] }\n[criteria]\nsimulated_time = \
        1.0\n[boundary]\naxis = \"controller.k1\"\nlo = 0.05\nhi = 1.0\ntolerance = 0.01";
    let spec = Spec::from_toml(text).unwrap();
    let cases = plan(&spec).unwrap();
    let template = template_metrics();
    let evaluate = |case: &agv_matrix::case::Case| {
        let k1 = case.scenario.controller.k1;
        let pass = k1 < 0.3 || (0.8..0.95).contains(&k1);
        let metrics = Metrics {
            simulated_time: if pass { 0.0 } else { 2.0 },
            final_goal_distance: 0.0,
            final_heading_error: 0.0,
            max_lateral_error: 0.0,
            final_position_drift: 0.0,
            ..template.clone()
        };
        Ok(Record::new(case.hash.clone(), case.id.clone(), Status::Ok, String::new(), Some(metrics), 0.0))
    };
    let found = boundary::search(&spec, &cases, &evaluate).unwrap();
    assert!(
        matches!(
            found[0].bracket,
            Bracket::Found { passing, failing } if (0.28..0.3).contains(&passing) && failing >= 0.3
        ),
        "{:?}",
        found[0].bracket
    );
    assert_eq!(found[0].non_monotone, vec![(0.9, true)]);
}

#[test]
fn a_run_that_blows_up_is_diverged_not_a_crash() {
    let text = "[base]\nplant = \"ideal\"\ninitial_pose = { x = -0.01 }\n[base.controller]\nv_max = 100.0\nw_max = \
        1000.0\n[axes]\n\"controller.k1\" = { values = [9.0, 1000.0] }";
    let spec = Spec::from_toml(text).unwrap();
    let cases = plan(&spec).unwrap();
    let (calm, wild) = (
        agv_matrix::runner::execute(&cases[0], &NativeEngine, None).0,
        agv_matrix::runner::execute(&cases[1], &NativeEngine, None).0,
    );
    assert_eq!(calm.status, Status::Ok);
    assert_eq!(wild.status, Status::Diverged, "{wild:?}");
    assert!(wild.message.contains("ran away") || wild.message.contains("non-finite"), "{}", wild.message);
}
