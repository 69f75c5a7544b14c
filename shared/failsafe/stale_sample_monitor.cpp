// SPDX-License-Identifier: MIT
#include "shared/failsafe/stale_sample_monitor.hpp"

#include <cmath>

namespace fc {

bool StaleSampleMonitor::update(std::span<const float, 3> sample) {
  // PX4's counter over the axes in order: an equal axis adds one, a differing one clears it. So
  // the count after a sample is set by its last differing axis: 0 when axis 2 differs, 1 when
  // axis 1 is the last that does, 2 for axis 0, the count + 3 when none does. Tested from axis
  // 2 back, a live sensor (its last axis differs) costs one comparison instead of three, with
  // the same count. The first sample has nothing to compare with (PX4 starts counting on the
  // second): a count of 0, as when every axis differs.
  const auto equal = [&](unsigned k) { return std::fabs(last_[k] - sample[k]) < 1e-6F; };
  if (!started_ || !equal(2)) {
    equal_count_ = 0;
  } else if (!equal(1)) {
    equal_count_ = 1;
  } else if (!equal(0)) {
    equal_count_ = 2;
  } else {
    equal_count_ += 3;
  }
  last_[0] = sample[0];
  last_[1] = sample[1];
  last_[2] = sample[2];
  started_ = true;
  if (equal_count_ > config_.threshold) stale_ = true;
  return stale_;
}

}  // namespace fc
