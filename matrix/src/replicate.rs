//! Replicates: each cell of a design run `replicates` times, each run one draw of the plant's chaos. A run on the
//! physics plant is sensitive to micrometres (the encoder quantisation that the controller tracks random-walks
//! the heading, and nothing contracts it), so one run's figure is one draw of a distribution; the replicates
//! estimate it. Replicate 0 is the cell as written (its hash is the case's without replicates, so a ledger of
//! single runs is reused); replicate r >= 1 starts the robot, and its odometry's estimate, a uniform offset
//! within +-`replicate_offset` (m, in x and y) from the scenario's start, and gives every noise source its own
//! seed. The same r
//! perturbs every cell alike (common random numbers), so that cells are compared on the same draws.

use agv_sim::Scenario;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The default `replicate_offset` (m): 5 um, far below the encoders' 0.1 mm quantum.
pub const DEFAULT_OFFSET: f64 = 5e-6;

/// The replicates of a spec: how many runs a cell gets, and how they are perturbed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Replicates {
    /// Runs per cell (1: no replicates, every case as written).
    pub count: usize,
    /// Half-width (m) of the uniform start offset in x and in y.
    pub offset: f64,
    /// Seed of the perturbations (the spec's `seed`).
    pub seed: u64,
}

impl Default for Replicates {
    fn default() -> Self {
        Replicates { count: 1, offset: DEFAULT_OFFSET, seed: 0 }
    }
}

impl Replicates {
    /// Runs replicates 0 to `count` - 1 of `scenario` on all cores (rayon: the runs do not depend on their
    /// number), in replicate order; the first refused scenario is the error.
    pub fn run_all(&self, scenario: &Scenario) -> Result<Vec<agv_sim::Run>, agv_sim::SimError> {
        use rayon::prelude::*;
        (0..self.count)
            .into_par_iter()
            .map(|r| {
                let mut s = scenario.clone();
                self.perturb(&mut s, r);
                agv_sim::run(&s)
            })
            .collect()
    }

    /// Replicate `r` of `scenario`: unchanged for r = 0; else the true start offset and the noise seeds drawn.
    pub fn perturb(&self, scenario: &mut Scenario, r: usize) {
        if r == 0 {
            return;
        }
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed ^ (r as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15));
        let (dx, dy) = (rng.random_range(-1.0..=1.0) * self.offset, rng.random_range(-1.0..=1.0) * self.offset);
        // The robot starts a little off the path's start, and its odometry knows where: the controller sees a
        // tracking error of micrometres. Moving the robot alone would change nothing but its place: on a uniform
        // floor the physics does not depend on where the robot stands, and the encoders count the same.
        if let Some(pose) = scenario.initial_pose.take() {
            scenario.controller.initial_estimate = pose;
            scenario.physics_plant.initial_pose = pose;
            scenario.ideal_plant.initial_pose = pose;
        }
        for start in [
            &mut scenario.controller.initial_estimate,
            &mut scenario.physics_plant.initial_pose,
            &mut scenario.ideal_plant.initial_pose,
        ] {
            start.x += dx;
            start.y += dy;
        }
        // TOML integers are i64: a seed stays below 2^63 so that the case's scenario file writes.
        let seed = rng.random::<u64>() >> 1;
        for gyro in [&mut scenario.physics_plant.gyro, &mut scenario.ideal_plant.gyro] {
            gyro.seed ^= seed;
        }
        // The marker reader's noise and the survey of the markers are drawn anew too.
        scenario.physics_plant.marker_reader.seed ^= seed;
    }
}

/// The id of replicate `r` of the case `id`: `id` itself for r = 0, else `id` and `r` zero-padded to the count.
pub fn id(id: &str, r: usize, count: usize) -> String {
    if r == 0 {
        return id.to_string();
    }
    let width = count.saturating_sub(1).to_string().len();
    format!("{id}r{r:0width$}")
}

/// The design case whose replicate `id` is: the inverse of [`id`] (`c0012r07` -> `c0012`; `c0012` itself).
pub fn cell_of(id: &str) -> &str {
    match id.rfind('r') {
        Some(at) if at > 0 && id[at + 1..].bytes().all(|b| b.is_ascii_digit()) && at + 1 < id.len() => &id[..at],
        _ => id,
    }
}

/// The Wilson score interval (lo, hi) of a pass probability from `passed` of `n`, at the normal quantile `z`
/// (1.96 for 95 %): unlike the normal approximation it stays in [0, 1] and is not empty at 0 or n passes.
pub fn wilson(passed: usize, n: usize, z: f64) -> (f64, f64) {
    if n == 0 {
        return (0.0, 1.0);
    }
    let (n, p) = (n as f64, passed as f64 / n as f64);
    let z2 = z * z;
    let centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
    let half = z / (1.0 + z2 / n) * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt();
    ((centre - half).max(0.0), (centre + half).min(1.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wilson_interval_matches_its_closed_form_and_stays_in_the_unit_interval() {
        // 8 of 10 at 95 %: (0.4902, 0.9433) from the closed form by hand.
        let (lo, hi) = wilson(8, 10, 1.96);
        assert!((lo - 0.4902).abs() < 1e-4 && (hi - 0.9433).abs() < 1e-4, "{lo} {hi}");
        let (lo, hi) = wilson(20, 20, 1.96);
        assert!(hi == 1.0 && lo > 0.8 && lo < 0.85, "{lo} {hi}");
        let (lo, hi) = wilson(0, 20, 1.96);
        assert!(lo == 0.0 && hi > 0.15 && hi < 0.2, "{lo} {hi}");
    }

    #[test]
    fn a_replicate_s_id_leads_back_to_its_cell() {
        for (r, count) in [(0, 1), (7, 20), (123, 200)] {
            assert_eq!(cell_of(&id("c0012", r, count)), "c0012");
        }
        assert_eq!(cell_of("b0003"), "b0003");
        assert_eq!(cell_of("cr"), "cr");
    }

    #[test]
    fn replicate_zero_is_the_case_and_the_others_differ_by_micrometres_and_seeds() {
        let reps = Replicates { count: 4, offset: 5e-6, seed: 7 };
        let base = Scenario::default();
        let mut zero = base.clone();
        reps.perturb(&mut zero, 0);
        assert_eq!(zero, base);
        let mut one = base.clone();
        reps.perturb(&mut one, 1);
        let mut two = base.clone();
        reps.perturb(&mut two, 2);
        for s in [&one, &two] {
            let p = s.physics_plant.initial_pose;
            assert!(p.x.abs() <= 5e-6 && p.y.abs() <= 5e-6 && (p.x != 0.0 || p.y != 0.0), "{p:?}");
            assert_eq!(s.controller.initial_estimate, p, "the odometry starts where the robot does");
        }
        assert_ne!(one.physics_plant.initial_pose, two.physics_plant.initial_pose);
        assert_ne!(one.physics_plant.gyro.seed, two.physics_plant.gyro.seed);
        // The same replicate perturbs alike: common random numbers across cells.
        let mut again = base.clone();
        reps.perturb(&mut again, 1);
        assert_eq!(again, one);
        assert_eq!(id("c0042", 0, 20), "c0042");
        assert_eq!(id("c0042", 3, 20), "c0042r03");
    }
}
