//! The gyro's scale factor from the UMBmark runs: each square turns the robot through a known angle (one turn
//! each way, give or take the return error's heading), which is how a rate gyro's scale factor is calibrated
//! (IEEE Std 952-1997, the rate transfer test; Titterton and Weston, "Strapdown Inertial Navigation
//! Technology", 2nd ed., 4.3). Over a run of T seconds the gyro's summed angle is
//! g = (1 + eps) dtheta + b T + n,
//! with dtheta the chassis' true turn (the procedure's external measurement: the plant's ground truth), eps the
//! scale error, b the bias over the run and n the noise. The clockwise and the counter-clockwise runs turn
//! opposite ways over about the same time, so a least-squares fit of (1 + eps, b) separates the two. The noise
//! of a run, as the controller's model of its gyro gives it: the angle random walk N^2 T plus the bias's random
//! walk integrated over the run, q^2 T^3 / 3 (rad^2); the fit weighs each run by it and gives eps's standard
//! deviation.

use serde::Serialize;

/// What one run gives the fit.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct GyroRun {
    /// The chassis' true turn over the run (rad), from the ground truth.
    pub true_turn: f64,
    /// The gyro's summed angle over the run (rad), at the controller's output scale.
    pub gyro_angle: f64,
    /// The run's duration (s).
    pub duration: f64,
}

/// The gyro's noise as the controller models it (see [`agv_controller::ekf::EkfNoise`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GyroNoise {
    /// Angle random walk N (rad/sqrt(s)).
    pub angle_random_walk: f64,
    /// Bias random walk q (rad/s/sqrt(s)).
    pub bias_random_walk: f64,
}

/// The fitted scale error and bias.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct GyroScale {
    /// The scale error eps (fraction): the gyro reads (1 + eps) times the rate.
    pub scale_error: f64,
    /// Its standard deviation from the fit (fraction).
    pub scale_sigma: f64,
    /// The mean bias over the runs (rad/s).
    pub bias: f64,
}

/// Why no scale can be fitted.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum FitError {
    /// The runs do not turn both ways, so turn and bias cannot be told apart.
    #[error("the UMBmark runs do not turn both ways: the gyro's scale and bias cannot be told apart")]
    Singular,
}

/// The weighted least-squares fit of g = (1 + eps) dtheta + b T over `runs`.
pub fn fit(runs: &[GyroRun], noise: GyroNoise) -> Result<GyroScale, FitError> {
    // The normal equations of the two unknowns a = 1 + eps and b, each run weighted by 1 / its variance.
    let (mut tt, mut td, mut dd, mut tg, mut dg) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for run in runs {
        let t = run.duration;
        let variance = noise.angle_random_walk.powi(2) * t + noise.bias_random_walk.powi(2) * t.powi(3) / 3.0;
        // A gyro without noise: equal weights, and the fit is exact.
        let weight = if variance > 0.0 { 1.0 / variance } else { 1.0 };
        tt += weight * run.true_turn * run.true_turn;
        td += weight * run.true_turn * t;
        dd += weight * t * t;
        tg += weight * run.true_turn * run.gyro_angle;
        dg += weight * t * run.gyro_angle;
    }
    let determinant = tt * dd - td * td;
    if determinant.is_nan() || determinant <= 1e-12 * tt * dd {
        return Err(FitError::Singular);
    }
    let scale = (dd * tg - td * dg) / determinant;
    let bias = (tt * dg - td * tg) / determinant;
    // The covariance of the weighted fit is the inverse of the normal matrix; with no noise modelled, zero.
    let any_noise = noise.angle_random_walk > 0.0 || noise.bias_random_walk > 0.0;
    let scale_sigma = if any_noise { (dd / determinant).sqrt() } else { 0.0 };
    Ok(GyroScale { scale_error: scale - 1.0, scale_sigma, bias })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    fn run(true_turn: f64, duration: f64, scale_error: f64, bias: f64) -> GyroRun {
        GyroRun { true_turn, gyro_angle: (1.0 + scale_error) * true_turn + bias * duration, duration }
    }

    #[test]
    fn opposite_turns_separate_the_scale_from_the_bias() {
        // A part that reads 1 % high with a 1 deg/s bias, over squares of 100 and 104 s: the bias alone turns
        // it 100 deg, sixteen times what the scale error does.
        let runs = [run(-TAU + 0.003, 100.0, 0.01, 0.0175), run(TAU - 0.002, 104.0, 0.01, 0.0175)];
        let noise = GyroNoise { angle_random_walk: 1.5e-3, bias_random_walk: 1e-5 };
        let fitted = fit(&runs, noise).unwrap();
        assert!((fitted.scale_error - 0.01).abs() < 1e-12, "{fitted:?}");
        assert!((fitted.bias - 0.0175).abs() < 1e-12, "{fitted:?}");
        // The noise over a run, sqrt(N^2 T + q^2 T^3 / 3) = 0.016 rad, over about 2 pi and two runs.
        assert!(fitted.scale_sigma > 1e-3 && fitted.scale_sigma < 4e-3, "{fitted:?}");
    }

    #[test]
    fn runs_that_turn_one_way_are_refused() {
        let runs = [run(TAU, 100.0, 0.01, 0.0), run(TAU, 100.0, 0.01, 0.0)];
        assert_eq!(fit(&runs, GyroNoise { angle_random_walk: 0.0, bias_random_walk: 0.0 }), Err(FitError::Singular));
    }
}
