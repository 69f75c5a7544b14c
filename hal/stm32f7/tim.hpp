// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "hal/cortex_m7/mmio.hpp"

/// STM32F76x general-purpose / advanced timer registers used for PWM (RM0410 sections 22.4, 24.4),
/// offsets from a timer's base.
namespace hal::stm32f7::tim {

using mmio::Bit;
using mmio::Field;

inline constexpr std::uintptr_t kTim1 = 0x4001'0000;   // APB2, advanced (needs BDTR.MOE)
inline constexpr std::uintptr_t kTim4 = 0x4000'0800;   // APB1
inline constexpr std::uintptr_t kTim12 = 0x4000'1800;  // APB1, channels 1-2 only

inline constexpr std::uintptr_t kCr1 = 0x00;
inline constexpr std::uintptr_t kEgr = 0x14;
inline constexpr std::uintptr_t kCcmr1 = 0x18;
inline constexpr std::uintptr_t kCcmr2 = 0x1C;
inline constexpr std::uintptr_t kCcer = 0x20;
inline constexpr std::uintptr_t kCnt = 0x24;
inline constexpr std::uintptr_t kPsc = 0x28;
inline constexpr std::uintptr_t kArr = 0x2C;
inline constexpr std::uintptr_t kCcr1 = 0x34;  // CCR2..4 follow at 4-byte steps
inline constexpr std::uintptr_t kBdtr = 0x44;

namespace cr1 {
using CEN = Bit<0>;
using UDIS = Bit<1>;  ///< no update event: preloaded compare values stay in their shadow
using ARPE = Bit<7>;
}  // namespace cr1
namespace egr {
using UG = Bit<0>;
}  // namespace egr
namespace bdtr {
using MOE = Bit<15>;
}  // namespace bdtr

/// CCMRx output-compare half for one channel: OCxM = PWM mode 1 (0b0110), OCxPE preload on.
/// Channels 1/3 use the low byte (bit 16 holds OCxM[3]), channels 2/4 the high byte (bit 24).
constexpr std::uint32_t ccmr_pwm1(unsigned channel) {
  const unsigned shift = (channel % 2U == 1U) ? 0U : 8U;
  constexpr std::uint32_t kOcPe = 1U << 3;
  constexpr std::uint32_t kPwmMode1 = 0b110U << 4;
  return (kPwmMode1 | kOcPe) << shift;
}
constexpr std::uint32_t ccmr_mask(unsigned channel) {
  const unsigned shift = (channel % 2U == 1U) ? 0U : 8U;
  return (0xFFU << shift) | (1U << (16U + shift));
}
static_assert(ccmr_pwm1(1) == 0x68 && ccmr_pwm1(2) == 0x6800);
constexpr std::uint32_t ccer_enable(unsigned channel) {
  return 1U << (4U * (channel - 1U));
}
static_assert(ccer_enable(4) == 1U << 12);

}  // namespace hal::stm32f7::tim
