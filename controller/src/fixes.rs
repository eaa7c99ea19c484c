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

/// The fix from the marker reader's `reading` at `time` (s), if it is new; `before` is the estimate before
/// this sample's prediction. A reading of an id not on the map, too old, or not finite is rejected.
pub fn marker(
    params: &ControllerParams,
    state: &mut ControllerState,
    reading: &MarkerReading,
    (time, before): (f64, &Pose),
) -> FixOutcome {
    if !is_new(&mut state.gyro.marker_count, reading.count) {
        return FixOutcome::default();
    }
    let age = time - reading.captured_at;
    let marker = params.marker_map.iter().find(|m| m.id == reading.id);
    let (Some(marker), true) = (marker, (0.0..=MAX_FIX_AGE).contains(&age) && reading.relative.is_finite()) else {
        return FixOutcome::rejected(f64::NAN);
    };
    let since = motion_since(before, &state.odometry.pose, age / params.sample_time);
    let measured = marker.reader_pose(&reading.relative).compose(&since);
    let (pose, filter) = (&mut state.odometry.pose, &mut state.gyro.filter);
    // A second rejection in a row is the filter's overconfidence: fused with its pose uncertainty inflated.
    let outcome = if state.gyro.rejected_in_a_row >= 1 {
        fuse_inflated(pose, filter, &measured, &params.fix_noise())
    } else {
        fuse(pose, filter, &measured, &params.fix_noise())
    };
    state.gyro.rejected_in_a_row = if outcome.fused { 0 } else { state.gyro.rejected_in_a_row + 1 };
    outcome
}

/// The range updates from the beacon receiver's `reading` at `time` (s), if it is new: one range at a time,
/// each from the estimate moved back to the epoch. An epoch too old is rejected whole.
pub fn ranges(
    params: &ControllerParams,
    state: &mut ControllerState,
    reading: &BeaconReading,
    (time, before): (f64, &Pose),
) -> RangeOutcome {
    if !is_new(&mut state.gyro.beacon_count, reading.count) {
        return RangeOutcome::default();
    }
    let mut outcome = RangeOutcome { read: true, ..RangeOutcome::default() };
    let age = time - reading.captured_at;
    if !(0.0..=MAX_FIX_AGE).contains(&age) {
        outcome.rejected = reading.ranges.iter().filter(|r| r.is_finite()).count() as u32;
        return outcome;
    }
    let since = motion_since(before, &state.odometry.pose, age / params.sample_time);
    let back = Pose::new(-since.x, -since.y, -since.theta);
    for (beacon, range) in params.beacon_map.iter().zip(reading.ranges) {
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
        if fuse_range(&mut state.odometry.pose, &mut state.gyro.filter, one, &params.range_noise()).fused {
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

/// `share` of the motion from `before` to `now`, in `before`'s frame.
fn motion_since(before: &Pose, now: &Pose, share: f64) -> Pose {
    let motion = before.local(now);
    Pose::new(motion.x * share, motion.y * share, motion.theta * share)
}
