//! Whether a cell's median has converged with the physics step, as far as its replicates can tell: the relative
//! change of the median between a step and the finest, with a 95 % interval from a paired bootstrap (the
//! replicates are resampled together at both steps: replicate r has the same seeds and start offset at every
//! step). A cell is *converged* to a tolerance when the whole interval lies within it, *changed* when the whole
//! interval lies outside it, and *unresolved* otherwise: its replicates do not pin its median that finely.
//!
//! Where the loop oscillates, a median of 20 replicates moves by several per cent from one draw of the seeds to
//! another; a bare change of the medians would then measure the replicates, not the step.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Bootstrap resamples per interval.
pub const RESAMPLES: usize = 2000;

/// What a cell's replicates say of its median's change against the tolerance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Resolution {
    /// The 95 % interval of the change lies within +-tolerance.
    Converged,
    /// The 95 % interval lies wholly beyond +-tolerance.
    Changed,
    /// The interval straddles the tolerance: more replicates are needed to tell.
    Unresolved,
}

/// The relative change of one cell's median, `(median(coarse) - median(fine)) / |median(fine)|`, with its 95 %
/// bootstrap interval.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MedianChange {
    /// The change of the medians of all replicates.
    pub change: f64,
    /// The interval's 2.5 % point.
    pub low: f64,
    /// The interval's 97.5 % point.
    pub high: f64,
}

impl MedianChange {
    /// Where the interval lies against `tolerance` (a fraction: 0.02 for 2 %).
    pub fn resolution(&self, tolerance: f64) -> Resolution {
        if self.low >= -tolerance && self.high <= tolerance {
            Resolution::Converged
        } else if self.low > tolerance || self.high < -tolerance {
            Resolution::Changed
        } else {
            Resolution::Unresolved
        }
    }
}

/// The median of `values`, sorting them: the project's quantile, as cells.csv's medians are.
fn median(values: &mut [f64]) -> f64 {
    values.sort_by(f64::total_cmp);
    agv_sim::statistics::quantile(values, 0.5).unwrap_or(f64::NAN)
}

/// The relative change of the median of `pairs` (coarse, fine): one pair per replicate, both finite. `None` with
/// fewer than two pairs or a fine median of 0. The resamples are drawn from `seed`, so that the same pairs give
/// the same interval.
pub fn median_change(pairs: &[(f64, f64)], seed: u64) -> Option<MedianChange> {
    if pairs.len() < 2 {
        return None;
    }
    let relative = |coarse: &mut [f64], fine: &mut [f64]| {
        let reference = median(fine);
        (reference != 0.0).then(|| (median(coarse) - reference) / reference.abs())
    };
    let (mut coarse, mut fine): (Vec<f64>, Vec<f64>) = pairs.iter().copied().unzip();
    let change = relative(&mut coarse, &mut fine)?;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut changes = Vec::with_capacity(RESAMPLES);
    for _ in 0..RESAMPLES {
        for k in 0..pairs.len() {
            let (c, f) = pairs[rng.random_range(0..pairs.len())];
            coarse[k] = c;
            fine[k] = f;
        }
        changes.extend(relative(&mut coarse, &mut fine));
    }
    changes.sort_by(f64::total_cmp);
    let low = agv_sim::statistics::quantile(&changes, 0.025)?;
    let high = agv_sim::statistics::quantile(&changes, 0.975)?;
    Some(MedianChange { change, low, high })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 20 replicates with values spread by `spread` about 1, the coarse step's scaled by `1 + bias` plus an
    /// unpaired part of `jitter`.
    fn replicates(spread: f64, bias: f64, jitter: f64) -> Vec<(f64, f64)> {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        (0..20)
            .map(|_| {
                let fine = 1.0 + spread * (rng.random::<f64>() - 0.5);
                (fine * (1.0 + bias) + jitter * (rng.random::<f64>() - 0.5), fine)
            })
            .collect()
    }

    #[test]
    fn the_interval_tells_a_converged_a_changed_and_an_unresolved_median_apart() {
        // Paired replicates that agree to 0.1 %: converged to 2 %, though they spread by 40 % among themselves.
        let converged = median_change(&replicates(0.4, 0.001, 0.001), 1).unwrap();
        assert_eq!(converged.resolution(0.02), Resolution::Converged, "{converged:?}");
        // A 10 % bias of the coarse step: changed.
        let changed = median_change(&replicates(0.4, 0.10, 0.001), 1).unwrap();
        assert_eq!(changed.resolution(0.02), Resolution::Changed, "{changed:?}");
        assert!((changed.change - 0.10).abs() < 0.01, "{changed:?}");
        // No bias, but the pairs decorrelated (an oscillating loop): 20 replicates cannot tell 2 %.
        let unresolved = median_change(&replicates(0.4, 0.0, 0.4), 1).unwrap();
        assert_eq!(unresolved.resolution(0.02), Resolution::Unresolved, "{unresolved:?}");
        assert!(unresolved.low < -0.02 && unresolved.high > 0.02, "{unresolved:?}");
    }

    #[test]
    fn the_same_pairs_give_the_same_interval_and_too_few_give_none() {
        let pairs = replicates(0.4, 0.0, 0.4);
        assert_eq!(median_change(&pairs, 3), median_change(&pairs, 3));
        assert_eq!(median_change(&pairs[..1], 3), None);
        assert_eq!(median_change(&[(1.0, 0.0), (2.0, 0.0)], 3), None);
        let mut even = [4.0, 1.0, 3.0, 2.0];
        assert_eq!(median(&mut even), 2.5);
    }
}
