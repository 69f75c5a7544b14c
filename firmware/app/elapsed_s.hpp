// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "shared/core/saturating.hpp"

namespace fw {

inline constexpr float kUsToS = 1e-6F;

/// Seconds between two ticks; a clock that did not advance (or went back) counts as `nominal_us`.
inline float elapsed_s(std::uint64_t now_us, std::uint64_t then_us, std::uint32_t nominal_us) {
  const std::uint64_t d = now_us > then_us ? now_us - then_us : nominal_us;
  // Through 32 bits (over an hour is "very late" either way): a 64-bit integer to float is a
  // library call on the Cortex-M7, a 32-bit one a single instruction.
  return static_cast<float>(fc::saturate_span_us(d)) * kUsToS;
}

}  // namespace fw
