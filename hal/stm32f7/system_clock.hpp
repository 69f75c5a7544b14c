// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "hal/stm32f7/flash.hpp"

namespace hal::stm32f7 {

/// An STM32F7 clock tree: HSE crystal -> PLL (M, N, P, Q) -> SYSCLK -> AHB -> APB1/APB2. A board
/// declares its own as a constexpr value and passes it to the driver below, which configures it;
/// everything else (rates, wait states, over-drive) is derived here.
struct ClockTree {
  std::uint32_t hse_hz;
  std::uint32_t pll_m;
  std::uint32_t pll_n;
  std::uint32_t pll_p;
  std::uint32_t pll_q;
  std::uint32_t ahb_div;
  std::uint32_t apb1_div;
  std::uint32_t apb2_div;

  constexpr std::uint32_t vco_in_hz() const { return hse_hz / pll_m; }
  constexpr std::uint32_t vco_out_hz() const { return vco_in_hz() * pll_n; }
  constexpr std::uint32_t sysclk_hz() const { return vco_out_hz() / pll_p; }
  constexpr std::uint32_t pll48_hz() const { return vco_out_hz() / pll_q; }
  constexpr std::uint32_t hclk_hz() const { return sysclk_hz() / ahb_div; }
  constexpr std::uint32_t apb1_hz() const { return hclk_hz() / apb1_div; }
  constexpr std::uint32_t apb2_hz() const { return hclk_hz() / apb2_div; }
  /// Timers run at twice their APB clock when the APB prescaler is not 1 (TIMPRE = 0).
  constexpr std::uint32_t apb1_timer_hz() const {
    return apb1_div == 1 ? apb1_hz() : 2U * apb1_hz();
  }
  constexpr std::uint32_t apb2_timer_hz() const {
    return apb2_div == 1 ? apb2_hz() : 2U * apb2_hz();
  }
  constexpr std::uint32_t flash_wait_states() const { return flash::wait_states(hclk_hz()); }
  /// Over-drive is required above 180 MHz (RM0410 5.1.4).
  constexpr bool over_drive() const { return hclk_hz() > 180'000'000U; }
};

/// RM0410 limits (section 5.3.2 and the datasheet), for a board's static_assert. The driver also
/// supports only the prescalers it has codes for (AHB /1, APB /1, /2, /4, /8, /16).
constexpr bool within_limits(const ClockTree& t) {
  const auto apb_ok = [](std::uint32_t d) {
    return d == 1 || d == 2 || d == 4 || d == 8 || d == 16;
  };
  return t.pll_m >= 2 && t.pll_m <= 63 && t.pll_n >= 50 && t.pll_n <= 432 &&
         (t.pll_p == 2 || t.pll_p == 4 || t.pll_p == 6 || t.pll_p == 8) && t.pll_q >= 2 &&
         t.pll_q <= 15 && t.vco_in_hz() >= 1'000'000 && t.vco_in_hz() <= 2'000'000 &&
         t.vco_out_hz() >= 100'000'000 && t.vco_out_hz() <= 432'000'000 &&
         t.sysclk_hz() <= 216'000'000 && t.ahb_div == 1 && apb_ok(t.apb1_div) &&
         apb_ok(t.apb2_div) && t.apb1_hz() <= 54'000'000 && t.apb2_hz() <= 108'000'000;
}

/// What went wrong while switching clocks; the board stays on the 16 MHz HSI and reports it.
enum class ClockError : std::uint8_t {
  None,
  HseTimeout,
  PllTimeout,
  OverDriveTimeout,
  FlashLatency,
  SwitchTimeout
};

/// HSE -> PLL -> over-drive -> flash wait states -> bus prescalers -> switch SYSCLK to the PLL,
/// for the board's tree. Run once, early (before any baud rate or timer is set up).
template <ClockTree kTree>
ClockError configure_system_clock();

}  // namespace hal::stm32f7

#include "hal/stm32f7/system_clock_impl.hpp"
