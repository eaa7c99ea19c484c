//! The comparisons of `agv simulate --compare-*`: one scenario run once per variant, each variant a name (its
//! folder and its label) and what it changes.

use crate::scenario::Scenario;
use agv_controller::estimator::Estimator;
use agv_controller::profile::SpeedProfile;

/// One run of a comparison: its name and what it changes in the scenario.
pub type Variant = (&'static str, fn(&mut Scenario));

/// The three estimators.
pub const ESTIMATORS: [Variant; 3] = [
    ("encoders", |s| s.controller.estimator = Estimator::Encoders),
    ("gyrodometry", |s| s.controller.estimator = Estimator::Gyrodometry),
    ("ekf", |s| s.controller.estimator = Estimator::Ekf),
];

/// The two speed profiles.
pub const PROFILES: [Variant; 2] = [
    ("step", |s| s.controller.speed_profile = SpeedProfile::Step),
    ("limited", |s| s.controller.speed_profile = SpeedProfile::Limited),
];

/// Dead reckoning against absolute fixes: the encoders alone, the EKF without the scenario's markers and
/// beacons, the EKF with the beacons alone and with the markers alone.
pub const FIXES: [Variant; 4] = [
    ("encoders", |s| {
        s.controller.estimator = Estimator::Encoders;
        without_markers(s);
        s.beacons.clear();
    }),
    ("ekf", |s| {
        s.controller.estimator = Estimator::Ekf;
        without_markers(s);
        s.beacons.clear();
    }),
    ("ekf_beacons", |s| {
        s.controller.estimator = Estimator::Ekf;
        without_markers(s);
    }),
    ("ekf_markers", |s| {
        s.controller.estimator = Estimator::Ekf;
        s.beacons.clear();
    }),
];

fn without_markers(s: &mut Scenario) {
    s.markers.clear();
    s.marker_grid = None;
}
