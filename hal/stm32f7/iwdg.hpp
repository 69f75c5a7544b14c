// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "hal/cortex_m7/mmio.hpp"

/// STM32F76x independent watchdog (RM0410 section 31.4), clocked by the ~32 kHz LSI.
namespace hal::stm32f7::iwdg {

using mmio::Reg32;

inline constexpr std::uintptr_t kBase = 0x4000'3000;
using KR = Reg32<kBase + 0x00>;
using PR = Reg32<kBase + 0x04>;
using RLR = Reg32<kBase + 0x08>;
using SR = Reg32<kBase + 0x0C>;

inline constexpr std::uint32_t kKeyStart = 0xCCCC;
inline constexpr std::uint32_t kKeyReload = 0xAAAA;
inline constexpr std::uint32_t kKeyUnlock = 0x5555;
inline constexpr std::uint32_t kLsiHz = 32'000;
inline constexpr std::uint32_t kMaxReload = 0xFFF;

struct Timing {
  std::uint32_t prescaler_code;  ///< PR: divider 4 << code
  std::uint32_t reload;          ///< RLR
};

/// Smallest divider that reaches `timeout_ms`; reload = timeout * LSI / divider - 1.
constexpr Timing timing_for(std::uint32_t timeout_ms) {
  for (std::uint32_t code = 0; code <= 6U; ++code) {
    const std::uint64_t divider = 4ULL << code;
    const std::uint64_t counts =
        static_cast<std::uint64_t>(timeout_ms) * kLsiHz / (1000U * divider);
    if (counts >= 1U && counts - 1U <= kMaxReload)
      return {code, static_cast<std::uint32_t>(counts - 1U)};
  }
  return {7U, 0U};  // out of range: rejected by static_assert in the caller
}
static_assert(timing_for(500).prescaler_code == 0 &&
              timing_for(500).reload == 3999);  // 4000 * 4 / 32 kHz
static_assert(timing_for(1000).prescaler_code == 1 && timing_for(1000).reload == 3999);
static_assert(timing_for(100).prescaler_code == 0 &&
              timing_for(100).reload == 799);  // 800 * 4 / 32 kHz
static_assert(timing_for(32'000).prescaler_code == 6 && timing_for(32'000).reload == 3999);
static_assert(timing_for(40'000).prescaler_code == 7);  // beyond 4096 * 256 / 32 kHz: rejected

}  // namespace hal::stm32f7::iwdg
