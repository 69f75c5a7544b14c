// SPDX-License-Identifier: MIT
#pragma once
// Template definition of configure_system_clock (included by system_clock.hpp).
#include "hal/cortex_m7/mmio.hpp"
#include "hal/stm32f7/pwr.hpp"
#include "hal/stm32f7/rcc.hpp"

namespace hal::stm32f7 {
namespace clock_detail {
// Poll limits: generous multiples of the datasheet start-up times at the 16 MHz HSI.
inline constexpr std::uint32_t kHseStartupPolls = 500'000;  // crystal start-up, typ. 2 ms
inline constexpr std::uint32_t kLockPolls = 100'000;

constexpr std::uint32_t pllp_code(std::uint32_t p) {
  return p / 2U - 1U;
}
static_assert(pllp_code(2) == 0 && pllp_code(8) == 3);
/// PPRE code of an APB prescaler: 0b0xx = /1, 0b100 = /2 ... 0b111 = /16.
constexpr std::uint32_t ppre_code(std::uint32_t div) {
  return div == 1 ? 0U : div == 2 ? 0b100U : div == 4 ? 0b101U : div == 8 ? 0b110U : 0b111U;
}
static_assert(ppre_code(2) == rcc::cfgr::kApbDiv2 && ppre_code(4) == rcc::cfgr::kApbDiv4);
}  // namespace clock_detail

template <ClockTree kTree>
ClockError configure_system_clock() {
  static_assert(within_limits(kTree), "the clock tree is outside the STM32F7's limits");
  using clock_detail::kHseStartupPolls;
  using clock_detail::kLockPolls;
  using clock_detail::pllp_code;
  using clock_detail::ppre_code;
  using mmio::wait_for;

  // The PX4 bootloader leaves the PLL running as SYSCLK; PLLCFGR can only be written with the PLL
  // off, so fall back to the HSI first.
  if (rcc::CFGR::get<rcc::cfgr::SWS>() == rcc::cfgr::kSwPll) {
    rcc::CR::set_bits(rcc::cr::HSION::kMask);
    if (!wait_for([] { return rcc::CR::test<rcc::cr::HSIRDY>(); }, kLockPolls))
      return ClockError::SwitchTimeout;
    rcc::CFGR::put<rcc::cfgr::SW>(0);
    if (!wait_for([] { return rcc::CFGR::get<rcc::cfgr::SWS>() == 0U; }, kLockPolls))
      return ClockError::SwitchTimeout;
  }
  rcc::CR::clear_bits(rcc::cr::PLLON::kMask);
  if (!wait_for([] { return !rcc::CR::test<rcc::cr::PLLRDY>(); }, kLockPolls))
    return ClockError::PllTimeout;

  rcc::CR::set_bits(rcc::cr::HSEON::kMask);  // a crystal, not a bypass clock (HSEBYP = 0)
  if (!wait_for([] { return rcc::CR::test<rcc::cr::HSERDY>(); }, kHseStartupPolls))
    return ClockError::HseTimeout;

  // Regulator scale 1 (the reset value on the F7; written to be explicit).
  rcc::APB1ENR::set_bits(rcc::apb1enr::PWREN::kMask);
  pwr::CR1::put<pwr::cr1::VOS>(pwr::cr1::kScale1);

  std::uint32_t pll = rcc::PLLCFGR::read();
  pll &= ~(rcc::pllcfgr::PLLM::kMask | rcc::pllcfgr::PLLN::kMask | rcc::pllcfgr::PLLP::kMask |
           rcc::pllcfgr::PLLQ::kMask | rcc::pllcfgr::PLLSRC::kMask);
  pll |= rcc::pllcfgr::PLLM::value<kTree.pll_m>() | rcc::pllcfgr::PLLN::value<kTree.pll_n>() |
         rcc::pllcfgr::PLLP::value<pllp_code(kTree.pll_p)>() |
         rcc::pllcfgr::PLLQ::value<kTree.pll_q>() | rcc::pllcfgr::PLLSRC::kMask;
  rcc::PLLCFGR::write(pll);
  rcc::CR::set_bits(rcc::cr::PLLON::kMask);

  // Over-drive may be enabled while the PLL locks (RM0410 5.1.4: ODEN, wait ODRDY, ODSWEN, wait
  // ODSWRDY).
  if constexpr (kTree.over_drive()) {
    pwr::CR1::set_bits(pwr::cr1::ODEN::kMask);
    if (!wait_for([] { return pwr::CSR1::test<pwr::csr1::ODRDY>(); }, kLockPolls))
      return ClockError::OverDriveTimeout;
    pwr::CR1::set_bits(pwr::cr1::ODSWEN::kMask);
    if (!wait_for([] { return pwr::CSR1::test<pwr::csr1::ODSWRDY>(); }, kLockPolls)) {
      return ClockError::OverDriveTimeout;
    }
  }
  if (!wait_for([] { return rcc::CR::test<rcc::cr::PLLRDY>(); }, kLockPolls))
    return ClockError::PllTimeout;

  // More wait states before the clock goes up; the ART accelerator and prefetch hide them.
  flash::ACR::write(flash::acr::LATENCY::value<kTree.flash_wait_states()>() |
                    flash::acr::ARTEN::kMask | flash::acr::PRFTEN::kMask);
  if (flash::ACR::get<flash::acr::LATENCY>() != kTree.flash_wait_states())
    return ClockError::FlashLatency;

  std::uint32_t cfgr = rcc::CFGR::read();
  cfgr &= ~(rcc::cfgr::HPRE::kMask | rcc::cfgr::PPRE1::kMask | rcc::cfgr::PPRE2::kMask |
            rcc::cfgr::SW::kMask);
  cfgr |= rcc::cfgr::PPRE1::value<ppre_code(kTree.apb1_div)>() |
          rcc::cfgr::PPRE2::value<ppre_code(kTree.apb2_div)>();  // HPRE = 0: AHB /1
  rcc::CFGR::write(cfgr);
  rcc::CFGR::put<rcc::cfgr::SW>(rcc::cfgr::kSwPll);
  if (!wait_for([] { return rcc::CFGR::get<rcc::cfgr::SWS>() == rcc::cfgr::kSwPll; }, kLockPolls)) {
    return ClockError::SwitchTimeout;
  }
  return ClockError::None;
}

}  // namespace hal::stm32f7
