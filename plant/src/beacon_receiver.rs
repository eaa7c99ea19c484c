//! An ultrasonic receiver on the robot, ranging to beacons at fixed places: the indoor GPS the paper names as its
//! next step (its reference \[1\], Kim et al.).
//!
//! Every 1 / `rate` s (an epoch) the receiver measures the range to each beacon within `max_range`, at the axle
//! centre C: the true range, plus white noise (`noise`, m), lost with probability `dropout_probability`, and
//! with probability `outlier_probability` lengthened by a multipath echo (uniform in 0 to `outlier_extra` m: a
//! reflected path is always longer). The epoch reaches the controller `latency` s later. The draws come from a
//! seeded ChaCha8 generator in the plant's state; every beacon draws the same four numbers every epoch, so a
//! seed gives one sequence whatever the settings.
//!
//! The defaults are estimates for a room-scale ultrasonic system: 1 cm noise, 10 epochs a second, 12 m reach,
//! 5 % dropouts and 2 % echoes of up to 0.5 m.

use agv_core::marker::{Beacon, BeaconReading, MAX_BEACONS};
use agv_core::param::{all_within, ParamError};
use agv_core::Pose;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;

/// The scenario's `[physics_plant.beacon_receiver]`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BeaconReceiverParams {
    /// Whether the robot carries a receiver. Default false.
    pub enabled: bool,
    /// Epochs a second (Hz). Default 10.
    pub rate: f64,
    /// Standard deviation of a range (m). Default 0.01.
    pub noise: f64,
    /// Farthest range measured (m). Default 12.
    pub max_range: f64,
    /// Probability that a range is lost. Default 0.05.
    pub dropout_probability: f64,
    /// Probability that a range comes by an echo. Default 0.02.
    pub outlier_probability: f64,
    /// Longest extra path (m) of an echo. Default 0.5.
    pub outlier_extra: f64,
    /// Time (s) from an epoch to its ranges at the controller. Default 0.02.
    pub latency: f64,
    /// Seed of the noise, the dropouts and the echoes. Default 0.
    pub seed: u64,
}

impl Default for BeaconReceiverParams {
    fn default() -> Self {
        BeaconReceiverParams {
            enabled: false,
            rate: 10.0,
            noise: 0.01,
            max_range: 12.0,
            dropout_probability: 0.05,
            outlier_probability: 0.02,
            outlier_extra: 0.5,
            latency: 0.02,
            seed: 0,
        }
    }
}

impl BeaconReceiverParams {
    /// Checks every value; names are relative to `beacon_receiver`.
    pub fn validate(&self) -> Result<(), ParamError> {
        let ranges = [
            ("rate", self.rate, 0.1, 1e3),
            ("noise", self.noise, 0.0, 10.0),
            ("max_range", self.max_range, 0.01, 1e4),
            ("dropout_probability", self.dropout_probability, 0.0, 1.0),
            ("outlier_probability", self.outlier_probability, 0.0, 1.0),
            ("outlier_extra", self.outlier_extra, 0.0, 100.0),
            ("latency", self.latency, 0.0, 10.0),
        ];
        all_within("beacon_receiver", &ranges)
    }
}

/// The receiver's changing state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BeaconReceiver {
    params: BeaconReceiverParams,
    beacons: Vec<Beacon>,
    rng: ChaCha8Rng,
    /// Index of the next epoch: epoch k is at k / rate.
    next_epoch: u64,
    /// Epochs taken but not yet delivered: (time it reaches the controller, reading).
    pending: VecDeque<(f64, BeaconReading)>,
    latest: BeaconReading,
}

impl BeaconReceiver {
    /// The receiver of `params` ranging to `beacons` (at most [`MAX_BEACONS`]; more are not ranged). The
    /// parameters must be valid.
    pub fn new(params: &BeaconReceiverParams, beacons: Vec<Beacon>) -> Self {
        BeaconReceiver {
            params: params.clone(),
            beacons,
            rng: ChaCha8Rng::seed_from_u64(params.seed),
            next_epoch: 0,
            pending: VecDeque::new(),
            latest: BeaconReading::default(),
        }
    }

    /// The latest reading delivered.
    pub fn reading(&self) -> BeaconReading {
        self.latest
    }

    /// Takes every epoch due by `time` (s) with the receiver at `pose`, and delivers the readings due.
    pub fn advance(&mut self, time: f64, pose: &Pose) {
        if !self.params.enabled || self.beacons.is_empty() {
            return;
        }
        let period = 1.0 / self.params.rate;
        while self.next_epoch as f64 * period <= time {
            let epoch_time = self.next_epoch as f64 * period;
            self.next_epoch += 1;
            let reading = self.epoch(epoch_time, pose);
            self.pending.push_back((epoch_time + self.params.latency, reading));
        }
        while self.pending.front().is_some_and(|(due, _)| *due <= time) {
            if let Some((_, reading)) = self.pending.pop_front() {
                self.latest = reading;
            }
        }
    }

    /// One epoch's ranges at `time` (s).
    fn epoch(&mut self, time: f64, pose: &Pose) -> BeaconReading {
        let p = &self.params;
        let mut ranges = [f64::NAN; MAX_BEACONS];
        for (slot, beacon) in ranges.iter_mut().zip(&self.beacons) {
            let (lost, echo, extra): (f64, f64, f64) = (self.rng.random(), self.rng.random(), self.rng.random());
            let noise: f64 = StandardNormal.sample(&mut self.rng);
            let truth = beacon.range(pose);
            if truth <= p.max_range && lost >= p.dropout_probability {
                let multipath = if echo < p.outlier_probability { extra * p.outlier_extra } else { 0.0 };
                *slot = truth + p.noise * noise + multipath;
            }
        }
        let count = self.latest.count + self.pending.len() as u32 + 1;
        BeaconReading { count, ranges, captured_at: time }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ranges_at(params: &BeaconReceiverParams, pose: Pose, epochs: usize) -> Vec<BeaconReading> {
        let beacons = vec![Beacon { x: 3.0, y: 4.0, height: 0.0 }, Beacon { x: 30.0, y: 0.0, height: 2.5 }];
        let mut receiver = BeaconReceiver::new(params, beacons);
        let mut seen = Vec::new();
        for k in 1..=epochs * 100 {
            receiver.advance(k as f64 * 1e-3, &pose);
            if seen.last().map_or(0, |r: &BeaconReading| r.count) != receiver.reading().count {
                seen.push(receiver.reading());
            }
        }
        seen
    }

    #[test]
    fn an_exact_receiver_reads_the_true_range_within_its_reach_after_its_latency() {
        let exact = BeaconReceiverParams {
            enabled: true,
            noise: 0.0,
            dropout_probability: 0.0,
            outlier_probability: 0.0,
            ..Default::default()
        };
        let seen = ranges_at(&exact, Pose::new(0.0, 0.0, 0.3), 10);
        // Epochs at 0, 0.1, ... 0.9 s, each delivered 20 ms on.
        assert_eq!(seen.len(), 10);
        assert_eq!(seen[0].ranges[0], 5.0);
        assert!(seen[0].ranges[1].is_nan(), "the far beacon (30.1 m) is out of reach");
        assert!(seen[2..].iter().all(|r| r.ranges[2..].iter().all(|v| v.is_nan())), "no third beacon");
        assert!((seen[3].captured_at - 0.3).abs() < 1e-12);
    }

    #[test]
    fn dropouts_and_echoes_come_at_their_rates_and_echoes_lengthen() {
        let params = BeaconReceiverParams { enabled: true, noise: 0.0, ..Default::default() };
        let seen = ranges_at(&params, Pose::new(0.0, 0.0, 0.0), 4000);
        let near: Vec<f64> = seen.iter().map(|r| r.ranges[0]).collect();
        let lost = near.iter().filter(|v| v.is_nan()).count() as f64 / near.len() as f64;
        let echoes = near.iter().filter(|v| **v > 5.0).count() as f64 / near.len() as f64;
        // 4000 epochs: the shares within four standard deviations of 5 % and 2 % (0.5 share of 1.9 %).
        assert!((lost - 0.05).abs() < 0.014, "lost {lost}");
        assert!((echoes - 0.019).abs() < 0.009, "echoes {echoes}");
        assert!(near.iter().filter(|v| !v.is_nan()).all(|v| (5.0..=5.5).contains(v)));
        // The same seed, the same draws (NaN is not equal to itself: compare the bits).
        let bits = |r: &[BeaconReading]| r.iter().flat_map(|e| e.ranges.map(f64::to_bits)).collect::<Vec<u64>>();
        assert!(bits(&seen) == bits(&ranges_at(&params, Pose::new(0.0, 0.0, 0.0), 4000)), "not seeded");
    }
}
