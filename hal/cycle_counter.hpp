// SPDX-License-Identifier: MIT
#pragma once
#include <concepts>
#include <cstdint>

namespace hal {

/// Free-running cost counter for performance counters: CPU cycles (DWT CYCCNT on Pixhawk 4),
/// retired instructions (QEMU -icount), or host nanoseconds. Wraps modulo 2^32.
template <class T>
concept CycleCounter = requires(const T& c) {
  { c.count() } -> std::same_as<std::uint32_t>;
};

}  // namespace hal
