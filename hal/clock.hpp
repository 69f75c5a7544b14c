// SPDX-License-Identifier: MIT
#pragma once
#include <concepts>
#include <cstdint>

namespace hal {

/// Monotonic time source. Boards: SysTick/timer since boot. SITL: an integer tick the simulator
/// advances.
template <class T>
concept Clock = requires(const T& c) {
  { c.now_us() } -> std::same_as<std::uint64_t>;  ///< microseconds since start, never decreasing
};

}  // namespace hal
