//! Order statistics of a sample of runs: the quantiles that bands over replicates and draws are quoted with.

/// The `q` quantile (0..=1) of sorted finite values, interpolated linearly between order statistics (type 7,
/// numpy's default); `None` for no values.
pub fn quantile(sorted: &[f64], q: f64) -> Option<f64> {
    let last = sorted.len().checked_sub(1)?;
    let h = q * last as f64;
    let (lo, frac) = (h.floor() as usize, h - h.floor());
    Some(if lo >= last { sorted[last] } else { sorted[lo] + frac * (sorted[lo + 1] - sorted[lo]) })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_interpolate_between_order_statistics() {
        let v = [1.0, 2.0, 3.0, 4.0, 5.0];
        assert_eq!(quantile(&v, 0.5), Some(3.0));
        assert_eq!(quantile(&v, 0.05), Some(1.2));
        assert_eq!(quantile(&v, 1.0), Some(5.0));
        assert_eq!(quantile(&[], 0.5), None);
    }
}
