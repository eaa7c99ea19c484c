//! One controller sample as the closed loop logs it: what the controller computed and what the plant truly did
//! at that instant. A run is a list of them; the metrics, the summary and the trajectory log read them.

use agv_controller::ControlOutput;
use agv_core::counts::Measurements;
use agv_core::Pose;
use agv_plant::physics::GroundTruth;

/// One logged controller sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// What the controller computed.
    pub control: ControlOutput,
    /// The plant's true pose at the sample instant.
    pub truth: Pose,
    /// The physics plant's ground truth at the sample instant.
    pub detail: Option<GroundTruth>,
    /// The readings the controller took at this sample: the encoders', the gyro's, the marker reader's, the
    /// beacon receiver's and the measuring wheels'.
    pub measured: Measurements,
}
