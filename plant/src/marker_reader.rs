//! A downward floor-marker reader: a camera reading QR or DataMatrix codes, or a transponder antenna.
//!
//! The reader sits at the axle centre C and takes a frame every 1 / `frame_rate` s. A marker is in view when
//! its centre lies in the reader's square window (side `window`, m) in the body frame. The first frame of a
//! pass over a marker reads it (a pass is missed whole with probability `miss_probability`): the reader's pose
//! in the marker's frame, with white position and angle noise. The reading reaches the controller `latency`
//! seconds after its frame. The noise comes from a seeded ChaCha8 generator in the plant's state.
//!
//! The defaults are an estimate of a DataMatrix camera reader's figures: readers with 0.1 mm and 0.1 deg
//! resolution exist; the noise here is 0.5 mm and 0.1 deg (1 sigma), over a 0.1 m window at 30 frames a
//! second, 20 ms behind.

use agv_core::marker::{Marker, MarkerReading};
use agv_core::param::{all_within, ParamError};
use agv_core::Pose;
use rand::Rng;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;

/// The scenario's `[physics_plant.marker_reader]`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MarkerReaderParams {
    /// Whether the robot carries a reader. Default false.
    pub enabled: bool,
    /// Side of the square window (m) in which a marker's centre is read. Default 0.1.
    pub window: f64,
    /// Standard deviation of each position coordinate read (m). Default 5e-4.
    pub position_noise: f64,
    /// Standard deviation of the angle read (rad). Default 1.745e-3 (0.1 deg).
    pub angle_noise: f64,
    /// Time (s) from a frame to its reading at the controller. Default 0.02.
    pub latency: f64,
    /// Probability that a pass over a marker gives no reading. Default 0.
    pub miss_probability: f64,
    /// Frames a second (Hz). Default 30.
    pub frame_rate: f64,
    /// Seed of the noise and of the misses. Default 0.
    pub seed: u64,
}

impl Default for MarkerReaderParams {
    fn default() -> Self {
        MarkerReaderParams {
            enabled: false,
            window: 0.1,
            position_noise: 5e-4,
            angle_noise: 0.1_f64.to_radians(),
            latency: 0.02,
            miss_probability: 0.0,
            frame_rate: 30.0,
            seed: 0,
        }
    }
}

impl MarkerReaderParams {
    /// Checks every value; names are relative to `marker_reader`.
    pub fn validate(&self) -> Result<(), ParamError> {
        let ranges = [
            ("window", self.window, 1e-4, 10.0),
            ("position_noise", self.position_noise, 0.0, 1.0),
            ("angle_noise", self.angle_noise, 0.0, 1.0),
            ("latency", self.latency, 0.0, 10.0),
            ("miss_probability", self.miss_probability, 0.0, 1.0),
            ("frame_rate", self.frame_rate, 0.1, 1e4),
        ];
        all_within("marker_reader", &ranges)
    }
}

/// The reader's changing state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MarkerReader {
    params: MarkerReaderParams,
    /// The markers truly on the floor.
    markers: Vec<Marker>,
    rng: ChaCha8Rng,
    /// Index of the next frame: frame k is taken at k / frame_rate.
    next_frame: u64,
    /// The marker in view at the last frame, if any (index into `markers`).
    in_view: Option<usize>,
    /// When the frame that began the current (or last) pass was taken (s).
    pass_start: f64,
    /// Readings taken but not yet delivered: (time it reaches the controller, reading).
    pending: VecDeque<(f64, MarkerReading)>,
    /// The latest delivered reading.
    latest: MarkerReading,
}

impl MarkerReader {
    /// The reader of `params` over the floor's `markers` (their true poses). The parameters must be valid.
    pub fn new(params: &MarkerReaderParams, markers: Vec<Marker>) -> Self {
        MarkerReader {
            params: params.clone(),
            markers,
            rng: ChaCha8Rng::seed_from_u64(params.seed),
            next_frame: 0,
            in_view: None,
            pass_start: f64::NEG_INFINITY,
            pending: VecDeque::new(),
            latest: MarkerReading::default(),
        }
    }

    /// The latest reading delivered.
    pub fn reading(&self) -> MarkerReading {
        self.latest
    }

    /// Whether the latest reading is of the marker in the window now, as a reader's "code valid" bit: true from
    /// the reading's delivery until the last frame that sees the marker, false while a pass's reading is on its
    /// way, for a missed pass, and between markers (the latest reading is then held).
    pub fn valid(&self) -> bool {
        self.in_view.is_some() && self.latest.count > 0 && self.latest.captured_at >= self.pass_start
    }

    /// Takes every frame due by `time` (s) with the reader at `pose` (its pose at the step's end: a frame is
    /// at most one physics step off its instant), and delivers the readings due.
    pub fn advance(&mut self, time: f64, pose: &Pose) {
        if !self.params.enabled {
            return;
        }
        let period = 1.0 / self.params.frame_rate;
        while self.next_frame as f64 * period <= time {
            let frame_time = self.next_frame as f64 * period;
            self.next_frame += 1;
            self.frame(frame_time, pose);
        }
        while self.pending.front().is_some_and(|(due, _)| *due <= time) {
            if let Some((_, reading)) = self.pending.pop_front() {
                self.latest = reading;
            }
        }
    }

    /// One frame at `time` (s): a new pass over a marker is read, or missed.
    fn frame(&mut self, time: f64, pose: &Pose) {
        let half = 0.5 * self.params.window;
        let seen = self.markers.iter().position(|m| {
            let (sin, cos) = pose.theta.sin_cos();
            let (dx, dy) = (m.x - pose.x, m.y - pose.y);
            (cos * dx + sin * dy).abs() <= half && (-sin * dx + cos * dy).abs() <= half
        });
        let new_pass = seen.is_some() && seen != self.in_view;
        self.in_view = seen;
        if new_pass {
            self.pass_start = time;
        }
        let Some(index) = seen.filter(|_| new_pass) else { return };
        // Every pass draws the miss and the three noises, so each seed gives one sequence whatever the settings.
        let missed = self.rng.random::<f64>() < self.params.miss_probability;
        let noise: [f64; 3] = std::array::from_fn(|_| StandardNormal.sample(&mut self.rng));
        if missed {
            return;
        }
        let marker = self.markers[index];
        let exact = marker.relative_pose(pose);
        let p = &self.params;
        let relative = Pose::new(
            exact.x + p.position_noise * noise[0],
            exact.y + p.position_noise * noise[1],
            exact.theta + p.angle_noise * noise[2],
        );
        let count = self.latest.count + self.pending.len() as u32 + 1;
        let reading = MarkerReading { count, id: marker.id, relative, captured_at: time };
        self.pending.push_back((time + p.latency, reading));
    }
}

/// The markers truly on the floor: the map's, each moved by the survey's error, drawn from `seed` (white, of
/// standard deviation `position` m per coordinate and `angle` rad).
pub fn surveyed(map: &[Marker], position: f64, angle: f64, seed: u64) -> Vec<Marker> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x5eed_0ff1_004a_4b00);
    map.iter()
        .map(|m| {
            let noise: [f64; 3] = std::array::from_fn(|_| StandardNormal.sample(&mut rng));
            Marker {
                x: m.x + position * noise[0],
                y: m.y + position * noise[1],
                theta: m.theta + angle * noise[2],
                ..*m
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reader(params: MarkerReaderParams) -> MarkerReader {
        MarkerReader::new(&params, vec![Marker { id: 7, x: 1.0, y: 0.0, theta: 0.0 }])
    }

    /// Drives over the marker along +x at 0.2 m/s, 1 ms steps; returns the readings as delivered.
    fn drive(reader: &mut MarkerReader) -> Vec<(f64, MarkerReading)> {
        let mut seen = Vec::new();
        for k in 1..=10_000 {
            let t = k as f64 * 1e-3;
            reader.advance(t, &Pose::new(0.2 * t, 0.003, 0.01));
            if seen.last().map_or(0, |(_, r): &(f64, MarkerReading)| r.count) != reader.reading().count {
                seen.push((t, reader.reading()));
            }
        }
        seen
    }

    #[test]
    fn one_pass_gives_one_reading_at_the_window_s_edge_after_the_latency() {
        let exact = MarkerReaderParams { enabled: true, position_noise: 0.0, angle_noise: 0.0, ..Default::default() };
        let seen = drive(&mut reader(exact.clone()));
        assert_eq!(seen.len(), 1, "{seen:?}");
        let (delivered, r) = seen[0];
        assert_eq!(r.id, 7);
        // The window's front edge reaches the marker at x = 0.95 m, t = 4.75 s; the first frame after is read.
        assert!(r.captured_at >= 4.75 - 1e-9 && r.captured_at < 4.75 + 1.0 / 30.0, "{}", r.captured_at);
        assert!((delivered - r.captured_at - 0.02).abs() < 1.5e-3, "delivered at {delivered}");
        let truth = Pose::new(0.2 * r.captured_at, 0.003, 0.01);
        let world = Marker { id: 7, x: 1.0, y: 0.0, theta: 0.0 }.reader_pose(&r.relative);
        assert!(world.distance(&truth) < 0.2 * 1e-3 + 1e-12, "read {world:?}, truly {truth:?}");
        // A reader that misses every pass reads nothing; a disabled one neither.
        assert!(drive(&mut reader(MarkerReaderParams { miss_probability: 1.0, ..exact })).is_empty());
        assert!(drive(&mut reader(MarkerReaderParams::default())).is_empty());
    }

    /// Valid from the reading's delivery while the marker stays in the window (0.95 to 1.05 m at 0.2 m/s),
    /// never for a missed pass.
    #[test]
    fn the_reading_is_valid_while_its_marker_is_in_view() {
        let valid_span = |params: MarkerReaderParams| {
            let mut r = reader(params);
            let valid: Vec<f64> = (1..=10_000)
                .map(|k| k as f64 * 1e-3)
                .filter(|&t| {
                    r.advance(t, &Pose::new(0.2 * t, 0.003, 0.0));
                    r.valid()
                })
                .collect();
            (valid.first().copied(), valid.last().copied(), valid.len())
        };
        let read = MarkerReaderParams { enabled: true, ..Default::default() };
        let (first, last, count) = valid_span(read.clone());
        let (first, last) = (first.unwrap(), last.unwrap());
        // The first frame in view is within a frame period after 4.75 s, then 20 ms of latency; the last frame
        // in view is within a period before 5.25 s, and the flag holds until the frame after it.
        assert!(first > 4.75 + 0.02 - 1e-9 && first < 4.75 + 0.02 + 1.0 / 30.0 + 1e-3, "valid from {first}");
        assert!(last > 5.25 - 1.0 / 30.0 && last < 5.25 + 1.0 / 30.0, "valid until {last}");
        assert_eq!(count as f64, ((last - first) / 1e-3).round() + 1.0, "valid throughout");
        assert_eq!(valid_span(MarkerReaderParams { miss_probability: 1.0, ..read }), (None, None, 0));
    }

    #[test]
    fn the_noise_is_seeded_and_of_its_deviation() {
        let params = MarkerReaderParams { enabled: true, ..Default::default() };
        let errors: Vec<f64> = (0..400)
            .map(|seed| {
                let mut r = reader(MarkerReaderParams { seed, ..params.clone() });
                let (_, reading) = drive(&mut r)[0];
                let truth = Marker { id: 7, x: 1.0, y: 0.0, theta: 0.0 }.relative_pose(&Pose::new(
                    0.2 * reading.captured_at,
                    0.003,
                    0.01,
                ));
                reading.relative.y - truth.y
            })
            .collect();
        let sigma = (errors.iter().map(|e| e * e).sum::<f64>() / errors.len() as f64).sqrt();
        // 400 draws: the sample deviation is within 10 % of 0.5 mm (its own spread is 3.5 %).
        assert!((sigma / 5e-4 - 1.0).abs() < 0.1, "lateral noise {sigma} m");
        assert_eq!(drive(&mut reader(params.clone())), drive(&mut reader(params)));
    }

    #[test]
    fn the_survey_moves_each_marker_by_its_error() {
        let map: Vec<Marker> = (0..500).map(|i| Marker { id: i, x: f64::from(i), y: 0.0, theta: 0.0 }).collect();
        let floor = surveyed(&map, 2e-3, 0.0, 3);
        let dy: Vec<f64> = floor.iter().map(|m| m.y).collect();
        let sigma = (dy.iter().map(|e| e * e).sum::<f64>() / dy.len() as f64).sqrt();
        assert!((sigma / 2e-3 - 1.0).abs() < 0.1, "survey error {sigma} m");
        assert!(floor.iter().all(|m| m.theta == 0.0));
        assert_eq!(surveyed(&map, 0.0, 0.0, 3), map);
    }
}
