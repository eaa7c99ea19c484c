//! Monte Carlo consistency of the EKF: the NEES and NIS of N runs averaged at each sample, against the
//! chi-square band that such an average has when the filter's covariance describes its error (Bar-Shalom, Li
//! and Kirubarajan, "Estimation with Applications to Tracking and Navigation", 5.4.2: the average of N
//! chi-square(k) draws is chi-square(N k) / N).

use crate::metrics::pose_nees;
use crate::run::Run;
use std::fmt::Write;

/// The pose NEES's degrees of freedom (x, y, theta).
pub const NEES_DOF: f64 = 3.0;
/// The gyro NIS's degrees of freedom.
pub const NIS_DOF: f64 = 1.0;

/// One sample instant of the ensemble.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnsembleSample {
    /// Time on the path (s): from the end of the gyro's standstill.
    pub time: f64,
    /// The runs' mean pose NEES.
    pub mean_nees: f64,
    /// The runs' mean gyro NIS.
    pub mean_nis: f64,
    /// Share of the runs whose sample failed the slip gate.
    pub slip_gated_share: f64,
}

/// The ensemble of N EKF runs of one scenario under different draws.
#[derive(Clone, Debug, PartialEq)]
pub struct Ensemble {
    /// Runs averaged.
    pub runs: usize,
    /// The samples at which every run has a NEES and a NIS (after the filter's first correction).
    pub samples: Vec<EnsembleSample>,
}

/// The two-sided band (lo, hi) that holds the mean of `runs` chi-square(`dof`) draws with probability
/// 1 - 2 Phi(-`z`) (z = 1.96: 95 %), by the Wilson-Hilferty cube-root approximation (within 0.1 % of the exact
/// quantiles from 30 degrees of freedom up).
pub fn chi_square_mean_band(dof: f64, runs: usize, z: f64) -> (f64, f64) {
    let nu = dof * runs as f64;
    let quantile = |z: f64| nu * (1.0 - 2.0 / (9.0 * nu) + z * (2.0 / (9.0 * nu)).sqrt()).powi(3);
    (quantile(-z) / runs as f64, quantile(z) / runs as f64)
}

impl Ensemble {
    /// The ensemble of `runs`, all of the EKF on the same sample times; `None` when there are none or one is of
    /// another estimator.
    pub fn of(runs: &[Run]) -> Option<Ensemble> {
        let first = runs.first()?;
        if runs.iter().any(|r| r.scenario.controller.estimator != agv_controller::estimator::Estimator::Ekf) {
            return None;
        }
        let delay = first.scenario.controller.path_delay();
        let length = runs.iter().map(|r| r.rows.len()).min()?;
        let samples = (0..length)
            .filter_map(|k| {
                let mut sums = (0.0, 0.0, 0.0);
                for run in runs {
                    let row = &run.rows[k];
                    let nis = row.control.innovation.nis()?;
                    sums.0 += pose_nees(&row.truth, &row.control.estimate, &row.control.filter.covariance)?;
                    sums.1 += nis;
                    sums.2 += f64::from(u8::from(row.control.innovation.slip_gated));
                }
                let n = runs.len() as f64;
                let time = first.rows[k].control.time - delay;
                (time > 0.0).then_some(EnsembleSample {
                    time,
                    mean_nees: sums.0 / n,
                    mean_nis: sums.1 / n,
                    slip_gated_share: sums.2 / n,
                })
            })
            .collect();
        Some(Ensemble { runs: runs.len(), samples })
    }

    /// The 95 % bands of the mean NEES and of the mean NIS over this many runs.
    pub fn bands(&self) -> ((f64, f64), (f64, f64)) {
        (chi_square_mean_band(NEES_DOF, self.runs, 1.96), chi_square_mean_band(NIS_DOF, self.runs, 1.96))
    }

    /// Shares of the samples whose mean NEES, and mean NIS, lie in their 95 % band (0.95 for a consistent
    /// filter, less for one whose covariance misses its error).
    pub fn in_band_shares(&self) -> (f64, f64) {
        let ((nees_lo, nees_hi), (nis_lo, nis_hi)) = self.bands();
        let n = self.samples.len().max(1) as f64;
        let share = |f: &dyn Fn(&EnsembleSample) -> bool| self.samples.iter().filter(|s| f(s)).count() as f64 / n;
        (share(&|s| (nees_lo..=nees_hi).contains(&s.mean_nees)), share(&|s| (nis_lo..=nis_hi).contains(&s.mean_nis)))
    }

    /// The time averages of the mean NEES and of the mean NIS over the path.
    pub fn time_averages(&self) -> (f64, f64) {
        let n = self.samples.len().max(1) as f64;
        (
            self.samples.iter().map(|s| s.mean_nees).sum::<f64>() / n,
            self.samples.iter().map(|s| s.mean_nis).sum::<f64>() / n,
        )
    }

    /// consistency.csv: one row per sample, with the bands.
    pub fn csv(&self) -> String {
        let ((nees_lo, nees_hi), (nis_lo, nis_hi)) = self.bands();
        let mut out = String::from("t,mean_nees,nees_lo,nees_hi,mean_nis,nis_lo,nis_hi,slip_gated_share\n");
        for s in &self.samples {
            let _ = writeln!(
                out,
                "{:?},{:?},{nees_lo:?},{nees_hi:?},{:?},{nis_lo:?},{nis_hi:?},{:?}",
                s.time, s.mean_nees, s.mean_nis, s.slip_gated_share
            );
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_band_is_the_chi_square_one() {
        // chi-square(150) quantiles 2.5 % and 97.5 %: 117.98 and 185.80 (tables), over 50 runs of 3 dof.
        let (lo, hi) = chi_square_mean_band(3.0, 50, 1.96);
        assert!((lo * 50.0 - 117.98).abs() < 0.3 && (hi * 50.0 - 185.80).abs() < 0.3, "{lo} {hi}");
        // chi-square(50): 32.36 and 71.42.
        let (lo, hi) = chi_square_mean_band(1.0, 50, 1.96);
        assert!((lo * 50.0 - 32.36).abs() < 0.3 && (hi * 50.0 - 71.42).abs() < 0.3, "{lo} {hi}");
    }
}
