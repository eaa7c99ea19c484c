//! The figures `agv simulate --monte-carlo` quotes of an ensemble of EKF draws: the mean NEES and NIS on the
//! path against their bands, how often they are in band, the slip gate's share, and the final drift's median and
//! 5-95 % band.

use crate::ensemble::Ensemble;
use crate::metrics::Metrics;
use crate::run::Run;
use crate::statistics::quantile;

/// What an ensemble of draws gives, computed once for consistency.json and the printed table.
pub struct Consistency {
    /// The 95 % band of the mean NEES.
    pub nees_band: (f64, f64),
    /// The 95 % band of the mean NIS.
    pub nis_band: (f64, f64),
    /// Time averages of the mean NEES and NIS.
    pub means: (f64, f64),
    /// Shares of the samples in band, NEES and NIS.
    pub in_band: (f64, f64),
    /// Share of the samples in which the slip gate opened, averaged over the path.
    pub slip_gated_share: f64,
    /// Final position drift (m): median, 5 % and 95 %.
    pub drift: (f64, f64, f64),
}

impl Consistency {
    /// The figures of `ensemble`, made of `runs`.
    pub fn of(ensemble: &Ensemble, runs: &[Run]) -> Consistency {
        let (nees_band, nis_band) = ensemble.bands();
        let mut drifts: Vec<f64> = runs.iter().map(|r| Metrics::of(r).final_position_drift).collect();
        drifts.sort_by(f64::total_cmp);
        let at = |q| quantile(&drifts, q).unwrap_or(f64::NAN);
        let samples = ensemble.samples.len().max(1) as f64;
        Consistency {
            nees_band,
            nis_band,
            means: ensemble.time_averages(),
            in_band: ensemble.in_band_shares(),
            slip_gated_share: ensemble.samples.iter().map(|s| s.slip_gated_share).sum::<f64>() / samples,
            drift: (at(0.5), at(0.05), at(0.95)),
        }
    }

    /// consistency.json of `draws` draws.
    pub fn json(&self, draws: usize) -> String {
        let json = serde_json::json!({
            "draws": draws,
            "mean_nees": self.means.0, "nees_band": [self.nees_band.0, self.nees_band.1],
            "nees_in_band_share": self.in_band.0,
            "mean_nis": self.means.1, "nis_band": [self.nis_band.0, self.nis_band.1],
            "nis_in_band_share": self.in_band.1,
            "slip_gated_share": self.slip_gated_share,
            "final_position_drift": { "median": self.drift.0, "p05": self.drift.1, "p95": self.drift.2 },
        });
        serde_json::to_string_pretty(&json).expect("JSON of numbers") + "\n"
    }

    /// The table `agv simulate --monte-carlo` prints for `draws` draws.
    pub fn table(&self, draws: usize) -> String {
        let (f, (nees_lo, nees_hi), (nis_lo, nis_hi)) = (self, self.nees_band, self.nis_band);
        format!(
            "draws                      {draws}\n\
             mean NEES (3 dof)          {:.2} on the path; 95 % band of the mean [{nees_lo:.2}, {nees_hi:.2}], \
             in it at {:.0} % of the samples\n\
             mean NIS (1 dof)           {:.2} on the path; 95 % band of the mean [{nis_lo:.2}, {nis_hi:.2}], \
             in it at {:.0} % of the samples\n\
             slip-gated samples         {:.1} %\n\
             final position drift       median {:.2} mm [5-95 %: {:.2}, {:.2}]\n",
            f.means.0,
            100.0 * f.in_band.0,
            f.means.1,
            100.0 * f.in_band.1,
            100.0 * f.slip_gated_share,
            1e3 * f.drift.0,
            1e3 * f.drift.1,
            1e3 * f.drift.2,
        )
    }
}
