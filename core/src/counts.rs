//! Encoder counts, as the plant's encoders send them and the odometry reads them.

use crate::wheels::Wheels;

/// Cumulative encoder counts of both wheels (counts; may wrap around i32).
pub type EncoderCounts = Wheels<i32>;
