//! The EKF's absolute fixes at a sample: a new floor-marker reading fused as a pose update, a new beacon epoch
//! as range updates (see [`crate::ekf::fix`]). A reading is of the pose at its capture, up to one sample and
//! the sensor's latency before the sample: it is related to the estimate now by the share of this sample's
//! predicted motion since then.

use crate::ekf::fix::{fuse, fuse_inflated, fuse_range, FixOutcome, RangeOutcome};
use crate::params::ControllerParams;
use crate::sampled::ControllerState;
use agv_core::marker::{BeaconReading, MarkerReading};
use agv_core::pose::Pose;

/// Oldest reading (s since its capture) the EKF fuses: an older one is rejected.
pub const MAX_FIX_AGE: f64 = 1.0;

/// A sample at which the EKF fuses its fixes: the controller's parameters and state, the sample's time (s) and
/// the estimate before this sample's prediction.
pub struct FixSample<'a> {
    /// The controller's parameters: the maps and the fixes' noises.
    pub params: &'a ControllerParams,
    /// The controller's state, whose estimate the fixes correct.
    pub state: &'a mut ControllerState,
    /// The sample's time (s).
    pub time: f64,
    /// The estimate before this sample's prediction.
    pub before: Pose,
}

impl FixSample<'_> {
    /// The share of this sample's predicted motion since a reading's capture at `captured_at` (s), in the frame
    /// of the estimate before the prediction; `None` for a reading older than [`MAX_FIX_AGE`] or from the future.
    fn motion_since(&self, captured_at: f64) -> Option<Pose> {
        let age = self.time - captured_at;
        let motion = self.before.local(&self.state.odometry.pose);
        let share = age / self.params.sample_time;
        (0.0..=MAX_FIX_AGE).contains(&age).then(|| Pose::new(motion.x * share, motion.y * share, motion.theta * share))
    }
}

/// The fix from the marker reader's `reading`, if it is new. A reading of an id not on the map, too old, or not
/// finite is rejected.
pub fn marker(at: &mut FixSample, reading: &MarkerReading) -> FixOutcome {
    if !is_new(&mut at.state.gyro.marker_count, reading.count) {
        return FixOutcome::default();
    }
    let marker = at.params.marker_map.iter().find(|m| m.id == reading.id);
    let since = at.motion_since(reading.captured_at);
    let (Some(marker), Some(since), true) = (marker, since, reading.relative.is_finite()) else {
        return FixOutcome::rejected(f64::NAN);
    };
    let measured = marker.reader_pose(&reading.relative).compose(&since);
    let (state, noise) = (&mut *at.state, at.params.fix_noise());
    let (pose, filter) = (&mut state.odometry.pose, &mut state.gyro.filter);
    // A second rejection in a row is the filter's overconfidence: fused with its pose uncertainty inflated.
    let outcome = if state.gyro.rejected_in_a_row >= 1 {
        fuse_inflated(pose, filter, &measured, &noise)
    } else {
        fuse(pose, filter, &measured, &noise)
    };
    state.gyro.rejected_in_a_row = if outcome.fused { 0 } else { state.gyro.rejected_in_a_row + 1 };
    outcome
}

/// The range updates from the beacon receiver's `reading`, if it is new: one range at a time, each from the
/// estimate moved back to the epoch. An epoch too old is rejected whole.
pub fn ranges(at: &mut FixSample, reading: &BeaconReading) -> RangeOutcome {
    if !is_new(&mut at.state.gyro.beacon_count, reading.count) {
        return RangeOutcome::default();
    }
    let mut outcome = RangeOutcome { read: true, ..RangeOutcome::default() };
    let Some(since) = at.motion_since(reading.captured_at) else {
        outcome.rejected = reading.ranges.iter().filter(|r| r.is_finite()).count() as u32;
        return outcome;
    };
    let back = Pose::new(-since.x, -since.y, -since.theta);
    let state = &mut *at.state;
    for (beacon, range) in at.params.beacon_map.iter().zip(reading.ranges) {
        if range.is_nan() {
            continue;
        }
        // A negative range is no echo the gate should weigh: a broken reading, refused outright.
        if range < 0.0 {
            outcome.rejected += 1;
            continue;
        }
        let at_capture = state.odometry.pose.compose(&back);
        let one = (beacon, range, &at_capture);
        if fuse_range(&mut state.odometry.pose, &mut state.gyro.filter, one, &at.params.range_noise()).fused {
            outcome.fused += 1;
        } else {
            outcome.rejected += 1;
        }
    }
    outcome
}

/// True when the sensor's `count` differs from the one taken last, `taken`, which it then becomes.
fn is_new(taken: &mut u32, count: u32) -> bool {
    let new = *taken != count;
    *taken = count;
    new
}
