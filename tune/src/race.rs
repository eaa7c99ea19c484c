//! Racing a candidate against the incumbent (`[tune] race = true`), in the manner of successive halving, with
//! a bound instead of a test: the candidate's cases run in growing batches (an eighth of the matrix, then a
//! quarter, a half, all of it), in one fixed order that spreads them over the design, and after each batch the
//! lowest objective that the candidate could still reach, whatever its remaining cases give, is compared with
//! the incumbent's (the best evaluation of the whole matrix so far). Once that bound is no better, the candidate
//! is dropped: it cannot beat the incumbent, with certainty (confidence 1), since every remaining case can at
//! best pass with a goal distance and mission time no worse than those already seen. The incumbent and the
//! final best have therefore always run every case. What racing can cost is the search's path: CMA-ES ranks a
//! dropped candidate by its bound, not by its full objective, so its later generations differ from an unraced
//! search's.
//!
//! With `race_confidence` c below 1 (`[tune]`), a candidate is also dropped once the chance that it ends with no
//! more failures than the incumbent, under a uniform prior on its failure rate given the batches seen
//! ([`chance_to_match`]), falls below 1 - c. Such a drop can be wrong: a candidate dropped at c = 0.95 would
//! have matched the incumbent's failure count at most 5 % of the time, under that prior.
//!
//! The batches and the order depend on the matrix's size alone, and each decision on the batch's records,
//! which the ledger keeps: the same seed gives the same bytes whatever the thread count, and after a resume.

use crate::spec::Objective;

/// Worst final goal distance (m) that the objective counts: a run that went 10 m off is as bad as any.
pub const WORST_CAP: f64 = 10.0;

/// Mission time (s) that the duration objective counts.
pub const MISSION_CAP: f64 = 1e4;

/// What a candidate's cases have given so far.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Tally {
    /// Cases run.
    pub cases: usize,
    /// Of them, those that pass the criteria.
    pub passed: usize,
    /// The largest final goal distance (m) among them; infinite for a case that did not run to the end.
    pub worst_distance: f64,
    /// The longest mission time (s) among them; infinite for a case that did not run to the end.
    pub worst_mission: f64,
}

impl Tally {
    /// Counts one case: whether it passed, its final goal distance and its mission time.
    pub fn add(&mut self, pass: bool, distance: f64, mission: f64) {
        self.cases += 1;
        self.passed += usize::from(pass);
        self.worst_distance = self.worst_distance.max(distance);
        self.worst_mission = self.worst_mission.max(mission);
    }

    /// The objective of these cases as a whole matrix: the value CMA-ES minimises.
    pub fn objective(&self, objective: Objective) -> f64 {
        let pass_rate = self.passed as f64 / self.cases.max(1) as f64;
        value(objective, pass_rate, self.worst_distance, self.worst_mission)
    }

    /// The lowest objective a matrix of `total` cases can reach when these are among them: every other case
    /// passes, with no larger distance or mission time.
    pub fn bound(&self, objective: Objective, total: usize) -> f64 {
        let failed = self.cases - self.passed;
        let pass_rate = 1.0 - failed as f64 / total.max(1) as f64;
        value(objective, pass_rate, self.worst_distance, self.worst_mission)
    }
}

/// The chance, under a uniform prior on the candidate's failure rate, that the candidate's `total` cases end
/// with at most `incumbent_failures` failures when `failed` of the `run` seen so far failed: the remaining
/// cases' failures are beta-binomial, BB(total - run, failed + 1, run - failed + 1).
pub fn chance_to_match(failed: usize, run: usize, total: usize, incumbent_failures: usize) -> f64 {
    let Some(allowed) = incumbent_failures.checked_sub(failed) else { return 0.0 };
    let m = total - run;
    let (alpha, beta) = ((failed + 1) as f64, (run - failed + 1) as f64);
    // P(R = 0), then P(R = k + 1) from P(R = k).
    let mut p: f64 = (0..m).map(|i| (beta + i as f64) / (alpha + beta + i as f64)).product();
    let mut sum = p;
    for k in 0..allowed.min(m) {
        let k = k as f64;
        p *= (m as f64 - k) / (k + 1.0) * (k + alpha) / (m as f64 - k - 1.0 + beta);
        sum += p;
    }
    sum.min(1.0)
}

/// The value CMA-ES minimises for a point with `pass_rate` and the worst final goal distance and mission time:
/// the failure rate, ties broken by the worst distance; with the duration objective, the slowest mission of a
/// point that passes every case, and 1 plus the failure objective for any other.
pub fn value(objective: Objective, pass_rate: f64, worst_distance: f64, worst_mission: f64) -> f64 {
    let failure = (1.0 - pass_rate) + 1e-4 * worst_distance.min(WORST_CAP);
    match objective {
        Objective::PassRate => failure,
        Objective::Duration if pass_rate == 1.0 => worst_mission.min(MISSION_CAP) / MISSION_CAP,
        Objective::Duration => 1.0 + failure,
    }
}

/// Where each batch of a race over `total` cases ends: an eighth, a quarter, a half and all of them (at least
/// one case a batch).
pub fn batch_ends(total: usize) -> Vec<usize> {
    let mut ends: Vec<usize> = [8, 4, 2].iter().map(|d| total.div_ceil(*d).max(1)).collect();
    ends.push(total);
    ends.dedup();
    ends.retain(|&end| end <= total);
    ends
}

/// The order a race runs `total` cases in: a stride through the design coprime with its size, so that every
/// batch spreads over all the axes' levels rather than the first axis' first value.
pub fn order(total: usize) -> Vec<usize> {
    let stride = (total as f64 * 0.618_033_988_75).round().max(1.0) as usize;
    let stride = (stride..).find(|s| gcd(*s, total.max(1)) == 1).unwrap_or(1);
    (0..total).map(|i| (i * stride) % total.max(1)).collect()
}

fn gcd(a: usize, b: usize) -> usize {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_order_visits_every_case_once() {
        for total in [1, 2, 7, 12, 100, 1000] {
            let mut seen = order(total);
            seen.sort_unstable();
            assert_eq!(seen, (0..total).collect::<Vec<_>>(), "{total}");
        }
        // A 100-case grid of 5 x 5 x 4: the first eighth holds more than one value of the first axis.
        let first: std::collections::BTreeSet<usize> = order(100)[..13].iter().map(|i| i / 20).collect();
        assert!(first.len() >= 4, "{first:?}");
    }

    #[test]
    fn batches_grow_to_the_whole_matrix() {
        assert_eq!(batch_ends(100), vec![13, 25, 50, 100]);
        assert_eq!(batch_ends(3), vec![1, 2, 3]);
        assert_eq!(batch_ends(1), vec![1]);
    }

    /// The beta-binomial chance: 1 when nothing can be lost, 0 when already lost, falling with more failures,
    /// and its probabilities summing to 1 over every outcome.
    #[test]
    fn the_chance_to_match_the_incumbent_falls_with_failures() {
        assert_eq!(chance_to_match(3, 10, 100, 2), 0.0);
        assert!((chance_to_match(0, 10, 100, 90) - 1.0).abs() < 1e-12);
        let chances: Vec<f64> = (0..=5).map(|f| chance_to_match(f, 25, 100, 5)).collect();
        assert!(chances.windows(2).all(|w| w[1] < w[0]), "{chances:?}");
        // Every outcome of the remaining 75: the last partial sum is 1.
        assert!((chance_to_match(1, 25, 100, 76) - 1.0).abs() < 1e-9);
        // A uniform prior with nothing seen: each of 0..=10 failures in 10 equally likely.
        assert!((chance_to_match(0, 0, 10, 4) - 5.0 / 11.0).abs() < 1e-12);
    }

    /// The bound is never above the objective the whole matrix ends with, whatever the remaining cases give.
    #[test]
    fn the_bound_never_exceeds_the_final_objective() {
        for objective in [Objective::PassRate, Objective::Duration] {
            let mut seen = Tally::default();
            seen.add(true, 0.01, 50.0);
            seen.add(false, 0.05, 60.0);
            let bound = seen.bound(objective, 4);
            for rest in [(true, 0.0, 10.0), (false, f64::INFINITY, f64::INFINITY), (true, 0.02, 70.0)] {
                let mut whole = seen;
                whole.add(rest.0, rest.1, rest.2);
                whole.add(true, 0.0, 0.0);
                assert!(bound <= whole.objective(objective), "{objective:?}: {bound} > {}", whole.objective(objective));
            }
            // All remaining cases passing with nothing worse reaches the bound exactly.
            let mut best = seen;
            best.add(true, 0.0, 0.0);
            best.add(true, 0.0, 0.0);
            assert_eq!(bound, best.objective(objective));
        }
    }
}
