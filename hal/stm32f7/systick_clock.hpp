// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "hal/clock.hpp"
#include "hal/cortex_m7/systick_timebase.hpp"
#include "hal/stm32f7/system_clock.hpp"

namespace hal::stm32f7 {

/// hal::Clock on SysTick at the tree's HCLK, 1 ms interrupt, microsecond resolution.
template <ClockTree kTree>
class SysTickClock {
 public:
  void start() { base_.start(); }
  void on_tick() { base_.on_tick(); }  ///< from SysTick_Handler only
  std::uint64_t now_us() const { return base_.now_us(); }

 private:
  hal::cm7::SysTickTimebase<kTree.hclk_hz()> base_;
};

}  // namespace hal::stm32f7
