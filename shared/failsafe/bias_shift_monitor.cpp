// SPDX-License-Identifier: MIT
#include "shared/failsafe/bias_shift_monitor.hpp"

#include <cmath>

namespace fc {

float BiasShiftMonitor::weight(std::uint32_t dt_us) const {
  if (config_.tau_us == 0 || dt_us >= config_.tau_us) return 1.0F;
  return static_cast<float>(dt_us) / static_cast<float>(config_.tau_us);
}

bool BiasShiftMonitor::update(std::uint32_t dt_us, std::span<const float, 3> estimate) {
  if (shifted_) return true;
  for (unsigned k = 0; k < 3; ++k) {
    if (!std::isfinite(estimate[k])) {
      started_ = false;
      return false;
    }
  }
  if (!started_) {
    for (unsigned k = 0; k < 3; ++k) ref_[k] = estimate[k];
    started_ = true;
    return false;
  }
  const float a = weight(dt_us);
  for (unsigned k = 0; k < 3; ++k) {
    ref_[k] += a * (estimate[k] - ref_[k]);
    if (std::fabs(estimate[k] - ref_[k]) > config_.threshold) shifted_ = true;
  }
  return shifted_;
}

}  // namespace fc
