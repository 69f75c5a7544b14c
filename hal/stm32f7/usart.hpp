// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "hal/cortex_m7/mmio.hpp"

/// STM32F76x USART register layout (RM0410 section 34.8), offsets from a USART's base.
namespace hal::stm32f7::usart {

using mmio::Bit;
using mmio::Field;

inline constexpr std::uintptr_t kUsart3 = 0x4000'4800;
inline constexpr std::uintptr_t kUart7 = 0x4000'7800;

inline constexpr std::uintptr_t kCr1 = 0x00;
inline constexpr std::uintptr_t kCr2 = 0x04;
inline constexpr std::uintptr_t kCr3 = 0x08;
inline constexpr std::uintptr_t kBrr = 0x0C;
inline constexpr std::uintptr_t kIsr = 0x1C;
inline constexpr std::uintptr_t kIcr = 0x20;
inline constexpr std::uintptr_t kRdr = 0x24;
inline constexpr std::uintptr_t kTdr = 0x28;

namespace cr1 {
using UE = Bit<0>;
using RE = Bit<2>;
using TE = Bit<3>;
using RXNEIE = Bit<5>;
using TXEIE = Bit<7>;
using OVER8 = Bit<15>;
}  // namespace cr1
namespace cr3 {
using EIE = Bit<0>;
}  // namespace cr3
namespace isr {
using PE = Bit<0>;
using FE = Bit<1>;
using NF = Bit<2>;
using ORE = Bit<3>;
using RXNE = Bit<5>;
using TC = Bit<6>;
using TXE = Bit<7>;
}  // namespace isr
namespace icr {
inline constexpr std::uint32_t kClearErrors = 0b1111;  // PECF FECF NCF ORECF
}  // namespace icr

/// BRR for 16x oversampling: round(f_ck / baud), checked at compile time to be within 1 %.
template <std::uint32_t ClockHz, std::uint32_t Baud>
constexpr std::uint32_t brr() {
  constexpr std::uint32_t div = (ClockHz + Baud / 2U) / Baud;
  static_assert(div >= 16U && div <= 0xFFFFU, "BRR out of range for 16x oversampling");
  constexpr std::uint64_t actual = ClockHz / div;
  constexpr std::uint64_t err = actual > Baud ? actual - Baud : Baud - actual;
  static_assert(err * 100U <= Baud, "baud rate error above 1 %");
  return div;
}
static_assert(brr<54'000'000, 57'600>() == 938);  // 57569 baud, -0.05 %
static_assert(brr<54'000'000, 921'600>() == 59);  // 915254 baud, -0.7 %

}  // namespace hal::stm32f7::usart
