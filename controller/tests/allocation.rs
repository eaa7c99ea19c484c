//! The per-sample step allocates nothing, marker fixes included: counted with a global allocator that tallies every allocation.

use agv_alloc_count::{allocations, Counting};
use agv_controller::estimator::Estimator;
use agv_controller::params::GainSchedule;
use agv_controller::profile::SpeedProfile;
use agv_controller::{ControllerParams, SampledController};
use agv_core::counts::EncoderCounts;
use agv_core::counts::Measurements;
use agv_core::marker::{Marker, MarkerReading};
use agv_core::Pose;

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn sampling_allocates_nothing_with_any_estimator_and_profile() {
    let estimators = [Estimator::Encoders, Estimator::Gyrodometry, Estimator::Ekf];
    for (estimator, speed_profile) in
        estimators.into_iter().flat_map(|e| [(e, SpeedProfile::Step), (e, SpeedProfile::Limited)])
    {
        // A map of markers, so that the EKF's fixes are counted too: one reading every 2 s.
        let marker_map = (1..=10).map(|id| Marker { id, x: f64::from(id), ..Default::default() }).collect();
        let params = ControllerParams {
            estimator,
            speed_profile,
            gain_schedule: GainSchedule::Damping,
            marker_map,
            ..Default::default()
        };
        let mut controller = SampledController::new(params).unwrap();
        // The first sample may initialise the shared quadrature table; count from the second.
        controller.sample(EncoderCounts::default());
        let before = allocations();
        let mut fixes = 0;
        // Through the standstill (5 s) and well onto the path.
        for k in 1..600 {
            let encoders = EncoderCounts { left: 30 * k, right: 31 * k };
            let count = (k / 20) as u32;
            let relative = Pose::new(0.001, 0.0, 0.0);
            let marker = MarkerReading { count, id: count % 10 + 1, relative, captured_at: 0.1 * f64::from(k) - 0.05 };
            let out = controller.sample(Measurements { encoders, gyro: 7 * k, marker });
            assert!(out.speed.is_finite() && out.covariance[2][2].is_finite());
            fixes += usize::from(out.fix.read);
        }
        assert_eq!(allocations() - before, 0, "{estimator:?}, {speed_profile:?}: the sampled step allocated");
        // A new count every 20 samples: the one standing at the path's start (sample 50), then 27 more.
        assert_eq!(fixes, if estimator == Estimator::Ekf { 28 } else { 0 }, "{estimator:?}: readings taken");
    }
}
