// SPDX-License-Identifier: MIT
#pragma once
// 32-bit microsecond spans that stop at their maximum instead of wrapping (about 71 minutes).
#include <cstdint>

namespace fc {

inline constexpr std::uint32_t kMaxSpanUs = 0xFFFF'FFFFU;

/// A 64-bit span, us, as 32 bits: at most kMaxSpanUs.
constexpr std::uint32_t saturate_span_us(std::uint64_t span_us) {
  return span_us < kMaxSpanUs ? static_cast<std::uint32_t>(span_us) : kMaxSpanUs;
}

/// a + b, at most kMaxSpanUs.
constexpr std::uint32_t saturating_add(std::uint32_t a, std::uint32_t b) {
  return b < kMaxSpanUs - a ? a + b : kMaxSpanUs;
}

static_assert(saturate_span_us(5) == 5 && saturate_span_us(std::uint64_t{1} << 40U) == kMaxSpanUs);
static_assert(saturating_add(1, 2) == 3 && saturating_add(kMaxSpanUs - 1, 5) == kMaxSpanUs &&
              saturating_add(kMaxSpanUs, 0) == kMaxSpanUs);

}  // namespace fc
