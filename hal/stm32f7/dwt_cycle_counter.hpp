// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "hal/cycle_counter.hpp"
#include "hal/stm32f7/cortex_m7.hpp"

namespace hal::stm32f7 {

/// DWT CYCCNT: CPU cycles at 216 MHz, wraps every 19.9 s.
class DwtCycleCounter {
 public:
  void start() {
    hal::cm7::DEMCR::set_bits(hal::cm7::demcr::TRCENA::kMask);
    hal::cm7::DWT_LAR::write(hal::cm7::kDwtUnlockKey);  // the M7 DWT is locked after reset
    hal::cm7::DWT_CYCCNT::write(0);
    hal::cm7::DWT_CTRL::set_bits(hal::cm7::dwt_ctrl::CYCCNTENA::kMask);
  }
  std::uint32_t count() const { return hal::cm7::DWT_CYCCNT::read(); }
};
static_assert(hal::CycleCounter<DwtCycleCounter>);

}  // namespace hal::stm32f7
