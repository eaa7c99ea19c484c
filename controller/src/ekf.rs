//! The extended Kalman filter of the `ekf` estimator.
//!
//! State s = (x, y, theta, b, eps, rho, q_r, q_l): the pose of C (m, m, rad), the gyro's bias b (rad/s) and
//! scale error eps (the gyro reads (1 + eps) times the true rate), the right wheel's radius error rho against
//! the left's (the right wheel travels (1 + rho) times what the controller's radius says), and the quantisation
//! errors q_r, q_l (m of travel) of the last encoder reading of each wheel.
//!
//! Why these states. The bias is the gyro's largest error after the standstill's calibration. The scale error is not
//! small against what the encoders resolve: a consumer part's 1 % over the paper path's 2.35 rad of turning is 23 mrad,
//! a hundred times a count's heading quantum, and the path's turns make it observable against the encoders, so it is a
//! state, its prior the part's tolerance. The radius ratio is the encoders' largest systematic error (0.5 % turns 1
//! mrad/s at 0.05 m/s on the paper's robot) and is separable from the gyro's scale: it turns the heading in proportion
//! to the distance driven, the scale error in proportion to the turn, so the straight parts of a path measure one and
//! the turns the other. The track's error scales the turn as the gyro's scale does, and is not separable from it; it is
//! left out (`agv calibrate` measures it). The mean radius is not observable without a position fix. The counts'
//! quantisation is in the state because it is not white: a wheel's travel over a sample is (counts now - counts before)
//! x count travel, so its error e_k - e_(k-1) is correlated with the next sample's (-c^2 / 12), and the odometry's
//! error from quantisation stays bounded (one count) rather than walking. Holding e_(k-1) as a state models that
//! exactly (colored process noise by state augmentation: Simon, "Optimal State Estimation", 7.2).
//!
//! Prediction, from the encoder travels of one sample, corrected by the estimated last quantisation and radius ratio:
//! d_r = (d_m,r + q_r) (1 + rho), d_l = d_m,l + q_l, then (eq. 11, 12) ds = (d_r + d_l) / 2,
//! dtheta = (d_r - d_l) / (2 b_half) on the midpoint heading theta_m = theta + dtheta / 2:
//!   x += ds cos theta_m,  y += ds sin theta_m,  theta += dtheta,  b += (random walk),  q := 0 (a new reading).
//! Each wheel's true travel is d_m - e_k + e_(k-1) + w: e_k the new reading's quantisation (variance c^2 / 12, c
//! one count's travel) and w the slip of the contact against the wheel (variance `encoder_noise` |d| m^2,
//! Chong and Kleeman, ICRA 1997).
//!
//! Correction, by the gyro's angle over the sample: z = (1 + eps) (theta_k+1 - theta_k) + b Ts + n, n of variance
//! N^2 Ts (N the angle random walk, rad/sqrt(s)) plus the quantisation of the words summed over the sample. It
//! measures the heading's change, not the heading, so the heading before the prediction is cloned into the
//! state for the update and dropped after it (stochastic cloning: Roumeliotis and Burdick, ICRA 2002), which
//! keeps the update the plain Kalman one. The covariance update is Joseph's form.
//!
//! Slip gating: the innovation's NIS is chi-square with one degree of freedom when the encoders and the gyro
//! agree with the model. A sample whose NIS passes `slip_gate` (6.63 is its 99 % point) is taken as slip: the
//! slip noise of that sample is inflated until the NIS is 1, so that the gyro carries the heading, and the
//! sample is flagged.

pub mod fix;

use agv_core::kinematics::DriveGeometry;
use agv_core::kinematics::WheelSpeeds;
use agv_core::pose::Pose;
use nalgebra::{SMatrix, SVector};

/// The number of states.
pub const STATES: usize = 10;
/// The covariance of the state (x m, y m, theta rad, b rad/s, eps, rho, q_r m, q_l m, kappa, lambda),
/// row-major.
pub type Covariance = [[f64; STATES]; STATES];
/// Indices of the state.
pub const X: usize = 0;
/// Index of y.
pub const Y: usize = 1;
/// Index of theta.
pub const THETA: usize = 2;
/// Index of the gyro bias b.
pub const BIAS: usize = 3;
/// Index of the gyro scale error eps.
pub const SCALE: usize = 4;
/// Index of the right wheel's radius error rho against the left's.
pub const RADIUS_RATIO: usize = 5;
/// Index of the right wheel's last quantisation error.
pub const QUANTISATION_RIGHT: usize = 6;
/// Index of the left wheel's last quantisation error.
pub const QUANTISATION_LEFT: usize = 7;
/// Index of the turn's scale error kappa: the chassis turns (1 + kappa) times what the encoders' difference says.
pub const TURN_SCALE: usize = 8;
/// Index of the travel's scale error lambda: C travels (1 + lambda) times the encoders' mean travel.
pub const TRAVEL_SCALE: usize = 9;
/// The cloned heading's index in the update's augmented state.
const CLONE: usize = STATES;

type Full = SMatrix<f64, STATES, STATES>;
type Augmented = SMatrix<f64, { STATES + 1 }, { STATES + 1 }>;

/// The filter's noise settings, each with its source in [`crate::params::ControllerParams`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EkfNoise {
    /// Slip: variance of a wheel's ground travel against its encoder's, per metre travelled (m^2 per m).
    pub encoder_noise: f64,
    /// Along-track slip common to both wheels: variance of C's travel per metre (m^2 per m).
    pub along_slip_noise: f64,
    /// Lateral slip: variance of C's sideways travel per metre (m^2 per m).
    pub lateral_slip_noise: f64,
    /// One encoder count's travel c (m): its reading's quantisation has variance c^2 / 12.
    pub count_travel: f64,
    /// Gyro angle random walk N (rad/s/sqrt(Hz), rad/sqrt(s)).
    pub gyro_noise_density: f64,
    /// One gyro word's angle (rad): each word summed over the sample adds word^2 / 12.
    pub gyro_word_angle: f64,
    /// Gyro words summed over a sample.
    pub gyro_words_per_sample: f64,
    /// Bias random walk (rad/s/sqrt(s)).
    pub bias_random_walk: f64,
    /// The turn scale error's random walk, per radian the encoders turn (1/sqrt(rad)).
    pub turn_scale_walk: f64,
    /// Sample time Ts (s).
    pub sample_time: f64,
    /// NIS above which a sample is taken as slip; infinite: no gating.
    pub slip_gate: f64,
}

/// The gyro correction's innovation of one sample: what its consistency is judged by.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Innovation {
    /// z - h(s-): the gyro's angle minus the predicted one (rad).
    pub value: f64,
    /// Its variance S as the filter models it (rad^2), after any slip inflation.
    pub variance: f64,
    /// True when the sample failed the slip gate and its slip noise was inflated.
    #[serde(default)]
    pub slip_gated: bool,
}

impl Innovation {
    /// The normalised innovation squared, value^2 / S: chi-square with 1 degree of freedom, mean 1, when the
    /// filter's model is the sensors' (Bar-Shalom, Li and Kirubarajan, "Estimation with Applications to
    /// Tracking and Navigation", 5.4). `None` before the filter's first correction (no variance yet).
    pub fn nis(&self) -> Option<f64> {
        (self.variance > 0.0).then(|| self.value * self.value / self.variance)
    }
}

/// What the filter holds besides the pose: the gyro's bias and scale error, the last quantisation errors and
/// the covariance of the whole state.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FilterState {
    /// Gyro bias b (rad/s).
    pub bias: f64,
    /// Gyro scale error eps (fraction).
    pub scale: f64,
    /// The right wheel's radius error against the left's, rho (fraction).
    #[serde(default)]
    pub radius_ratio: f64,
    /// The turn's scale error kappa (fraction): the chassis turns (1 + kappa) times the encoders' turn.
    #[serde(default)]
    pub turn_scale: f64,
    /// The travel's scale error lambda (fraction): C travels (1 + lambda) times the encoders' mean travel.
    #[serde(default)]
    pub travel_scale: f64,
    /// The last readings' quantisation errors (m of travel), right and left.
    pub quantisation: [f64; 2],
    /// Covariance of the state.
    pub covariance: Covariance,
}

impl FilterState {
    /// The filter at the start of the path: the pose known; the bias `bias` (rad/s) known to `bias_variance`
    /// (rad^2/s^2); the scale error unknown to `scale_variance`, the radius ratio to `radius_variance`; the
    /// readings' quantisation to `count_travel`^2 / 12 (m^2).
    pub fn start(bias: f64, bias_variance: f64, priors: Priors, count_travel: f64) -> Self {
        let mut covariance = [[0.0; STATES]; STATES];
        covariance[BIAS][BIAS] = bias_variance;
        covariance[SCALE][SCALE] = priors.scale_variance;
        covariance[RADIUS_RATIO][RADIUS_RATIO] = priors.radius_variance;
        covariance[TURN_SCALE][TURN_SCALE] = priors.turn_scale_variance;
        covariance[TRAVEL_SCALE][TRAVEL_SCALE] = priors.travel_scale_variance;
        covariance[QUANTISATION_RIGHT][QUANTISATION_RIGHT] = count_travel * count_travel / 12.0;
        covariance[QUANTISATION_LEFT][QUANTISATION_LEFT] = count_travel * count_travel / 12.0;
        FilterState {
            bias,
            scale: 0.0,
            radius_ratio: 0.0,
            turn_scale: 0.0,
            travel_scale: 0.0,
            quantisation: [0.0; 2],
            covariance,
        }
    }

    /// Adds a Kalman update's correction (`at`: its entry at a state's index) to the constants the filter
    /// estimates: the bias, the gyro scale, the radius ratio and the turn's and the travel's scale errors.
    fn correct_constants(&mut self, at: impl Fn(usize) -> f64) {
        self.bias += at(BIAS);
        self.scale += at(SCALE);
        self.radius_ratio += at(RADIUS_RATIO);
        self.turn_scale += at(TURN_SCALE);
        self.travel_scale += at(TRAVEL_SCALE);
    }
}

/// The prior variances of the filter's unknown constants, each zero when taken as known.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Priors {
    /// The gyro's scale error eps (fraction^2).
    pub scale_variance: f64,
    /// The radius ratio rho (fraction^2).
    pub radius_variance: f64,
    /// The turn's scale error kappa (fraction^2).
    pub turn_scale_variance: f64,
    /// The travel's scale error lambda (fraction^2).
    pub travel_scale_variance: f64,
}

/// One sample of the filter: `pose` and `filter` advanced by the wheel-angle `increments` (rad) through
/// `geometry`, and corrected by the gyro's angle `gyro_turn` (rad). Returns the correction's innovation.
pub fn step(
    pose: &mut Pose,
    filter: &mut FilterState,
    increments: WheelSpeeds,
    geometry: &DriveGeometry,
    gyro_turn: f64,
    noise: &EkfNoise,
) -> Innovation {
    let measured = [geometry.radius_right * increments.right, geometry.radius_left * increments.left];
    let motion = Motion::predicted(pose.theta, filter, measured, geometry.half_track);
    let (ds, turn, (sin, cos)) = (motion.ds, motion.turn, motion.heading);
    let prior = SMatrix::from_fn(|i, j| filter.covariance[i][j]);
    let transition = transition(&motion);
    let slip = slip_noise(&transition, measured, (sin, cos), noise);
    let other = other_noise(&transition, noise, motion.encoder_turn);
    // The heading before the prediction, cloned: the gyro measures the change.
    let cloned = clone_heading(&prior);
    let a = augment_transition(&transition);
    let predict = |inflation: f64| a * cloned * a.transpose() + augment_noise(&(other + slip * inflation));
    let (mut p, scale) = (predict(1.0), 1.0 + filter.scale);
    let mut h = SVector::<f64, { STATES + 1 }>::zeros();
    h[THETA] = scale;
    h[CLONE] = -scale;
    h[BIAS] = noise.sample_time;
    h[SCALE] = turn;
    let r = noise.gyro_noise_density.powi(2) * noise.sample_time
        + noise.gyro_words_per_sample * noise.gyro_word_angle.powi(2) / 12.0;
    let mut variance = (h.transpose() * p * h)[0] + r;
    let value = gyro_turn - (scale * turn + filter.bias * noise.sample_time);
    // Slip gating: the slip's share of S, inflated until the NIS is 1.
    let slip_share = (h.transpose() * augment_noise(&slip) * h)[0];
    let slip_gated = value * value > noise.slip_gate * variance && slip_share > 0.0;
    if slip_gated {
        let inflation = 1.0 + (value * value - variance) / slip_share;
        p = predict(inflation);
        variance = (h.transpose() * p * h)[0] + r;
    }
    let gain = p * h / variance;
    let correction = gain * value;
    *pose = Pose::new(
        pose.x + ds * cos + correction[X],
        pose.y + ds * sin + correction[Y],
        pose.theta + turn + correction[THETA],
    );
    filter.correct_constants(|i| correction[i]);
    filter.quantisation = [correction[QUANTISATION_RIGHT], correction[QUANTISATION_LEFT]];
    let keep = Augmented::identity() - gain * h.transpose();
    let posterior = keep * p * keep.transpose() + gain * gain.transpose() * r;
    let reduced: Full = posterior.fixed_view::<STATES, STATES>(0, 0).into_owned();
    let symmetric = 0.5 * (reduced + reduced.transpose());
    filter.covariance = std::array::from_fn(|i| std::array::from_fn(|j| symmetric[(i, j)]));
    Innovation { value, variance, slip_gated }
}

/// One sample's motion as the filter predicts it.
struct Motion {
    /// The midpoint heading's (sin, cos).
    heading: (f64, f64),
    /// C's travel (m), (1 + lambda) times the encoders' mean.
    ds: f64,
    /// C's turn (rad), (1 + kappa) times the encoders'.
    turn: f64,
    /// 1 + lambda.
    travel_factor: f64,
    /// The encoders' mean travel (m).
    encoder_travel: f64,
    /// The turn the encoders' difference gives (rad), before the turn scale error.
    encoder_turn: f64,
    /// The turn per metre of the wheels' travel difference, (1 + kappa) / (2 b_half) (rad/m).
    turn_per_travel: f64,
    /// 1 + rho.
    ratio: f64,
    /// The right wheel's measured travel (m).
    right_travel: f64,
}

impl Motion {
    /// The motion from the heading `theta` (rad) by the wheels' `measured` travels (m, right and left), corrected
    /// by the last quantisation, the radius ratio and the turn's and the travel's scale errors of `filter`.
    fn predicted(theta: f64, filter: &FilterState, measured: [f64; 2], half_track: f64) -> Self {
        let ratio = 1.0 + filter.radius_ratio;
        let travel = [(measured[0] + filter.quantisation[0]) * ratio, measured[1] + filter.quantisation[1]];
        let encoder_travel = 0.5 * (travel[0] + travel[1]);
        let encoder_turn = (travel[0] - travel[1]) / (2.0 * half_track);
        let turn = encoder_turn * (1.0 + filter.turn_scale);
        Motion {
            heading: (theta + 0.5 * turn).sin_cos(),
            ds: encoder_travel * (1.0 + filter.travel_scale),
            turn,
            travel_factor: 1.0 + filter.travel_scale,
            encoder_travel,
            encoder_turn,
            turn_per_travel: (1.0 + filter.turn_scale) / (2.0 * half_track),
            ratio,
            right_travel: measured[0],
        }
    }
}

/// The error's transition over a sample: the pose's on heading (F), the pose's on the radius ratio (through
/// the right wheel's measured travel), on the turn scale error (through the encoders' turn) and on the last
/// quantisation errors (the travel they correct, the right's times 1 + rho), bias, scale, ratio and turn scale
/// held, new quantisation errors independent of the old.
fn transition(m: &Motion) -> Full {
    let (sin, cos) = m.heading;
    let g = travel_jacobian((sin, cos), m.ds, m.travel_factor, m.turn_per_travel);
    let mut a = Full::identity();
    a[(X, THETA)] = -m.ds * sin;
    a[(Y, THETA)] = m.ds * cos;
    for (i, row) in g.iter().enumerate() {
        a[(i, RADIUS_RATIO)] = row[0] * m.right_travel;
        a[(i, QUANTISATION_RIGHT)] = row[0] * m.ratio;
        a[(i, QUANTISATION_LEFT)] = row[1];
    }
    // The turn moves x and y through the midpoint heading, by half of it.
    a[(X, TURN_SCALE)] = -0.5 * m.ds * sin * m.encoder_turn;
    a[(Y, TURN_SCALE)] = 0.5 * m.ds * cos * m.encoder_turn;
    a[(THETA, TURN_SCALE)] = m.encoder_turn;
    a[(X, TRAVEL_SCALE)] = m.encoder_travel * cos;
    a[(Y, TRAVEL_SCALE)] = m.encoder_travel * sin;
    a[(QUANTISATION_RIGHT, QUANTISATION_RIGHT)] = 0.0;
    a[(QUANTISATION_LEFT, QUANTISATION_LEFT)] = 0.0;
    a
}

/// d (x, y, theta) / d (right travel, left travel) at the midpoint heading (sin, cos), C's travel `ds` (m)
/// `factor` = 1 + lambda times the wheels' mean, the turn `k` (rad) per metre of travel difference.
fn travel_jacobian((sin, cos): (f64, f64), ds: f64, factor: f64, k: f64) -> [[f64; 2]; 3] {
    // ds = factor (d_r + d_l) / 2, dtheta = k (d_r - d_l); x moves by ds cos(theta + dtheta / 2).
    let (half_cos, half_sin) = (0.5 * factor * cos, 0.5 * factor * sin);
    let dx = [half_cos - 0.5 * ds * sin * k, half_cos + 0.5 * ds * sin * k];
    let dy = [half_sin + 0.5 * ds * cos * k, half_sin - 0.5 * ds * cos * k];
    [dx, dy, [k, -k]]
}

/// The slip's process noise: each wheel's, `encoder_noise` |d| (m^2), through the travel Jacobian, which is
/// the transition's column on that wheel's quantisation; and C's along-track and lateral slip, per metre of
/// the wheels' mean travel, along and across the midpoint heading (sin, cos): they reach x and y only.
fn slip_noise(a: &Full, measured: [f64; 2], (sin, cos): (f64, f64), noise: &EkfNoise) -> Full {
    let mut q = Full::zeros();
    for (wheel, column) in [QUANTISATION_RIGHT, QUANTISATION_LEFT].into_iter().enumerate() {
        let variance = noise.encoder_noise * measured[wheel].abs();
        for i in 0..3 {
            for j in 0..3 {
                q[(i, j)] += a[(i, column)] * variance * a[(j, column)];
            }
        }
    }
    let travel = 0.5 * (measured[0].abs() + measured[1].abs());
    for (direction, per_metre) in [([cos, sin], noise.along_slip_noise), ([-sin, cos], noise.lateral_slip_noise)] {
        for i in 0..2 {
            for j in 0..2 {
                q[(i, j)] += direction[i] * per_metre * travel * direction[j];
            }
        }
    }
    q
}

/// The process noise besides slip: the new readings' quantisation e_k (which enters the pose as -e_k and is
/// the new q state), the bias's random walk and the turn scale's over the encoders' turn `encoder_turn` (rad).
fn other_noise(a: &Full, noise: &EkfNoise, encoder_turn: f64) -> Full {
    let variance = noise.count_travel.powi(2) / 12.0;
    let mut q = Full::zeros();
    for column in [QUANTISATION_RIGHT, QUANTISATION_LEFT] {
        // The pose's error takes -J e_k; the new state is e_k itself.
        let mut v = SVector::<f64, STATES>::zeros();
        for i in 0..3 {
            v[i] = -a[(i, column)];
        }
        v[column] = 1.0;
        q += v * v.transpose() * variance;
    }
    q[(BIAS, BIAS)] += noise.bias_random_walk.powi(2) * noise.sample_time;
    q[(TURN_SCALE, TURN_SCALE)] += noise.turn_scale_walk.powi(2) * encoder_turn.abs();
    q
}

/// The covariance with the heading cloned as a last state.
fn clone_heading(p: &Full) -> Augmented {
    let mut c = Augmented::zeros();
    c.fixed_view_mut::<STATES, STATES>(0, 0).copy_from(p);
    for i in 0..STATES {
        c[(i, CLONE)] = p[(i, THETA)];
        c[(CLONE, i)] = p[(THETA, i)];
    }
    c[(CLONE, CLONE)] = p[(THETA, THETA)];
    c
}

/// The transition with the clone held.
fn augment_transition(a: &Full) -> Augmented {
    let mut t = Augmented::identity();
    t.fixed_view_mut::<STATES, STATES>(0, 0).copy_from(a);
    t
}

/// A process noise with nothing on the clone.
fn augment_noise(q: &Full) -> Augmented {
    let mut t = Augmented::zeros();
    t.fixed_view_mut::<STATES, STATES>(0, 0).copy_from(q);
    t
}

#[cfg(test)]
mod tests;
