// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "hal/cortex_m7/mmio.hpp"
#include "hal/cycle_counter.hpp"
#include "hal/mps2/an500_memory_map.hpp"

namespace hal::mps2 {

/// Cost counter on a CMSDK APB timer left free-running from 0xFFFF'FFFF at the 25 MHz peripheral
/// clock. Under `-icount shift=0` one count is kNsPerTick instructions, as for SysTick, but a read
/// is one load instead of SysTick's interrupt-safe pair of (millisecond count, VAL): the perf
/// counters read it twice per timed task, so its own cost stays out of the budgets.
class CmsdkTimerCounter {
 public:
  explicit constexpr CmsdkTimerCounter(std::uintptr_t base) : base_(base) {}

  void start() const {
    reg(kCtrl).write(0);
    reg(kReload).write(
        0xFFFF'FFFFU);  // a period of 2^32 counts: differences stay exact modulo 2^32
    reg(kValue).write(0xFFFF'FFFFU);
    reg(kCtrl).write(kEnable);  // no interrupt, internal clock
  }

  /// Instructions retired under -icount shift=0 (resolution kNsPerTick), wraps at 2^32. The
  /// timer counts down; the product stays exact modulo 2^32, so differences are right.
  std::uint32_t count() const { return ~reg(kValue).read() * an500::kNsPerTick; }

 private:
  static constexpr std::uintptr_t kCtrl = 0x00;
  static constexpr std::uintptr_t kValue = 0x04;
  static constexpr std::uintptr_t kReload = 0x08;
  static constexpr std::uint32_t kEnable = 1U << 0;

  constexpr mmio::Reg32At reg(std::uintptr_t offset) const { return mmio::reg_at(base_, offset); }
  std::uintptr_t base_;
};
static_assert(hal::CycleCounter<CmsdkTimerCounter>);

}  // namespace hal::mps2
