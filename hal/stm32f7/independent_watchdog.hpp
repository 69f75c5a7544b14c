// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "hal/stm32f7/iwdg.hpp"

namespace hal::stm32f7 {

/// The IWDG: once started it cannot be stopped; the main loop must kick it within the timeout.
class IndependentWatchdog {
 public:
  template <std::uint32_t TimeoutMs>
  void start() {
    constexpr iwdg::Timing t = iwdg::timing_for(TimeoutMs);
    // Freeze the watchdog while a debugger halts the core (DBGMCU_APB1_FZ.DBG_IWDG_STOP), or
    // every breakpoint would end in a reset.
    mmio::Reg32<0xE004'2008>::set_bits(1U << 12);
    static_assert(t.prescaler_code <= 6U, "watchdog timeout out of range (1 ms .. 32 s)");
    iwdg::KR::write(iwdg::kKeyStart);  // also starts the LSI
    iwdg::KR::write(iwdg::kKeyUnlock);
    iwdg::PR::write(t.prescaler_code);
    iwdg::RLR::write(t.reload);
    // The new values take effect once SR.PVU/RVU clear; kicking meanwhile is harmless.
    iwdg::KR::write(iwdg::kKeyReload);
  }
  void kick() { iwdg::KR::write(iwdg::kKeyReload); }
};

}  // namespace hal::stm32f7
