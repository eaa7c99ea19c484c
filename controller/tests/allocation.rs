//! The per-sample step allocates nothing, marker fixes and beacon ranges included: counted with a global
//! allocator that tallies every allocation.

use agv_alloc_count::{allocations, Counting};
use agv_controller::estimator::Estimator;
use agv_controller::params::GainSchedule;
use agv_controller::profile::SpeedProfile;
use agv_controller::{ControllerParams, SampledController};
use agv_core::counts::EncoderCounts;
use agv_core::counts::Measurements;
use agv_core::marker::{Beacon, BeaconReading, Marker, MarkerReading, MAX_BEACONS};
use agv_core::Pose;

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Without libtest's harness (`harness = false`): the count is the whole process's, and libtest's own thread
/// may allocate while a test runs; once in a clean-clone CI run it added 4 allocations to the count.
fn main() {
    sampling_allocates_nothing_with_any_estimator_and_profile();
    println!("sampling_allocates_nothing_with_any_estimator_and_profile: ok");
}

fn sampling_allocates_nothing_with_any_estimator_and_profile() {
    let estimators = [Estimator::Encoders, Estimator::Gyrodometry, Estimator::Ekf];
    for (estimator, speed_profile) in
        estimators.into_iter().flat_map(|e| [(e, SpeedProfile::Step), (e, SpeedProfile::Limited)])
    {
        // A map of markers, so that the EKF's fixes are counted too: one reading every 2 s.
        let marker_map = (1..=10).map(|id| Marker { id, x: f64::from(id), ..Default::default() }).collect();
        let beacon_map = vec![Beacon { x: 3.0, y: 4.0, height: 2.0 }, Beacon { x: -3.0, y: 4.0, height: 2.0 }];
        let params = ControllerParams {
            estimator,
            speed_profile,
            gain_schedule: GainSchedule::Damping,
            marker_map,
            beacon_map,
            ..Default::default()
        };
        let mut controller = SampledController::new(params).unwrap();
        // The first sample may initialise the shared quadrature table; count from the second.
        controller.sample(EncoderCounts::default());
        let before = allocations();
        let (mut fixes, mut ranges_taken) = (0, 0);
        // Through the standstill (5 s) and well onto the path.
        for k in 1..600 {
            let encoders = EncoderCounts { left: 30 * k, right: 31 * k };
            let count = (k / 20) as u32;
            let relative = Pose::new(0.001, 0.0, 0.0);
            let marker = MarkerReading { count, id: count % 10 + 1, relative, captured_at: 0.1 * f64::from(k) - 0.05 };
            let mut ranges = [f64::NAN; MAX_BEACONS];
            ranges[..2].copy_from_slice(&[5.0, 5.5]);
            let beacons = BeaconReading { count: k as u32 / 2, ranges, captured_at: 0.1 * f64::from(k) - 0.05 };
            let out = controller.sample(Measurements { encoders, gyro: 7 * k, marker, beacons, measuring: encoders });
            assert!(out.speed.is_finite() && out.filter.covariance[2][2].is_finite());
            fixes += usize::from(out.fix.read);
            ranges_taken += out.ranges.fused + out.ranges.rejected;
        }
        assert_eq!(allocations() - before, 0, "{estimator:?}, {speed_profile:?}: the sampled step allocated");
        // A new count every 20 samples: the one standing at the path's start (sample 50), then 27 more.
        assert_eq!(fixes, if estimator == Estimator::Ekf { 28 } else { 0 }, "{estimator:?}: readings taken");
        // A new epoch every 2 samples on the path (samples 50 to 599: 275), two ranges each.
        assert_eq!(ranges_taken, if estimator == Estimator::Ekf { 550 } else { 0 }, "{estimator:?}: ranges");
    }
}
