//! Planning a spec: the designs' expansion (full, one at a time, Latin hypercube, Sobol), and the issue's and
//! the default spec's case counts.

use agv_matrix::{boundary, plan, Spec};

#[test]
fn designs_expand_as_specified() {
    let grid = "[axes]\n\"controller.k1\" = { values = [1.0, 2.0] }\n\"controller.k3\" = { range = { start = 0.5, \
        stop = 1.5, num = 3 } }\n[[linked]]\nkeys = [\"controller.wheel_radius\", \
            \"ideal_plant.wheel_radius\"]\nvalues = [[0.05, 0.05], [0.051, 0.052]]";
    let full = plan(&Spec::from_toml(grid).unwrap()).unwrap();
    assert_eq!(full.len(), 12);
    // The last axis varies fastest; linked keys move together.
    assert_eq!(full[1].scenario.controller.wheel_radius, 0.051);
    assert_eq!(full[1].scenario.ideal_plant.wheel_radius, 0.052);
    assert_eq!(full[2].scenario.controller.k3, 1.0);
    assert_eq!(full[11].scenario.controller.k1, 2.0);
    let oat = plan(&Spec::from_toml(&format!("design = \"one_at_a_time\"\n{grid}")).unwrap()).unwrap();
    assert_eq!(oat.len(), 1 + 2 + 3 + 2);
    assert_eq!(oat[0].scenario, agv_sim::Scenario::default());

    let sampled = |design: &str, n: usize, seed: u64| {
        let text = format!(
            "design = \"{design}\"\nsamples = {n}\nseed = {seed}\n[axes]\n\"controller.k1\" = {{ range \
            = {{ start = 0.0, stop = 1.0, num = 2 }} }}\n\"controller.k3\" = {{ range = {{ start = 0.0, stop = 1.0, \
                num = 2 }} }}"
        );
        plan(&Spec::from_toml(&text).unwrap())
            .unwrap()
            .iter()
            .map(|c| (c.scenario.controller.k1, c.scenario.controller.k3))
            .collect::<Vec<_>>()
    };
    let lhs = sampled("latin_hypercube", 50, 7);
    for axis in [0, 1] {
        let mut strata: Vec<usize> =
            lhs.iter().map(|p| ((if axis == 0 { p.0 } else { p.1 }) * 50.0) as usize).collect();
        strata.sort();
        assert_eq!(strata, (0..50).collect::<Vec<_>>(), "each of 50 strata hit once");
    }
    assert_eq!(lhs, sampled("latin_hypercube", 50, 7));
    assert_ne!(lhs, sampled("latin_hypercube", 50, 8));
    let sobol = sampled("sobol", 64, 3);
    for quarter in 0..4 {
        let count = |f: &dyn Fn(&(f64, f64)) -> f64| sobol.iter().filter(|p| (f(p) * 4.0) as usize == quarter).count();
        assert_eq!(count(&|p| p.0), 16, "Sobol balance on k1, quarter {quarter}");
        assert_eq!(count(&|p| p.1), 16, "Sobol balance on k3, quarter {quarter}");
    }
    assert_eq!(sobol, sampled("sobol", 64, 3));
    assert_ne!(sobol, sampled("sobol", 64, 4));
}

#[test]
fn the_issue_spec_and_the_default_spec_plan() {
    let issue = include_str!("specs/boundary_on_linked_floor.toml");
    let spec = Spec::from_toml(issue).unwrap();
    let cases = plan(&spec).unwrap();
    assert_eq!(cases.len(), 24);
    assert_eq!(boundary::cells(spec.boundary.as_ref().unwrap(), &cases).len(), 8);
    assert_eq!(cases[23].scenario.physics_plant.body.payload_y, 0.1);
    let default = Spec::default_spec();
    assert_eq!(plan(&default).unwrap().len(), 6 * 3 * 3 * 2);
}
