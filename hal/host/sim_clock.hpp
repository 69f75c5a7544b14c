// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "hal/clock.hpp"

namespace hal::host {

/// The SITL clock: an integer microsecond count that only the simulator advances (lock-step).
class SimClock {
 public:
  std::uint64_t now_us() const { return now_us_; }
  void advance_us(std::uint64_t dt_us) { now_us_ += dt_us; }

 private:
  std::uint64_t now_us_ = 0;
};
static_assert(hal::Clock<SimClock>);

}  // namespace hal::host
