//! Angle helpers.

use std::f64::consts::PI;

/// Wraps an angle (rad) into (-pi, pi].
pub fn wrap_angle(angle: f64) -> f64 {
    let mut a = angle % (2.0 * PI);
    if a <= -PI {
        a += 2.0 * PI;
    } else if a > PI {
        a -= 2.0 * PI;
    }
    a
}

/// sin(x)/x, accurate near 0 (used by the exact-arc odometry and the ideal plant).
pub fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        // Taylor series; the next term x^6/5040 is below 1e-27 here.
        let x2 = x * x;
        1.0 - x2 / 6.0 + x2 * x2 / 120.0
    } else {
        x.sin() / x
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wraps_into_half_open_interval() {
        assert_eq!(wrap_angle(PI), PI);
        assert_eq!(wrap_angle(-PI), PI);
        assert!((wrap_angle(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-15);
        assert!((wrap_angle(-7.0 * PI / 2.0) - PI / 2.0).abs() < 1e-14);
        assert_eq!(wrap_angle(0.25), 0.25);
    }

    #[test]
    fn sinc_is_continuous_across_the_series_switch() {
        let x = 1e-4;
        assert!((sinc(x * (1.0 - 1e-12)) - x.sin() / x).abs() < 1e-15);
        assert_eq!(sinc(0.0), 1.0);
    }
}
