// SPDX-License-Identifier: MIT
#include "shared/failsafe/stuck_value_monitor.hpp"

#include <algorithm>
#include <cmath>

#include "shared/core/saturating.hpp"

namespace fc {

bool StuckValueMonitor::update(std::uint32_t dt_us, float value, float motion) {
  if (stuck_) return true;
  const bool finite = std::isfinite(value) && std::isfinite(motion);
  if (!started_ || !finite || !(std::fabs(value - ref_) <= config_.band)) {
    started_ = finite;
    ref_ = value;
    motion_lo_ = motion_hi_ = motion;
    window_us_ = 0;
    return false;
  }
  // Saturating: a window of over an hour is as stuck as one of an hour.
  window_us_ = saturating_add(window_us_, dt_us);
  motion_lo_ = std::min(motion_lo_, motion);
  motion_hi_ = std::max(motion_hi_, motion);
  stuck_ = window_us_ >= config_.time_us && motion_hi_ - motion_lo_ >= config_.motion_min;
  return stuck_;
}

}  // namespace fc
