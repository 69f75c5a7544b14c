// SPDX-License-Identifier: MIT
#include "shared/control/rate_limits.hpp"

#include <algorithm>

namespace fc {

namespace {
constexpr float kNoLimitBelow = 0.01F;  // rad/s

float limit(float v, float lo, float hi) {
  // Comparisons are false for NaN, so a NaN setpoint passes through for the rate loop to reject.
  if (v < lo) return lo;
  if (v > hi) return hi;
  return v;
}

float symmetric(float v, float max) {
  return max > kNoLimitBelow ? limit(v, -max, max) : v;
}
}  // namespace

Eigen::Vector3f clamp_body_rates(const Eigen::Vector3f& sp, const BodyRateLimits& l) {
  float q = sp.y();
  if (l.pitch_max_up > kNoLimitBelow && q > l.pitch_max_up) q = l.pitch_max_up;
  if (l.pitch_max_down > kNoLimitBelow && q < -l.pitch_max_down) q = -l.pitch_max_down;
  return {symmetric(sp.x(), l.roll_max), q, symmetric(sp.z(), l.yaw_max)};
}

}  // namespace fc
