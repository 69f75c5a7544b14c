// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "hal/stm32f7/flash.hpp"

namespace hal::stm32f7 {

/// The Pixhawk 4 clock tree (PX4 fmu-v5): 16 MHz HSE crystal -> PLL -> 216 MHz SYSCLK/HCLK,
/// APB1 54 MHz (timers 108 MHz), APB2 108 MHz (timers 216 MHz), PLLQ 48 MHz. Drivers static_assert
/// their baud rates and timer resolutions against these constants.
struct SystemClock {
  static constexpr std::uint32_t kHseHz = 16'000'000;
  static constexpr std::uint32_t kPllM = 8;
  static constexpr std::uint32_t kPllN = 216;
  static constexpr std::uint32_t kPllP = 2;
  static constexpr std::uint32_t kPllQ = 9;
  static constexpr std::uint32_t kAhbDiv = 1;
  static constexpr std::uint32_t kApb1Div = 4;
  static constexpr std::uint32_t kApb2Div = 2;

  static constexpr std::uint32_t kVcoInHz = kHseHz / kPllM;
  static constexpr std::uint32_t kVcoOutHz = kVcoInHz * kPllN;
  static constexpr std::uint32_t kSysclkHz = kVcoOutHz / kPllP;
  static constexpr std::uint32_t kPll48Hz = kVcoOutHz / kPllQ;
  static constexpr std::uint32_t kHclkHz = kSysclkHz / kAhbDiv;
  static constexpr std::uint32_t kApb1Hz = kHclkHz / kApb1Div;
  static constexpr std::uint32_t kApb2Hz = kHclkHz / kApb2Div;
  /// Timers run at twice their APB clock when the APB prescaler is not 1 (TIMPRE = 0).
  static constexpr std::uint32_t kApb1TimerHz = kApb1Div == 1 ? kApb1Hz : 2U * kApb1Hz;
  static constexpr std::uint32_t kApb2TimerHz = kApb2Div == 1 ? kApb2Hz : 2U * kApb2Hz;
  static constexpr std::uint32_t kFlashWaitStates = flash::wait_states(kHclkHz);
  /// Over-drive is required above 180 MHz (RM0410 5.1.4).
  static constexpr bool kOverDrive = kHclkHz > 180'000'000U;

  // RM0410 limits (section 5.3.2 and the datasheet).
  static_assert(kPllM >= 2 && kPllM <= 63);
  static_assert(kPllN >= 50 && kPllN <= 432);
  static_assert(kPllP == 2 || kPllP == 4 || kPllP == 6 || kPllP == 8);
  static_assert(kPllQ >= 2 && kPllQ <= 15);
  static_assert(kVcoInHz >= 1'000'000 && kVcoInHz <= 2'000'000, "VCO input 1..2 MHz");
  static_assert(kVcoOutHz >= 100'000'000 && kVcoOutHz <= 432'000'000, "VCO output 100..432 MHz");
  static_assert(kSysclkHz == 216'000'000, "PX4 fmu-v5 runs at 216 MHz");
  static_assert(kPll48Hz == 48'000'000, "USB needs exactly 48 MHz");
  static_assert(kApb1Hz <= 54'000'000 && kApb2Hz <= 108'000'000, "APB limits");
  static_assert(kApb1TimerHz == 108'000'000 && kApb2TimerHz == 216'000'000);
  static_assert(kFlashWaitStates == 7, "7 wait states at 216 MHz, 2.7-3.6 V");
};

/// What went wrong while switching clocks; the board stays on the 16 MHz HSI and reports it.
enum class ClockError : std::uint8_t {
  None,
  HseTimeout,
  PllTimeout,
  OverDriveTimeout,
  FlashLatency,
  SwitchTimeout
};

/// HSE -> PLL -> over-drive -> flash wait states -> bus prescalers -> switch SYSCLK to the PLL.
/// Run once, early (before any baud rate or timer is set up).
ClockError configure_system_clock();

}  // namespace hal::stm32f7
