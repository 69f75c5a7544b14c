// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "hal/reset_cause.hpp"
#include "hal/stm32f7/iwdg.hpp"
#include "hal/stm32f7/rcc.hpp"
#include "hal/watchdog.hpp"

namespace hal::stm32f7 {

/// The IWDG (hal::Watchdog): once started it cannot be stopped; the main loop must kick it within
/// TimeoutMs of LSI time. The LSI is 17..47 kHz (RM0410, typically 32): the real timeout is 0.68 to
/// 1.9 times the nominal one, which the caller's margin must cover.
template <std::uint32_t TimeoutMs>
class IndependentWatchdog {
  static constexpr iwdg::Timing kTiming = iwdg::timing_for(TimeoutMs);
  static_assert(kTiming.prescaler_code <= 6U, "watchdog timeout out of range (1 ms .. 32 s)");

 public:
  static constexpr std::uint32_t kTimeoutUs = TimeoutMs * 1000U;

  void start() {
    // Freeze the watchdog while a debugger halts the core (DBGMCU_APB1_FZ.DBG_IWDG_STOP), or
    // every breakpoint would end in a reset.
    mmio::Reg32<0xE004'2008>::set_bits(1U << 12);
    iwdg::KR::write(iwdg::kKeyStart);  // also starts the LSI
    iwdg::KR::write(iwdg::kKeyUnlock);
    iwdg::PR::write(kTiming.prescaler_code);
    iwdg::RLR::write(kTiming.reload);
    // The new values take effect once SR.PVU/RVU clear; kicking meanwhile is harmless.
    iwdg::KR::write(iwdg::kKeyReload);
  }
  void kick() { iwdg::KR::write(iwdg::kKeyReload); }
};
static_assert(hal::Watchdog<IndependentWatchdog<100>>);

/// Why the MCU started (RCC_CSR), then clears the flags (RMVF) so the next boot sees only its own.
inline ResetCause read_and_clear_reset_cause() {
  const std::uint32_t csr = rcc::CSR::read();
  rcc::CSR::set_bits(rcc::csr::RMVF::kMask);
  return rcc::csr::reset_cause(csr);
}

}  // namespace hal::stm32f7
