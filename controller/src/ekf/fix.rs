//! The absolute fixes: the robot's pose measured against a floor marker of known pose, fused into the filter as
//! a pose update, and the range to an ultrasonic beacon, each behind a chi-square gate.
//!
//! The reader measures its pose (x, y, theta) in the marker's frame; with the map's pose of the marker that is
//! a measurement z of the pose itself, h(s) = (x, y, theta), H = [I_3 0]. Its noise R is the reader's and the
//! map's error, independent per coordinate. The innovation's NIS is chi-square with 3 degrees of freedom when
//! the filter and the reading agree; a fix whose NIS passes `gate` (11.34 is the 99 % point) is taken as an
//! outlier (a misread id, a marker laid wrong) and rejected whole. The update is Joseph's form over the whole
//! state, so the fix also corrects what the pose's error is correlated with: the gyro's bias and scale and the
//! radius ratio.
//!
//! A gate alone can lock a filter out: once it is too sure of a pose that has drifted, every later fix fails
//! the gate and the drift grows. So a second rejected fix in a row is taken as the filter's fault, not the
//! markers' (two misplaced markers in a row are unlikely): it is fused after inflating the pose's covariance
//! until its NIS is 3 ([`fuse_inflated`]).
//!
//! A beacon's range is a scalar measurement of the position, fused the same way one range at a time, behind a
//! chi-square gate with 1 degree of freedom (6.63 is the 99 % point) that rejects a multipath echo.

use super::{FilterState, STATES, THETA, X, Y};
use agv_core::angle::wrap_angle;
use agv_core::marker::Beacon;
use agv_core::pose::Pose;
use nalgebra::{SMatrix, SVector};

/// The fix's noise model and gate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FixNoise {
    /// Standard deviation of each position coordinate measured (m): the reader's and the map's.
    pub position: f64,
    /// Standard deviation of the heading measured (rad).
    pub angle: f64,
    /// NIS above which a fix is rejected.
    pub gate: f64,
}

/// What became of a sample's fix: all false and 0 at a sample without a new reading.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FixOutcome {
    /// True when a new reading reached the controller at this sample.
    pub read: bool,
    /// The innovation's NIS (chi-square with 3 degrees of freedom when consistent); NaN when none was formed.
    pub nis: f64,
    /// True when the fix was fused; false when the gate (or a reading the filter cannot use) rejected it.
    pub fused: bool,
}

/// Fuses the measured pose `measured` (m, m, rad) into `pose` and `filter`, unless the gate rejects it.
pub fn fuse(pose: &mut Pose, filter: &mut FilterState, measured: &Pose, noise: &FixNoise) -> FixOutcome {
    update(pose, filter, &pose_measurement(pose, measured, noise), noise.gate)
}

/// Fuses `measured` as [`fuse`] does, after inflating the filter's uncertainty of the pose until the fix's NIS
/// is 3, its mean: the recovery from an estimate the filter is too sure of. The pose block of the covariance
/// and its cross terms are scaled, P' = D P D with D = diag(a, a, a, 1, ...), a >= 1 found by bisection; a fix
/// that is consistent already (NIS <= 3) is fused as it is.
pub fn fuse_inflated(pose: &mut Pose, filter: &mut FilterState, measured: &Pose, noise: &FixNoise) -> FixOutcome {
    let m = pose_measurement(pose, measured, noise);
    let nis_at = |a: f64| {
        let mut p = SMatrix::<f64, 3, 3>::from_fn(|i, j| filter.covariance[[X, Y, THETA][i]][[X, Y, THETA][j]]);
        p *= a * a;
        (p + m.r).try_inverse().map_or(f64::NAN, |s| (m.innovation.transpose() * s * m.innovation)[0])
    };
    let (mut lo, mut hi) = (1.0_f64, 1e6_f64);
    if nis_at(lo) > INFLATED_NIS && nis_at(hi) <= INFLATED_NIS {
        for _ in 0..60 {
            let mid = (lo * hi).sqrt();
            if nis_at(mid) > INFLATED_NIS {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        for i in 0..STATES {
            for j in 0..STATES {
                let scale = |k: usize| if [X, Y, THETA].contains(&k) { hi } else { 1.0 };
                filter.covariance[i][j] *= scale(i) * scale(j);
            }
        }
    }
    update(pose, filter, &m, noise.gate)
}

/// The NIS an inflated fix is brought to: chi-square(3)'s mean.
const INFLATED_NIS: f64 = 3.0;

/// The pose fix as a measurement: the innovation (the heading's wrapped), H = [I_3 0] and R.
fn pose_measurement(pose: &Pose, measured: &Pose, noise: &FixNoise) -> Measurement<3> {
    let innovation =
        SVector::<f64, 3>::new(measured.x - pose.x, measured.y - pose.y, wrap_angle(measured.theta - pose.theta));
    let r = SMatrix::<f64, 3, 3>::from_diagonal(&SVector::<f64, 3>::new(
        noise.position.powi(2),
        noise.position.powi(2),
        noise.angle.powi(2),
    ));
    let mut h = SMatrix::<f64, 3, STATES>::zeros();
    for (row, state) in [X, Y, THETA].into_iter().enumerate() {
        h[(row, state)] = 1.0;
    }
    Measurement { h, innovation, r }
}

/// The range model of a beacon: its noise and gate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RangeNoise {
    /// Standard deviation of a range (m).
    pub sigma: f64,
    /// NIS (chi-square, 1 degree of freedom) above which a range is rejected: a multipath echo.
    pub gate: f64,
}

/// Fuses the range `range` (m) to `beacon`, measured at the pose `at_capture` (the estimate moved back to the
/// epoch), into `pose` and `filter`, unless the gate rejects it: h = |beacon - position| with the beacon's height,
/// H = ((x - x_b) / h, (y - y_b) / h, 0, ...).
pub fn fuse_range(
    pose: &mut Pose,
    filter: &mut FilterState,
    (beacon, range, at_capture): (&Beacon, f64, &Pose),
    noise: &RangeNoise,
) -> FixOutcome {
    let predicted = beacon.range(at_capture);
    if !(predicted > 1e-6 && range.is_finite()) {
        return FixOutcome::rejected(f64::NAN);
    }
    let mut h = SMatrix::<f64, 1, STATES>::zeros();
    h[(0, X)] = (at_capture.x - beacon.x) / predicted;
    h[(0, Y)] = (at_capture.y - beacon.y) / predicted;
    let innovation = SVector::<f64, 1>::new(range - predicted);
    let r = SMatrix::<f64, 1, 1>::new(noise.sigma * noise.sigma);
    update(pose, filter, &Measurement { h, innovation, r }, noise.gate)
}

/// A linearised measurement of M values: z - h(s) and its Jacobian and noise.
struct Measurement<const M: usize> {
    h: SMatrix<f64, M, STATES>,
    innovation: SVector<f64, M>,
    r: SMatrix<f64, M, M>,
}

/// The Kalman update of `filter` and `pose` by `m`, unless its NIS passes `gate`; Joseph's form.
fn update<const M: usize>(pose: &mut Pose, filter: &mut FilterState, m: &Measurement<M>, gate: f64) -> FixOutcome {
    let p = SMatrix::<f64, STATES, STATES>::from_fn(|i, j| filter.covariance[i][j]);
    let s = m.h * p * m.h.transpose() + m.r;
    let Some(s_inverse) = s.try_inverse() else {
        return FixOutcome::rejected(f64::NAN);
    };
    let nis = (m.innovation.transpose() * s_inverse * m.innovation)[0];
    if nis.is_nan() || nis > gate {
        return FixOutcome::rejected(nis);
    }
    let gain = p * m.h.transpose() * s_inverse;
    let correction = gain * m.innovation;
    *pose = Pose::new(pose.x + correction[X], pose.y + correction[Y], pose.theta + correction[THETA]);
    filter.correct_constants(|i| correction[i]);
    filter.quantisation[0] += correction[super::QUANTISATION_RIGHT];
    filter.quantisation[1] += correction[super::QUANTISATION_LEFT];
    let keep = SMatrix::<f64, STATES, STATES>::identity() - gain * m.h;
    let posterior = keep * p * keep.transpose() + gain * m.r * gain.transpose();
    let symmetric = 0.5 * (posterior + posterior.transpose());
    filter.covariance = std::array::from_fn(|i| std::array::from_fn(|j| symmetric[(i, j)]));
    FixOutcome { read: true, nis, fused: true }
}

/// What became of a sample's beacon epoch: zero at a sample without a new one.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RangeOutcome {
    /// True when a new epoch reached the controller at this sample.
    pub read: bool,
    /// Ranges fused.
    pub fused: u32,
    /// Ranges rejected by the gate (or not usable).
    pub rejected: u32,
}

impl FixOutcome {
    /// A reading that was not fused, with its NIS (NaN when none was formed).
    pub fn rejected(nis: f64) -> Self {
        FixOutcome { read: true, nis, fused: false }
    }

    /// True when a reading came and was not fused.
    pub fn is_rejected(&self) -> bool {
        self.read && !self.fused
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn uncertain(sigma: f64) -> FilterState {
        let mut filter = FilterState::default();
        for i in [X, Y, THETA] {
            filter.covariance[i][i] = sigma * sigma;
        }
        filter
    }

    #[test]
    fn a_fix_pulls_the_pose_by_the_variances_and_shrinks_them() {
        let noise = FixNoise { position: 1e-3, angle: 1e-3, gate: 11.34 };
        let (mut pose, mut filter) = (Pose::new(0.0, 0.0, 0.0), uncertain(1e-3));
        let outcome = fuse(&mut pose, &mut filter, &Pose::new(2e-3, 0.0, 0.0), &noise);
        // Equal variances: halfway, and the variance halves. NIS = (2e-3)^2 / 2e-6 = 2.
        assert!(outcome.fused && (outcome.nis - 2.0).abs() < 1e-9, "{outcome:?}");
        assert!((pose.x - 1e-3).abs() < 1e-12 && pose.y.abs() < 1e-15, "{pose:?}");
        assert!((filter.covariance[X][X] - 0.5e-6).abs() < 1e-15);
    }

    #[test]
    fn the_gate_rejects_an_outlier_and_leaves_the_filter_as_it_was() {
        let noise = FixNoise { position: 1e-3, angle: 1e-3, gate: 11.34 };
        let (mut pose, mut filter) = (Pose::new(0.0, 0.0, 0.0), uncertain(1e-3));
        let before = (pose, filter);
        let outcome = fuse(&mut pose, &mut filter, &Pose::new(0.05, 0.0, 0.0), &noise);
        assert!(!outcome.fused && outcome.nis > 1000.0, "{outcome:?}");
        assert_eq!((pose, filter), before);
        // A NaN reading is no fix either.
        let outcome = fuse(&mut pose, &mut filter, &Pose::new(f64::NAN, 0.0, 0.0), &noise);
        assert!(!outcome.fused);
        assert_eq!((pose, filter), before);
    }

    #[test]
    fn a_range_pulls_the_position_along_the_line_of_sight_and_the_gate_rejects_an_echo() {
        let noise = RangeNoise { sigma: 1e-3, gate: 6.63 };
        let beacon = Beacon { x: 3.0, y: 4.0, height: 0.0 };
        let (mut pose, mut filter) = (Pose::new(0.0, 0.0, 0.0), uncertain(1e-3));
        let at = pose;
        // 2 mm longer than the estimate's 5 m: the position moves 1 mm away from the beacon, along (-0.6, -0.8).
        let outcome = fuse_range(&mut pose, &mut filter, (&beacon, 5.002, &at), &noise);
        assert!(outcome.fused && (outcome.nis - 2.0).abs() < 1e-9, "{outcome:?}");
        assert!((pose.x + 0.6e-3).abs() < 1e-12 && (pose.y + 0.8e-3).abs() < 1e-12, "{pose:?}");
        let before = (pose, filter);
        let echo = fuse_range(&mut pose, &mut filter, (&beacon, 5.3, &at), &noise);
        assert!(!echo.fused && echo.nis > 1000.0);
        assert_eq!((pose, filter), before);
    }

    #[test]
    fn an_inflated_fix_is_taken_at_the_mean_nis_and_moves_the_pose_most_of_the_way() {
        let noise = FixNoise { position: 1e-3, angle: 1e-3, gate: 11.34 };
        let (mut pose, mut filter) = (Pose::new(0.0, 0.0, 0.0), uncertain(1e-3));
        // 5 cm off: NIS 1250 at the filter's covariance, rejected by fuse; taken after inflation.
        let outcome = fuse_inflated(&mut pose, &mut filter, &Pose::new(0.05, 0.0, 0.0), &noise);
        assert!(outcome.fused && (outcome.nis - 3.0).abs() < 1e-6, "{outcome:?}");
        assert!(pose.x > 0.049 && pose.x < 0.05, "{pose:?}");
        // A fix within its mean already is fused as it is.
        let (mut a, mut fa) = (Pose::new(0.0, 0.0, 0.0), uncertain(1e-3));
        let (mut b, mut fb) = (a, fa);
        fuse(&mut a, &mut fa, &Pose::new(1e-3, 0.0, 0.0), &noise);
        fuse_inflated(&mut b, &mut fb, &Pose::new(1e-3, 0.0, 0.0), &noise);
        assert_eq!((a, fa), (b, fb));
    }

    #[test]
    fn the_heading_innovation_wraps() {
        let noise = FixNoise { position: 1e-3, angle: 1e-3, gate: 11.34 };
        let (mut pose, mut filter) = (Pose::new(0.0, 0.0, std::f64::consts::TAU + 1e-3), uncertain(1e-3));
        let outcome = fuse(&mut pose, &mut filter, &Pose::new(0.0, 0.0, 0.0), &noise);
        assert!(outcome.fused, "{outcome:?}");
        assert!((pose.theta - std::f64::consts::TAU - 0.5e-3).abs() < 1e-12, "{}", pose.theta);
    }
}
