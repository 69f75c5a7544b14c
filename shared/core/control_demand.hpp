// SPDX-License-Identifier: MIT
#pragma once

namespace fc {

/// Normalised torque and thrust demands, PX4's actuator_controls group 0 (before the mixer).
struct ControlDemand {
  float roll = 0.0F;      ///< [-1, 1], positive rolls right
  float pitch = 0.0F;     ///< [-1, 1], positive pitches nose up
  float yaw = 0.0F;       ///< [-1, 1], positive yaws nose right
  float throttle = 0.0F;  ///< [0, 1]
};

}  // namespace fc
