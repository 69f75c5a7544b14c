// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

namespace fc {

/// One line of a recorded failure timeline: at this time after switch-on the chain is in `state`
/// (an index into the FailureTable). Replay applies an entry at the first update at or after it.
struct FailureTimelineEntry {
  std::uint64_t since_on_us = 0;  ///< flight time since the switch turned on, us
  std::uint8_t state = 0;
};

}  // namespace fc
