//! Whether a cell's distribution of a metric changed with the physics step, not only its median: the two-sample
//! Kolmogorov-Smirnov distance D between the replicates' values at a step and at the finest, against its
//! critical value at 5 %, c sqrt((n + m) / (n m)) with c = 1.358 (the asymptotic Kolmogorov distribution's 95 %
//! point; Smirnov 1948, as tabulated in Massey 1951, "The Kolmogorov-Smirnov test for goodness of fit").
//!
//! The test is made for independent samples. The replicates share their seeds and start offsets between the
//! steps, so the two samples of a cell are paired and positively correlated where the step matters little:
//! their empirical distributions then move together, and the test is expected to reject less often than its
//! 5 % (conservative). Where the loop oscillates a median moves from one draw to another; a change of the
//! whole distribution is a second witness of the step, from the same replicates.

/// The asymptotic coefficient of the two-sample critical value at a 5 % significance level.
pub const COEFFICIENT_5_PERCENT: f64 = 1.358;

/// The two-sample Kolmogorov-Smirnov comparison of a cell's replicates at two steps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DistributionChange {
    /// D: the largest distance between the two empirical distribution functions (0 to 1).
    pub distance: f64,
    /// D's critical value at 5 % for the two sample sizes.
    pub critical: f64,
}

impl DistributionChange {
    /// True when D exceeds its critical value: the two samples are unlike at 5 %.
    pub fn rejected(&self) -> bool {
        self.distance > self.critical
    }
}

/// The comparison of the coarse and the fine values of `pairs` (coarse, fine), one pair per replicate, both
/// finite. `None` with fewer than two pairs.
pub fn distribution_change(pairs: &[(f64, f64)]) -> Option<DistributionChange> {
    if pairs.len() < 2 {
        return None;
    }
    let mut coarse: Vec<f64> = pairs.iter().map(|p| p.0).collect();
    let mut fine: Vec<f64> = pairs.iter().map(|p| p.1).collect();
    coarse.sort_by(f64::total_cmp);
    fine.sort_by(f64::total_cmp);
    let (n, m) = (coarse.len() as f64, fine.len() as f64);
    Some(DistributionChange {
        distance: largest_distance(&coarse, &fine),
        critical: COEFFICIENT_5_PERCENT * ((n + m) / (n * m)).sqrt(),
    })
}

/// sup |F_a(x) - F_b(x)| of the empirical distribution functions of the sorted samples `a` and `b`, evaluated
/// after every distinct value (ties in either sample are passed together).
fn largest_distance(a: &[f64], b: &[f64]) -> f64 {
    let (mut i, mut j, mut largest) = (0, 0, 0.0_f64);
    while i < a.len() && j < b.len() {
        let x = a[i].min(b[j]);
        while i < a.len() && a[i] <= x {
            i += 1;
        }
        while j < b.len() && b[j] <= x {
            j += 1;
        }
        largest = largest.max((i as f64 / a.len() as f64 - j as f64 / b.len() as f64).abs());
    }
    largest
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_samples_are_at_distance_zero_and_disjoint_ones_at_one() {
        let same: Vec<(f64, f64)> = (0..40).map(|k| (k as f64, k as f64)).collect();
        assert_eq!(distribution_change(&same).unwrap().distance, 0.0);
        let apart: Vec<(f64, f64)> = (0..40).map(|k| (k as f64 + 100.0, k as f64)).collect();
        let change = distribution_change(&apart).unwrap();
        assert_eq!(change.distance, 1.0);
        assert!(change.rejected());
        assert!(distribution_change(&[(1.0, 2.0)]).is_none());
    }

    #[test]
    fn the_distance_is_the_largest_gap_of_the_two_distribution_functions() {
        // Coarse 1..=10, fine shifted by 3: after x = 3 the coarse sample has 3 of 10 below, the fine none yet;
        // the gap stays 0.3 until the fine one catches up.
        let pairs: Vec<(f64, f64)> = (1..=10).map(|k| (k as f64, k as f64 + 3.0)).collect();
        let change = distribution_change(&pairs).unwrap();
        assert!((change.distance - 0.3).abs() < 1e-12, "{change:?}");
        // 1.358 sqrt(20 / 100) = 0.6073: a shift of 3 in 10 is not shown at 5 %.
        assert!((change.critical - 0.60731).abs() < 1e-4, "{change:?}");
        assert!(!change.rejected());
    }

    #[test]
    fn ties_count_once_per_value() {
        // Both samples {1, 1, 2, 2}: whatever the order of the ties, the distance is 0.
        let pairs = [(1.0, 2.0), (2.0, 1.0), (1.0, 1.0), (2.0, 2.0)];
        assert_eq!(distribution_change(&pairs).unwrap().distance, 0.0);
    }
}
