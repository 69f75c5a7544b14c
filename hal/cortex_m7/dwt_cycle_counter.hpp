// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "hal/cortex_m7/cortex_m7.hpp"
#include "hal/cycle_counter.hpp"

namespace hal::cm7 {

/// DWT CYCCNT: processor clock cycles, 32 bits (wraps every 19.9 s at the FMUv5's 216 MHz).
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

}  // namespace hal::cm7
