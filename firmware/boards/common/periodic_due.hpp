// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

namespace fw {

/// "Every period" on one monotonic time base: due one period after the first call, then on the
/// same grid (first + k * period), so a lock-stepped flight reports at the same simulated times on
/// every run. After a gap of more than a period it is due once and restarts from then.
class PeriodicDue {
 public:
  explicit constexpr PeriodicDue(std::uint64_t period_us) : period_us_(period_us) {}

  bool due(std::uint64_t now_us) {
    if (!started_) {
      started_ = true;
      next_us_ = now_us + period_us_;
      return false;
    }
    if (now_us < next_us_) return false;
    next_us_ = now_us - next_us_ >= period_us_ ? now_us + period_us_ : next_us_ + period_us_;
    return true;
  }

 private:
  std::uint64_t period_us_;
  std::uint64_t next_us_ = 0;
  bool started_ = false;
};

}  // namespace fw
