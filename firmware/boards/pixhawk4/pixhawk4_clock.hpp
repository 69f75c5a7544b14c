// SPDX-License-Identifier: MIT
#pragma once
#include "hal/stm32f7/system_clock.hpp"

namespace fw::pixhawk4 {

/// The Pixhawk 4 clock tree (PX4 fmu-v5): 16 MHz HSE crystal -> PLL -> 216 MHz SYSCLK/HCLK,
/// APB1 54 MHz (timers 108 MHz), APB2 108 MHz (timers 216 MHz), PLLQ 48 MHz. The board's baud
/// rates and timer resolutions are static_asserted against it.
inline constexpr hal::stm32f7::ClockTree kClockTree{
    .hse_hz = 16'000'000,
    .pll_m = 8,
    .pll_n = 216,
    .pll_p = 2,
    .pll_q = 9,
    .ahb_div = 1,
    .apb1_div = 4,
    .apb2_div = 2,
};

static_assert(hal::stm32f7::within_limits(kClockTree));
static_assert(kClockTree.sysclk_hz() == 216'000'000, "PX4 fmu-v5 runs at 216 MHz");
static_assert(kClockTree.pll48_hz() == 48'000'000, "USB needs exactly 48 MHz");
static_assert(kClockTree.apb1_timer_hz() == 108'000'000 &&
              kClockTree.apb2_timer_hz() == 216'000'000);
static_assert(kClockTree.flash_wait_states() == 7, "7 wait states at 216 MHz, 2.7-3.6 V");

}  // namespace fw::pixhawk4
