// SPDX-License-Identifier: MIT
#include "shared/failsafe/gate_rejection_monitor.hpp"

#include "shared/core/saturating.hpp"

namespace fc {

bool GateRejectionMonitor::update(std::uint32_t dt_us, std::uint32_t fused,
                                  std::uint32_t rejected) {
  if (failed_) return true;
  if (!started_ || fused < fused_ || rejected < rejected_) {
    started_ = true;
    fused_ = fused;
    rejected_ = rejected;
    unfused_us_ = 0;
    rejected_since_fused_ = 0;
    return false;
  }
  if (fused != fused_) {
    unfused_us_ = 0;
    rejected_since_fused_ = 0;
  } else {
    unfused_us_ = saturating_add(unfused_us_, dt_us);
    rejected_since_fused_ = saturating_add(rejected_since_fused_, rejected - rejected_);
  }
  fused_ = fused;
  rejected_ = rejected;
  failed_ = unfused_us_ >= config_.time_us && rejected_since_fused_ >= config_.min_rejections;
  return failed_;
}

}  // namespace fc
