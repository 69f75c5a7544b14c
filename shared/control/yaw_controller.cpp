// SPDX-License-Identifier: MIT
#include "shared/control/yaw_controller.hpp"

#include <algorithm>
#include <cmath>

#include "shared/core/sin_cos.hpp"

namespace fc {

namespace {
constexpr float kOneG = 9.80665F;            // m/s^2, PX4 CONSTANTS_ONE_G
constexpr float kInvertedRoll = 1.5707964F;  // 90 deg
constexpr float kMaxCoordRoll = 1.3962634F;  // 80 deg: keeps tan() finite near knife edge
}  // namespace

float YawController::angle_step(float roll_rad, float pitch_rad, float roll_sp_rad,
                                float airspeed_mps, float airspeed_min_mps) {
  if (!(std::isfinite(roll_rad) && std::isfinite(pitch_rad) && std::isfinite(roll_sp_rad) &&
        std::isfinite(airspeed_mps) && std::isfinite(airspeed_min_mps))) {
    return rate_sp_;
  }
  // Inverted: the coordinated-turn relation does not hold, keep the previous setpoint.
  if (std::fabs(roll_rad) < kInvertedRoll) {
    float phi_c = std::clamp(roll_rad, -kMaxCoordRoll, kMaxCoordRoll);
    // Never ask for more turn rate than the commanded bank implies (roll overshoot).
    const float bound = std::fabs(roll_sp_rad);
    phi_c = std::clamp(phi_c, -bound, bound);
    const float v = std::max(airspeed_mps, airspeed_min_mps);
    const SinCos c = sin_cos(phi_c);
    rate_sp_ = v > 0.0F ? c.sin / c.cos * sin_cos(pitch_rad).cos * kOneG / v : 0.0F;
  }
  if (!std::isfinite(rate_sp_)) rate_sp_ = 0.0F;
  return rate_sp_;
}

}  // namespace fc
