// SPDX-License-Identifier: MIT
#include "shared/failsafe/stale_sample_monitor.hpp"

#include <cmath>

namespace fc {

bool StaleSampleMonitor::update(std::span<const float, 3> sample) {
  for (unsigned k = 0; k < 3; ++k) {
    // The first sample has nothing to compare with (PX4 starts counting on the second).
    if (started_ && std::fabs(last_[k] - sample[k]) < 1e-6F) {
      ++equal_count_;
    } else {
      equal_count_ = 0;
    }
    last_[k] = sample[k];
  }
  started_ = true;
  if (equal_count_ > config_.threshold) stale_ = true;
  return stale_;
}

}  // namespace fc
