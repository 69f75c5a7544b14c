// SPDX-License-Identifier: MIT
#pragma once
#include "hal/cortex_m7/mmio.hpp"
#include "hal/reset_cause.hpp"

/// STM32F76x reset and clock control (RM0410 section 5.3).
namespace hal::stm32f7::rcc {

using hal::ResetCause;
using mmio::Bit;
using mmio::Field;
using mmio::Reg32;

inline constexpr std::uintptr_t kBase = 0x4002'3800;
using CR = Reg32<kBase + 0x00>;
using PLLCFGR = Reg32<kBase + 0x04>;
using CFGR = Reg32<kBase + 0x08>;
using AHB1ENR = Reg32<kBase + 0x30>;
using APB1ENR = Reg32<kBase + 0x40>;
using APB2ENR = Reg32<kBase + 0x44>;
using CSR = Reg32<kBase + 0x74>;
using DCKCFGR2 = Reg32<kBase + 0x90>;

namespace cr {
using HSION = Bit<0>;
using HSIRDY = Bit<1>;
using HSEON = Bit<16>;
using HSERDY = Bit<17>;
using HSEBYP = Bit<18>;
using PLLON = Bit<24>;
using PLLRDY = Bit<25>;
}  // namespace cr
namespace pllcfgr {
using PLLM = Field<0, 6>;   ///< 2..63: VCO input = source / M (1..2 MHz)
using PLLN = Field<6, 9>;   ///< 50..432: VCO output = input * N (100..432 MHz)
using PLLP = Field<16, 2>;  ///< 0 = /2, 1 = /4, 2 = /6, 3 = /8: SYSCLK
using PLLSRC = Bit<22>;     ///< 1 = HSE
using PLLQ = Field<24, 4>;  ///< 2..15: 48 MHz domain (USB OTG FS, SDMMC, RNG)
using PLLR = Field<28, 3>;  ///< 2..7: DSI (unused; kept at its reset value)
}  // namespace pllcfgr
namespace cfgr {
using SW = Field<0, 2>;  ///< 0 HSI, 1 HSE, 2 PLL
using SWS = Field<2, 2>;
using HPRE = Field<4, 4>;    ///< 0xxx = /1
using PPRE1 = Field<10, 3>;  ///< 0b101 = /4
using PPRE2 = Field<13, 3>;  ///< 0b100 = /2
inline constexpr std::uint32_t kSwPll = 2;
inline constexpr std::uint32_t kApbDiv2 = 0b100;
inline constexpr std::uint32_t kApbDiv4 = 0b101;
}  // namespace cfgr
namespace ahb1enr {
/// GPIOA..GPIOK are bits 0..10.
template <unsigned Port>
using GPIOEN = Bit<Port>;
}  // namespace ahb1enr
namespace apb1enr {
using TIM4EN = Bit<2>;
using TIM12EN = Bit<6>;
using USART3EN = Bit<18>;
using PWREN = Bit<28>;
using UART7EN = Bit<30>;
}  // namespace apb1enr
namespace apb2enr {
using TIM1EN = Bit<0>;
}  // namespace apb2enr
namespace csr {
using LSION = Bit<0>;
using LSIRDY = Bit<1>;
using RMVF = Bit<24>;  ///< write 1: clear the reset flags below
using BORRSTF = Bit<25>;
using PINRSTF = Bit<26>;  ///< also set by every internal reset (it drives NRST low)
using PORRSTF = Bit<27>;
using SFTRSTF = Bit<28>;
using IWDGRSTF = Bit<29>;
using WWDGRSTF = Bit<30>;
using LPWRRSTF = Bit<31>;

/// The reset cause from the flags, most specific first: an internal reset also sets PINRSTF, a
/// power-on also BORRSTF and PINRSTF, so the pin counts only when nothing else is set.
constexpr ResetCause reset_cause(std::uint32_t csr) {
  if ((csr & (IWDGRSTF::kMask | WWDGRSTF::kMask)) != 0U) return ResetCause::Watchdog;
  if ((csr & SFTRSTF::kMask) != 0U) return ResetCause::Software;
  if ((csr & (PORRSTF::kMask | BORRSTF::kMask)) != 0U) return ResetCause::PowerOn;
  if ((csr & LPWRRSTF::kMask) != 0U) return ResetCause::Unknown;  // low-power entry with nRST_STOP
  if ((csr & PINRSTF::kMask) != 0U) return ResetCause::Pin;
  return ResetCause::Unknown;
}
static_assert(reset_cause(IWDGRSTF::kMask | PINRSTF::kMask) == ResetCause::Watchdog);
static_assert(reset_cause(SFTRSTF::kMask | PINRSTF::kMask) == ResetCause::Software);
static_assert(reset_cause(PORRSTF::kMask | BORRSTF::kMask | PINRSTF::kMask) == ResetCause::PowerOn);
static_assert(reset_cause(PINRSTF::kMask) == ResetCause::Pin);
static_assert(reset_cause(0) == ResetCause::Unknown);
}  // namespace csr

}  // namespace hal::stm32f7::rcc
