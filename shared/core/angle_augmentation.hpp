// SPDX-License-Identifier: MIT
#pragma once

namespace fc {

/// The angle-loop augmentation (RCAC's u_phi, u_theta), rad/s, added to the Euler-rate setpoints
/// before the Euler -> body conversion and the rate limits. One type for the producer
/// (RcacAttitudeAugmentation::angle_step) and the consumer (AttitudeController::angle_step).
struct AngleAugmentation {
  float u_phi = 0.0F;    ///< roll, rad/s, added to the roll Euler-rate setpoint
  float u_theta = 0.0F;  ///< pitch, rad/s, added to the pitch Euler-rate setpoint
};

}  // namespace fc
