//! The per-sample step allocates nothing: counted with a global allocator that tallies every allocation.

use agv_alloc_count::{allocations, Counting};
use agv_controller::estimator::Estimator;
use agv_controller::params::GainSchedule;
use agv_controller::profile::SpeedProfile;
use agv_controller::{ControllerParams, SampledController};
use agv_core::counts::EncoderCounts;
use agv_core::counts::Measurements;

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn sampling_allocates_nothing_with_any_estimator_and_profile() {
    let estimators = [Estimator::Encoders, Estimator::Gyrodometry, Estimator::Ekf];
    for (estimator, speed_profile) in
        estimators.into_iter().flat_map(|e| [(e, SpeedProfile::Step), (e, SpeedProfile::Limited)])
    {
        let params =
            ControllerParams { estimator, speed_profile, gain_schedule: GainSchedule::Damping, ..Default::default() };
        let mut controller = SampledController::new(params).unwrap();
        // The first sample may initialise the shared quadrature table; count from the second.
        controller.sample(EncoderCounts::default());
        let before = allocations();
        // Through the standstill (5 s) and well onto the path.
        for k in 1..600 {
            let encoders = EncoderCounts { left: 30 * k, right: 31 * k };
            let out = controller.sample(Measurements { encoders, gyro: 7 * k });
            assert!(out.speed.is_finite() && out.covariance[2][2].is_finite());
        }
        assert_eq!(allocations() - before, 0, "{estimator:?}, {speed_profile:?}: the sampled step allocated");
    }
}
