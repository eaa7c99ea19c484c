//! UMBmark (Borenstein and Feng, "Measurement and correction of systematic odometry errors in mobile robots",
//! IEEE Trans. Robotics and Automation 12(6), 1996): the robot drives a square of side L clockwise and
//! counter-clockwise, several runs each; each run's return error is the true end position minus the odometry's
//! (what the procedure's external measurement gives against what the robot computes). The centres of gravity of
//! the two clouds give the two dominant systematic errors, and the corrections that follow:
//!
//! - E_max,syst = max(|cg_cw|, |cg_ccw|) (m), the benchmark's measure;
//! - alpha = (x_cg,cw + x_cg,ccw) / (-4 L), the wheelbase error's turn error (rad), E_b = (pi/2) / (pi/2 - alpha);
//! - beta = (x_cg,cw - x_cg,ccw) / (-4 L), the wheel-diameter error's curving (rad), R = (L/2) / sin(beta/2),
//!   E_d = D_R / D_L = (R + b) / (R - b) with b the half track (the paper's wheelbase is 2 b);
//! - the corrected geometry: half track E_b b, radii c_R r_R and c_L r_L with c_L = 2 / (E_d + 1),
//!   c_R = 2 / (1 / E_d + 1).
//!
//! Here the robot follows the `umbmark_cw` / `umbmark_ccw` path presets (4 m squares) with this project's
//! controller on its odometry, so it returns to where its odometry says it started, as in the procedure. What
//! differs: the corners are eta^3 curves of 0.5 m cut, not turns on the spot, so each side is driven partly on
//! the curve (the formulas assume straight legs and point turns); and a simulated plant without noise gives the
//! same return error on every run, so the runs of one direction agree unless the scenario varies them.

use crate::error::CalibrateError;
use crate::gyro_scale::{self, GyroNoise, GyroRun, GyroScale};
use agv_controller::estimator::Estimator;
use agv_controller::{presets::PathPreset, presets::UMBMARK_SIDE};
use agv_sim::{run, Metrics, Scenario};
use serde::Serialize;
use std::f64::consts::FRAC_PI_2;

/// The return errors of one direction's runs and their centre of gravity (m).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Cloud {
    /// Each run's true end position minus the odometry's, (x, y) (m).
    pub errors: Vec<(f64, f64)>,
    /// Their centre of gravity (m).
    pub centre: (f64, f64),
}

impl Cloud {
    fn of(errors: Vec<(f64, f64)>) -> Self {
        let n = errors.len().max(1) as f64;
        let centre = (errors.iter().map(|e| e.0).sum::<f64>() / n, errors.iter().map(|e| e.1).sum::<f64>() / n);
        Cloud { errors, centre }
    }

    /// Distance of the centre of gravity from the origin (m).
    pub fn radius(&self) -> f64 {
        self.centre.0.hypot(self.centre.1)
    }
}

/// One UMBmark test: both directions' clouds and the benchmark's measure.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Benchmark {
    /// The clockwise runs.
    pub cw: Cloud,
    /// The counter-clockwise runs.
    pub ccw: Cloud,
    /// E_max,syst (m).
    pub e_max_syst: f64,
    /// What each run (clockwise first) gives the gyro's scale fit.
    pub gyro: Vec<GyroRun>,
}

/// The two systematic errors UMBmark finds and the controller geometry that corrects them.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Correction {
    /// alpha (rad): the turn error of a wheelbase error.
    pub alpha: f64,
    /// beta (rad): the curving of a wheel-diameter error.
    pub beta: f64,
    /// E_b: actual over nominal wheelbase.
    pub e_b: f64,
    /// E_d: right over left wheel diameter.
    pub e_d: f64,
    /// The corrected right wheel radius (m).
    pub wheel_radius_right: f64,
    /// The corrected left wheel radius (m).
    pub wheel_radius_left: f64,
    /// The corrected half track (m).
    pub half_track: f64,
}

/// The end position error of one run of `scenario` on `path`: true minus odometry (m). The run always
/// estimates with the encoders, whatever estimator the scenario names: UMBmark's alpha and beta measure the
/// encoder odometry's systematic errors, and the correction goes into the encoder geometry. With a gyro in the
/// heading (`gyrodometry`, `ekf`) they would measure the fused heading instead, and the correction would fix in
/// the encoders what the gyro had already taken out.
/// Also returns what the run gives the gyro's scale fit, at the controller's gyro output scale `degrees_per_count`.
fn return_error(
    scenario: &Scenario,
    path: PathPreset,
    degrees_per_count: f64,
) -> Result<((f64, f64), GyroRun), CalibrateError> {
    let mut s = scenario.clone();
    s.controller.estimator = Estimator::Encoders;
    s.controller.path = Some(path);
    s.controller.waypoints.clear();
    let run = run(&s)?;
    if let Some(why) = &run.diverged {
        return Err(CalibrateError::Diverged { path: format!("{path:?}"), why: why.clone() });
    }
    let (first, last) = (run.rows.first().expect("a run has its first sample"), run.rows.last().expect("and a last"));
    let true_turn = run.rows.windows(2).map(|w| agv_core::angle::wrap_angle(w[1].truth.theta - w[0].truth.theta)).sum();
    let counts = f64::from(last.measured.gyro.wrapping_sub(first.measured.gyro));
    let gyro = GyroRun {
        true_turn,
        gyro_angle: (counts * degrees_per_count).to_radians(),
        duration: last.control.time - first.control.time,
    };
    Ok(((last.truth.x - last.control.estimate.x, last.truth.y - last.control.estimate.y), gyro))
}

/// Runs UMBmark on `scenario` (its plant, floor, payload and controller): `runs` runs each way.
pub fn benchmark(scenario: &Scenario, runs: usize) -> Result<Benchmark, CalibrateError> {
    let (lsb_per_dps, output_rate) = scenario.resolved().map_err(agv_sim::SimError::from)?.controller.gyro_scale();
    let degrees_per_count = 1.0 / (lsb_per_dps * output_rate);
    let mut gyro = Vec::new();
    let mut cloud = |path| -> Result<Cloud, CalibrateError> {
        let mut errors = Vec::new();
        for _ in 0..runs.max(1) {
            let (error, run) = return_error(scenario, path, degrees_per_count)?;
            errors.push(error);
            gyro.push(run);
        }
        Ok(Cloud::of(errors))
    };
    let (cw, ccw) = (cloud(PathPreset::UmbmarkCw)?, cloud(PathPreset::UmbmarkCcw)?);
    let e_max_syst = cw.radius().max(ccw.radius());
    Ok(Benchmark { cw, ccw, e_max_syst, gyro })
}

/// The gyro's scale fitted to the runs of `benchmark`, with the noise of `scenario`'s model of its gyro.
pub fn gyro_scale(scenario: &Scenario, benchmark: &Benchmark) -> Result<GyroScale, CalibrateError> {
    let noise = scenario.resolved().map_err(agv_sim::SimError::from)?.controller.ekf_gyro_noise();
    let noise = GyroNoise {
        angle_random_walk: noise.noise_density.to_radians(),
        bias_random_walk: noise.bias_random_walk.to_radians(),
    };
    Ok(gyro_scale::fit(&benchmark.gyro, noise)?)
}

/// The correction of `benchmark` for the controller geometry of `scenario`.
pub fn correction(scenario: &Scenario, benchmark: &Benchmark) -> Correction {
    let side = UMBMARK_SIDE;
    let (x_cw, x_ccw) = (benchmark.cw.centre.0, benchmark.ccw.centre.0);
    let alpha = (x_cw + x_ccw) / (-4.0 * side);
    let beta = (x_cw - x_ccw) / (-4.0 * side);
    let geometry = scenario.controller.geometry();
    let e_b = FRAC_PI_2 / (FRAC_PI_2 - alpha);
    let e_d = if beta == 0.0 {
        1.0
    } else {
        let radius = (side / 2.0) / (beta / 2.0).sin();
        (radius + geometry.half_track) / (radius - geometry.half_track)
    };
    let (c_left, c_right) = (2.0 / (e_d + 1.0), 2.0 / (1.0 / e_d + 1.0));
    Correction {
        alpha,
        beta,
        e_b,
        e_d,
        wheel_radius_right: c_right * geometry.radius_right,
        wheel_radius_left: c_left * geometry.radius_left,
        half_track: e_b * geometry.half_track,
    }
}

/// `scenario` with the controller's geometry replaced by the corrected one.
pub fn corrected(scenario: &Scenario, correction: &Correction) -> Scenario {
    let mut s = scenario.clone();
    s.controller.wheel_radius_right = Some(correction.wheel_radius_right);
    s.controller.wheel_radius_left = Some(correction.wheel_radius_left);
    s.controller.half_track = correction.half_track;
    s
}

/// What `agv calibrate` reports (calibration.json).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Calibration {
    /// Borenstein's E_max,syst before the correction (m).
    pub e_max_syst_before: f64,
    /// E_max,syst of UMBmark run again with the corrected geometry (m).
    pub e_max_syst_after: f64,
    /// The corrected right wheel radius of the controller (m).
    pub wheel_radius_right: f64,
    /// The corrected left wheel radius of the controller (m).
    pub wheel_radius_left: f64,
    /// The corrected half track of the controller (m).
    pub half_track: f64,
    /// E_max,syst before over after.
    pub reduction: f64,
    /// The errors found and the factors of each pass (the first is the published procedure's).
    pub passes: Vec<Correction>,
    /// Runs in each direction.
    pub runs_per_direction: usize,
    /// UMBmark before.
    pub before: Benchmark,
    /// UMBmark after the last pass.
    pub after: Benchmark,
    /// The scenario's own path (the paper's by default): final position drift before the correction (m).
    pub path_drift_before: f64,
    /// The same after (m).
    pub path_drift_after: f64,
    /// The gyro's scale error and bias fitted to the runs before the correction.
    pub gyro_scale: GyroScale,
    /// The controller's gyro output scale corrected by it (LSB per deg/s).
    pub gyro_lsb_per_dps: f64,
}

/// UMBmark on `scenario`, its correction, UMBmark again with it (`passes` times: 1 is the published procedure,
/// a second pass corrects what the first left, for example the coupling of the two errors through the rounded
/// corners), and the scenario's own path before and after: the report and the corrected scenario.
pub fn calibrate(scenario: &Scenario, runs: usize, passes: usize) -> Result<(Calibration, Scenario), CalibrateError> {
    let before = benchmark(scenario, runs)?;
    let (mut calibrated, mut after, mut corrections) = (scenario.clone(), before.clone(), Vec::new());
    for _ in 0..passes.max(1) {
        let pass = correction(&calibrated, &after);
        calibrated = corrected(&calibrated, &pass);
        after = benchmark(&calibrated, runs)?;
        corrections.push(pass);
    }
    let correction = *corrections.last().expect("at least one pass");
    // The gyro's scale from the same runs: the controller reads (1 + eps) times the LSB per deg/s, and the EKF
    // takes the fit's standard deviation for its scale prior.
    let gyro = gyro_scale(scenario, &before)?;
    let lsb_per_dps = scenario.resolved().map_err(agv_sim::SimError::from)?.controller.gyro_scale().0;
    let gyro_lsb_per_dps = lsb_per_dps * (1.0 + gyro.scale_error);
    calibrated.controller.gyro_lsb_per_dps = Some(gyro_lsb_per_dps);
    calibrated.controller.ekf_gyro_scale_sigma = Some(gyro.scale_sigma);
    let drift = |s: &Scenario| -> Result<f64, CalibrateError> { Ok(Metrics::of(&run(s)?).final_position_drift) };
    let calibration = Calibration {
        e_max_syst_before: before.e_max_syst,
        e_max_syst_after: after.e_max_syst,
        wheel_radius_right: correction.wheel_radius_right,
        wheel_radius_left: correction.wheel_radius_left,
        half_track: correction.half_track,
        reduction: before.e_max_syst / after.e_max_syst,
        passes: corrections,
        runs_per_direction: runs,
        path_drift_before: drift(scenario)?,
        path_drift_after: drift(&calibrated)?,
        gyro_scale: gyro,
        gyro_lsb_per_dps,
        before,
        after,
    };
    Ok((calibration, calibrated))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_formulas_give_the_papers_factors_for_its_example_shapes() {
        // A pure wheelbase error moves both centres alike in x; a pure diameter error apart.
        let b = |cw: (f64, f64), ccw: (f64, f64)| Benchmark {
            cw: Cloud::of(vec![cw]),
            ccw: Cloud::of(vec![ccw]),
            e_max_syst: 0.0,
            gyro: Vec::new(),
        };
        let s = Scenario::default();
        let wheelbase = correction(&s, &b((-0.28, -0.2), (-0.28, 0.2)));
        assert!(wheelbase.e_b > 1.0 && wheelbase.e_d == 1.0);
        let diameter = correction(&s, &b((-0.6, -0.6), (0.6, -0.4)));
        assert!(diameter.e_d > 1.0 && (diameter.e_b - 1.0).abs() < 1e-12);
        assert!(diameter.wheel_radius_right > diameter.wheel_radius_left);
    }
}
