// SPDX-License-Identifier: MIT
#include "shared/control/rate_limits.hpp"

#include <algorithm>

namespace fc {

namespace {
float limit(float v, float lo, float hi) {
  // Comparisons are false for NaN, so a NaN setpoint passes through for the rate loop to reject.
  if (v < lo) return lo;
  if (v > hi) return hi;
  return v;
}
}  // namespace

Eigen::Vector3f clamp_body_rates(const Eigen::Vector3f& sp, const BodyRateLimits& l) {
  return {limit(sp.x(), -l.roll_max, l.roll_max), limit(sp.y(), -l.pitch_max_down, l.pitch_max_up),
          limit(sp.z(), -l.yaw_max, l.yaw_max)};
}

}  // namespace fc
