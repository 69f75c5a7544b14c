// SPDX-License-Identifier: MIT
#include "shared/failsafe/baro_drift_monitor.hpp"

#include <cmath>

#include "shared/core/saturating.hpp"

namespace fc {

float BaroDriftConfig::limit_m() const {
  return gate * std::sqrt(baro_noise_m * baro_noise_m + gps_noise_m * gps_noise_m);
}

bool BaroDriftMonitor::update(std::uint32_t dt_us, float baro_alt_m, float gps_height_m) {
  if (failed_) return true;
  const float diff = baro_alt_m - gps_height_m;
  if (!std::isfinite(diff)) {
    over_ = false;
    over_us_ = 0;
    return false;
  }
  if (!started_) {
    started_ = true;
    offset_m_ = diff;
    residual_m_ = 0.0F;
    return false;
  }
  residual_m_ = diff - offset_m_;
  const float dt_s = static_cast<float>(dt_us) * 1e-6F;
  offset_m_ += residual_m_ * (dt_s / (config_.offset_tau_s + dt_s));
  // The window opens at the first sample over the limit.
  const bool over = std::abs(residual_m_) > config_.limit_m();
  if (!over) {
    over_us_ = 0;
  } else if (over_) {
    over_us_ = saturating_add(over_us_, dt_us);
  }
  over_ = over;
  failed_ = over_ && over_us_ >= config_.time_us;
  return failed_;
}

}  // namespace fc
