//! A MEMS yaw-rate gyro on the chassis, as a datasheet describes one: white rate noise, a turn-on bias and a
//! bias that wanders (first-order Gauss-Markov), a scale-factor error, a range that saturates and a quantised
//! digital output at its own output data rate (ODR).
//!
//! The noises are set so that the part's Allan deviation is the data sheet's (see [`crate::allan`]): the white
//! noise's density is the angle random walk, sigma(1 s), and the wander's standard deviation is the in-run bias
//! stability (the curve's floor) over 0.6174, the peak of a Gauss-Markov process's curve. Each grade's
//! correlation time puts that peak where, with the angle random walk, the curve's floor is the data sheet's.
//! Past a few correlation times a single Gauss-Markov process's curve falls again, where a real part's rises
//! (rate random walk, not modelled): the model holds over the minutes that a mission lasts.
//!
//! Each output word is the average true yaw rate over its output period (the part's decimation filter), times
//! (1 + scale error), plus the bias and the white noise, clipped to the range and rounded to an LSB. The plant
//! sends the running sum of those words (an i32 that wraps), as a sensor hub that reads every word would hold
//! it: the controller turns the difference of two sums into an angle with the part's scale,
//! `delta_deg = delta_sum / (lsb_per_dps * output_rate)`. This is the delta-angle output that parts such as the
//! ADIS1647x offer in hardware.
//!
//! The noise comes from a seeded ChaCha8 generator in the plant's state, so the same seed gives the same words,
//! and a saved plant state replays them to the bit.
//!
//! Sources of the presets: InvenSense MPU-6000/MPU-6050 Product Specification PS-MPU-6000A-00 rev. 3.4
//! (gyroscope, FS_SEL = 0); Analog Devices ADIS16448 data sheet rev. D (gyroscopes, table 1). Values marked
//! (estimate) are not on the data sheet; see each preset.

use crate::allan::{model_allan_deviation, GAUSS_MARKOV_ALLAN_PEAK};
use agv_core::param::{within, ParamError};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use serde::{Deserialize, Serialize};

/// A gyro part whose data sheet gives the defaults.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GyroGrade {
    /// No error but the output's quantisation: 1000 LSB per deg/s at 1 kHz, +-2000 deg/s. The default.
    #[default]
    Ideal,
    /// A consumer part of the InvenSense MPU-6050 class.
    Mpu6050,
    /// An industrial part of the Analog Devices ADIS16448 class.
    Adis16448,
}

/// A gyro's error model and output format (all values resolved).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GyroModel {
    /// White rate noise density (deg/s/sqrt(Hz)): the angle random walk in deg/sqrt(s), the Allan deviation at
    /// tau = 1 s.
    pub noise_density: f64,
    /// Bias at power-up (deg/s), constant through a run.
    pub turn_on_bias: f64,
    /// In-run bias stability (deg/s): the floor of the Allan curve. The wandering bias is a first-order
    /// Gauss-Markov process of standard deviation [`GyroModel::wander_sigma`].
    pub bias_instability: f64,
    /// Correlation time (s) of the wandering bias.
    pub bias_correlation_time: f64,
    /// Scale-factor error (fraction): the part reads (1 + this) times the true rate.
    pub scale_error: f64,
    /// Full-scale range (deg/s): rates beyond it saturate.
    pub range: f64,
    /// Output scale (LSB per deg/s).
    pub lsb_per_dps: f64,
    /// Output data rate (Hz).
    pub output_rate: f64,
}

impl GyroGrade {
    /// The data-sheet model of the grade.
    pub fn model(self) -> GyroModel {
        match self {
            GyroGrade::Ideal => GyroModel {
                noise_density: 0.0,
                turn_on_bias: 0.0,
                bias_instability: 0.0,
                bias_correlation_time: 100.0,
                scale_error: 0.0,
                range: 2000.0,
                lsb_per_dps: 1000.0,
                output_rate: 1000.0,
            },
            // PS-MPU-6000A-00: rate noise spectral density 0.005 deg/s/sqrt(Hz); sensitivity 131 LSB/(deg/s)
            // at +-250 deg/s; initial ZRO tolerance +-20 deg/s (1 deg/s here: a typical unit, estimate);
            // sensitivity tolerance +-3 % (1 % here, estimate); ODR 1 kHz with the DLPF on. The data sheet has no
            // Allan figures (estimates): the angle random walk is the density, 0.005 deg/sqrt(s) (0.3 deg/sqrt(h));
            // the bias stability 0.002 deg/s (7.2 deg/h), the ADIS16448's ratio of stability to random walk, near
            // what one unit measured (robotics.stackexchange.com question 8860: 0.003 deg/sqrt(s) and
            // 0.0012 deg/s); correlation time 30 s, which puts the curve's floor at it.
            GyroGrade::Mpu6050 => GyroModel {
                noise_density: 0.005,
                turn_on_bias: 1.0,
                bias_instability: 0.002,
                bias_correlation_time: 30.0,
                scale_error: 0.01,
                range: 250.0,
                lsb_per_dps: 131.0,
                output_rate: 1000.0,
            },
            // ADIS16448 rev. D: angle random walk 0.66 deg/sqrt(h) (0.011 deg/sqrt(s); the rate noise density,
            // 0.0135 deg/s/sqrt(Hz), is quoted at 25 Hz bandwidth and is not the Allan curve's); in-run bias
            // stability 14.5 deg/h (0.00403 deg/s; correlation time 40 s, estimate, which puts the curve's floor
            // at it); sensitivity 25 LSB/(deg/s) at +-1000 deg/s, repeatability +-1 % (0.2 % here after
            // calibration, estimate); initial bias 0.2 deg/s (estimate); 819.2 samples/s.
            GyroGrade::Adis16448 => GyroModel {
                noise_density: 0.011,
                turn_on_bias: 0.2,
                bias_instability: 14.5 / 3600.0,
                bias_correlation_time: 40.0,
                scale_error: 0.002,
                range: 1000.0,
                lsb_per_dps: 25.0,
                output_rate: 819.2,
            },
        }
    }
}

impl GyroModel {
    /// Standard deviation (deg/s) of the wandering bias: `bias_instability` / 0.6174, so that the peak of its
    /// Allan curve is the data sheet's floor.
    pub fn wander_sigma(&self) -> f64 {
        self.bias_instability / GAUSS_MARKOV_ALLAN_PEAK
    }

    /// The bias's random walk (deg/s/sqrt(s)) over times short of the correlation time:
    /// sigma sqrt(2 / T), the Gauss-Markov process's driving noise.
    pub fn bias_random_walk(&self) -> f64 {
        self.wander_sigma() * (2.0 / self.bias_correlation_time).sqrt()
    }

    /// The Allan deviation (deg/s) that the model has at `tau` (s), quantisation aside.
    pub fn allan_deviation(&self, tau: f64) -> f64 {
        model_allan_deviation(self.noise_density, self.wander_sigma(), self.bias_correlation_time, tau)
    }
}

/// The scenario's `[physics_plant.gyro]` (or `[ideal_plant.gyro]`): a grade, any of its values overridden,
/// and the noise seed.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GyroParams {
    /// The part whose data sheet gives every value not set here. Default `ideal`.
    pub grade: GyroGrade,
    /// Seed of the noise generator. Default 0.
    pub seed: u64,
    /// Overrides [`GyroModel::noise_density`] (deg/s/sqrt(Hz)).
    pub noise_density: Option<f64>,
    /// Overrides [`GyroModel::turn_on_bias`] (deg/s).
    pub turn_on_bias: Option<f64>,
    /// Overrides [`GyroModel::bias_instability`] (deg/s).
    pub bias_instability: Option<f64>,
    /// Overrides [`GyroModel::bias_correlation_time`] (s).
    pub bias_correlation_time: Option<f64>,
    /// Overrides [`GyroModel::scale_error`] (fraction).
    pub scale_error: Option<f64>,
    /// Overrides [`GyroModel::range`] (deg/s).
    pub range: Option<f64>,
    /// Overrides [`GyroModel::lsb_per_dps`] (LSB per deg/s).
    pub lsb_per_dps: Option<f64>,
    /// Overrides [`GyroModel::output_rate`] (Hz).
    pub output_rate: Option<f64>,
}

impl GyroParams {
    /// The grade's model with the overrides applied.
    pub fn model(&self) -> GyroModel {
        let m = self.grade.model();
        GyroModel {
            noise_density: self.noise_density.unwrap_or(m.noise_density),
            turn_on_bias: self.turn_on_bias.unwrap_or(m.turn_on_bias),
            bias_instability: self.bias_instability.unwrap_or(m.bias_instability),
            bias_correlation_time: self.bias_correlation_time.unwrap_or(m.bias_correlation_time),
            scale_error: self.scale_error.unwrap_or(m.scale_error),
            range: self.range.unwrap_or(m.range),
            lsb_per_dps: self.lsb_per_dps.unwrap_or(m.lsb_per_dps),
            output_rate: self.output_rate.unwrap_or(m.output_rate),
        }
    }

    /// Checks the resolved model: every value finite and in a range a real part could have.
    pub fn validate(&self) -> Result<(), ParamError> {
        let m = self.model();
        within("gyro.noise_density", m.noise_density, 0.0, 10.0)?;
        within("gyro.turn_on_bias", m.turn_on_bias, -1e3, 1e3)?;
        within("gyro.bias_instability", m.bias_instability, 0.0, 100.0)?;
        within("gyro.bias_correlation_time", m.bias_correlation_time, 1e-3, 1e9)?;
        within("gyro.scale_error", m.scale_error, -0.5, 0.5)?;
        within("gyro.range", m.range, 1.0, 1e5)?;
        within("gyro.lsb_per_dps", m.lsb_per_dps, 1e-3, 1e5)?;
        within("gyro.output_rate", m.output_rate, 1.0, 1e5)?;
        // The sum must not wrap twice between two controller samples up to a second apart: a second's words at
        // full range stay below 2^31.
        if m.range * m.lsb_per_dps * m.output_rate > f64::from(i32::MAX) {
            return Err(ParamError::new(
                "gyro.lsb_per_dps",
                format!(
                    "range x scale x output rate = {:e} LSB/s: the running sum would wrap within 1 s",
                    m.range * m.lsb_per_dps * m.output_rate
                ),
            ));
        }
        Ok(())
    }
}

/// The gyro's changing state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Gyro {
    model: GyroModel,
    rng: ChaCha8Rng,
    /// The wandering part of the bias (deg/s).
    wander: f64,
    /// True yaw angle (rad) gathered since the last output word.
    gathered: f64,
    /// Time (s) gathered since the last output word.
    elapsed: f64,
    /// Running sum of the output words (LSB), wrapping.
    sum: i32,
    /// The last output word (LSB): a real part's is 16 bits; the range and scale of the grades keep it so.
    word: i32,
    /// The white noise of the last word (deg/s).
    noise: f64,
}

impl Gyro {
    /// The gyro of `params` at power-up. The parameters must be valid.
    pub fn new(params: &GyroParams) -> Self {
        let model = params.model();
        let mut rng = ChaCha8Rng::seed_from_u64(params.seed);
        // The wander starts in its stationary distribution.
        let wander = model.wander_sigma() * normal(&mut rng);
        Gyro { model, rng, wander, gathered: 0.0, elapsed: 0.0, sum: 0, word: 0, noise: 0.0 }
    }

    /// The resolved model.
    pub fn model(&self) -> &GyroModel {
        &self.model
    }

    /// The running sum of the output words (LSB), as the plant sends it.
    pub fn counts(&self) -> i32 {
        self.sum
    }

    /// The last output word (LSB).
    pub fn word(&self) -> i32 {
        self.word
    }

    /// Advances by `dt` (s) over which the chassis turned `turned` (rad) at a constant rate, emitting every
    /// output word whose period ends in the step.
    pub fn advance(&mut self, dt: f64, turned: f64) {
        if dt <= 0.0 {
            return;
        }
        let period = 1.0 / self.model.output_rate;
        let rate = turned / dt;
        let mut left = dt;
        while self.elapsed + left >= period * (1.0 - 1e-12) {
            let part = (period - self.elapsed).max(0.0);
            self.gathered += rate * part;
            left -= part;
            self.emit(period);
        }
        self.gathered += rate * left;
        self.elapsed += left;
    }

    /// Ends one output period: the word of its average rate.
    fn emit(&mut self, period: f64) {
        let m = self.model;
        let true_rate = self.gathered.to_degrees() / period;
        // A part without noise draws nothing: the ideal grade costs the physics step next to nothing. A part with
        // any noise draws both numbers every word, so each seed gives one sequence whichever sources act.
        if m.bias_instability != 0.0 || m.noise_density != 0.0 {
            let decay = (-period / m.bias_correlation_time).exp();
            let wander = m.wander_sigma() * (1.0 - decay * decay).sqrt() * normal(&mut self.rng);
            self.wander = decay * self.wander + wander;
            // The average of white rate noise of density N over a period T has a standard deviation N / sqrt(T).
            self.noise = m.noise_density / period.sqrt() * normal(&mut self.rng);
        }
        let read = (1.0 + m.scale_error) * true_rate + m.turn_on_bias + self.wander + self.noise;
        let clipped = read.clamp(-m.range, m.range);
        self.word = (clipped * m.lsb_per_dps).round() as i32;
        self.sum = self.sum.wrapping_add(self.word);
        self.gathered = 0.0;
        self.elapsed = 0.0;
    }
}

fn normal(rng: &mut ChaCha8Rng) -> f64 {
    StandardNormal.sample(rng)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn turned_by(params: &GyroParams, seconds: f64, rate: f64) -> f64 {
        let mut gyro = Gyro::new(params);
        for _ in 0..(seconds * 1000.0).round() as usize {
            gyro.advance(1e-3, rate * 1e-3);
        }
        let m = gyro.model();
        f64::from(gyro.counts()).to_radians() / (m.lsb_per_dps * m.output_rate)
    }

    #[test]
    fn the_ideal_gyro_integrates_the_true_rate() {
        // Each word is the rate rounded to the LSB: 0.3 rad/s is 17188.73 LSB, read 17189 times ten seconds.
        let m = GyroParams::default().model();
        let word = (0.3f64.to_degrees() * m.lsb_per_dps).round();
        let angle = turned_by(&GyroParams::default(), 10.0, 0.3);
        assert!((angle - (word / m.lsb_per_dps * 10.0).to_radians()).abs() < 1e-12, "{angle}");
        assert!((angle - 3.0).abs() > 1e-5, "a rate between two LSB shows its rounding: {angle}");
    }

    #[test]
    fn bias_and_scale_show_as_a_datasheet_says() {
        let scaled = GyroParams { scale_error: Some(0.01), ..Default::default() };
        let quantisation = (0.5f64 / 1000.0 * 10.0).to_radians();
        assert!((turned_by(&scaled, 10.0, 0.3) - 3.03).abs() <= quantisation);
        let biased = GyroParams { turn_on_bias: Some(0.5), ..Default::default() };
        assert!((turned_by(&biased, 10.0, 0.0) - 5f64.to_radians()).abs() <= quantisation);
        let saturating = GyroParams { grade: GyroGrade::Mpu6050, ..Default::default() };
        let m = saturating.model();
        let over =
            turned_by(&GyroParams { noise_density: Some(0.0), bias_instability: Some(0.0), ..saturating }, 1.0, 10.0);
        assert!((over - m.range.to_radians()).abs() < 1e-3, "a rate beyond the range reads the range: {over}");
    }

    #[test]
    fn the_noise_is_seeded_and_its_angle_walk_matches_the_density() {
        let noisy = GyroParams { noise_density: Some(0.01), ..Default::default() };
        assert_eq!(turned_by(&noisy, 1.0, 0.1), turned_by(&noisy, 1.0, 0.1));
        assert_ne!(turned_by(&noisy, 1.0, 0.1), turned_by(&GyroParams { seed: 1, ..noisy.clone() }, 1.0, 0.1));
        // Angle random walk: after t seconds the angle error has a deviation N sqrt(t) (deg).
        let errors: Vec<f64> =
            (0..200).map(|seed| turned_by(&GyroParams { seed, ..noisy.clone() }, 4.0, 0.0).to_degrees()).collect();
        let deviation = (errors.iter().map(|e| e * e).sum::<f64>() / errors.len() as f64).sqrt();
        assert!((deviation / (0.01 * 2.0) - 1.0).abs() < 0.2, "{deviation}");
    }
}
