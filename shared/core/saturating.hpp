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

/// a + b, at most kMaxSpanUs. Written as the wrapped sum tested against a (it wrapped iff it is
/// smaller): gcc makes that one add and a select on the carry on the Cortex-M7, three
/// instructions, where comparing b with kMaxSpanUs - a takes five.
constexpr std::uint32_t saturating_add(std::uint32_t a, std::uint32_t b) {
  const std::uint32_t sum = a + b;
  return sum < a ? kMaxSpanUs : sum;
}

static_assert(saturate_span_us(5) == 5 && saturate_span_us(std::uint64_t{1} << 40U) == kMaxSpanUs);
static_assert(saturating_add(1, 2) == 3 && saturating_add(kMaxSpanUs - 1, 5) == kMaxSpanUs &&
              saturating_add(kMaxSpanUs, 0) == kMaxSpanUs &&
              saturating_add(kMaxSpanUs - 5, 5) == kMaxSpanUs &&
              saturating_add(kMaxSpanUs - 5, 4) == kMaxSpanUs - 1);

}  // namespace fc
