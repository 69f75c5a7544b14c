// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "hal/cortex_m7/mmio.hpp"

/// STM32F76x embedded flash interface (RM0410 section 3.7).
namespace hal::stm32f7::flash {

using mmio::Bit;
using mmio::Field;
using mmio::Reg32;

inline constexpr std::uintptr_t kBase = 0x4002'3C00;
using ACR = Reg32<kBase + 0x00>;

namespace acr {
using LATENCY = Field<0, 4>;
using PRFTEN = Bit<8>;
using ARTEN = Bit<9>;
}  // namespace acr

/// Wait states for HCLK at 2.7-3.6 V (RM0410 table 7): one per started 30 MHz.
constexpr std::uint32_t wait_states(std::uint32_t hclk_hz) {
  return (hclk_hz - 1U) / 30'000'000U;
}
static_assert(wait_states(30'000'000) == 0);
static_assert(wait_states(30'000'001) == 1);
static_assert(wait_states(216'000'000) == 7);

}  // namespace hal::stm32f7::flash
