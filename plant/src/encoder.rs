//! A quantising incremental encoder.

use std::f64::consts::TAU;

/// Cumulative counts (wrapping i32) of a shaft that has turned `angle` (rad) from zero, with `counts_per_rev`
/// counts per revolution. Counts change at each whole count passed, as a real edge counter does: floor, not round.
pub fn counts(angle: f64, counts_per_rev: u32) -> i32 {
    let whole = (angle / TAU * counts_per_rev as f64).floor();
    // The counter wraps around i32 as the hardware register does.
    (whole.rem_euclid(4_294_967_296.0) as u64 as u32) as i32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floors_and_wraps() {
        assert_eq!(counts(TAU * 0.99999 / 1000.0, 1000), 0);
        assert_eq!(counts(TAU * 1.00001 / 1000.0, 1000), 1);
        assert_eq!(counts(-TAU * 0.5 / 1000.0, 1000), -1);
        let past_max = (i32::MAX as f64 + 3.5) * TAU / 1000.0;
        assert_eq!(counts(past_max, 1000), i32::MIN + 2);
    }
}
