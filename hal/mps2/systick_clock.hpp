// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "hal/clock.hpp"
#include "hal/cortex_m7/systick_timebase.hpp"
#include "hal/cycle_counter.hpp"
#include "hal/mps2/an500_memory_map.hpp"

namespace hal::mps2 {

/// SysTick at the processor clock, interrupting every millisecond. Serves as hal::Clock (virtual
/// microseconds) and as hal::CycleCounter: QEMU has no DWT cycle counter, but under
/// `-icount shift=0` every instruction is 1 ns, so elapsed SysTick counts times kNsPerTick is the
/// number of instructions retired, the same on every run.
class SysTickClock {
 public:
  void start() { base_.start(); }
  /// From SysTick_Handler only.
  void on_tick() { base_.on_tick(); }

  std::uint64_t now_us() const { return base_.now_us(); }
  /// Instructions retired under -icount shift=0 (resolution kNsPerTick), wraps at 2^32.
  std::uint32_t count() const {
    return static_cast<std::uint32_t>(base_.ticks() * an500::kNsPerTick);
  }

 private:
  hal::cm7::SysTickTimebase<an500::kCpuClockHz> base_;
};
static_assert(hal::Clock<SysTickClock>);
static_assert(hal::CycleCounter<SysTickClock>);

}  // namespace hal::mps2
