// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "hal/cortex_m7/cortex_m7.hpp"

namespace hal::cm7 {

/// Millisecond time base on the core's SysTick (processor clock, 24-bit down-counter), with
/// sub-millisecond resolution from the counter itself. Shared by the Cortex-M7 boards.
template <std::uint32_t CoreClockHz>
class SysTickTimebase {
 public:
  static constexpr std::uint32_t kTicksPerMs = CoreClockHz / 1000U;
  static_assert(CoreClockHz % 1'000'000U == 0U, "whole counts per microsecond");
  static_assert(kTicksPerMs - 1U <= kSysTickMaxReload, "SysTick reload is 24 bits");

  void start() {
    SYST_CSR::write(0);
    SYST_RVR::write(kTicksPerMs - 1U);
    SYST_CVR::write(0);
    SYST_CSR::write(syst_csr::ENABLE::kMask | syst_csr::TICKINT::kMask |
                    syst_csr::CLKSOURCE::kMask);
  }
  /// From SysTick_Handler only.
  void on_tick() { ms_ = ms_ + 1U; }

  /// Processor clock counts since start(), never decreasing. SysTick counts down from the reload
  /// value to 0; reaching 0 sets the pending bit (ICSR.PENDSTSET) and the next count reloads. So a
  /// sample is (interrupts counted, counter, pending), and a wrap whose interrupt has not run yet
  /// (masked, or latency) is the pending bit:
  ///   elapsed = ms * T + (cvr == 0 ? 0 : T - cvr) + (pending ? T : 0)
  /// (cvr == 0 is the end of a period: with pending set it is the period's last count, without it
  /// the interrupt has already counted that period).
  std::uint64_t ticks() const {
    constexpr std::uint32_t kPendStSet = 1U << 26;         // ICSR
    const std::uint32_t primask = save_and_disable_irq();  // ms_ cannot change while masked
    std::uint32_t cvr = 0;
    bool pending = false;
    for (;;) {
      const bool before = (ICSR::read() & kPendStSet) != 0U;
      cvr = SYST_CVR::read();
      pending = (ICSR::read() & kPendStSet) != 0U;
      if (before == pending) break;  // no wrap between the reads: cvr and pending agree
    }
    const std::uint64_t t =
        ms_ * kTicksPerMs + (cvr == 0U ? 0U : kTicksPerMs - cvr) + (pending ? kTicksPerMs : 0U);
    restore_irq(primask);
    return t;
  }
  std::uint64_t now_us() const { return ticks() / (CoreClockHz / 1'000'000U); }

 private:
  volatile std::uint64_t ms_ = 0;
};

}  // namespace hal::cm7
