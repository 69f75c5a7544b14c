// SPDX-License-Identifier: MIT
#pragma once
#include "hal/cortex_m7/mmio.hpp"

/// STM32F76x power controller (RM0410 section 4.4): regulator scale and over-drive, needed above
/// 180 MHz.
namespace hal::stm32f7::pwr {

using mmio::Bit;
using mmio::Field;
using mmio::Reg32;

inline constexpr std::uintptr_t kBase = 0x4000'7000;
using CR1 = Reg32<kBase + 0x00>;
using CSR1 = Reg32<kBase + 0x04>;

namespace cr1 {
using VOS = Field<14, 2>;  ///< 0b11 = scale 1 (up to 216 MHz with over-drive)
using ODEN = Bit<16>;
using ODSWEN = Bit<17>;
inline constexpr std::uint32_t kScale1 = 0b11;
}  // namespace cr1
namespace csr1 {
using VOSRDY = Bit<14>;
using ODRDY = Bit<16>;
using ODSWRDY = Bit<17>;
}  // namespace csr1

}  // namespace hal::stm32f7::pwr
