// SPDX-License-Identifier: MIT
#pragma once
#include <cmath>

#include "shared/core/fast_min_max.hpp"

namespace fc {

/// atan2(y, x), rad, in [-pi, pi]: one division and a degree-15 odd polynomial on [0, 1], about
/// 30 instructions on the Cortex-M7 against ~105 for newlib's atan2f (the attitude conversion
/// runs it every 250 Hz tick). Within 4e-7 rad of the exact value (fast_atan2_test); atan2(0, 0)
/// is 0 and a non-finite input gives the library's answer.
inline float fast_atan2(float y, float x) {
  const float ax = std::fabs(x);
  const float ay = std::fabs(y);
  // One test for Inf, NaN (both propagate through the sum; so does a sum past 3e38, for which
  // the library's answer is as good) and atan2(0, 0) with its signed zeros.
  const float sum = ax + ay;
  if (!(sum <= 3.0e38F && sum > 0.0F)) return std::atan2(y, x);
  // Both are finite and non-negative here, with no -0: maxNum / minNum are exact.
  const float hi = fast_max(ax, ay);
  const float lo = fast_min(ax, ay);
  const float t = lo / hi;  // in [0, 1]
  const float t2 = t * t;
  // Near-minimax fit of atan on [0, 1] (odd, 8 terms; 3.8e-8 in exact arithmetic).
  float p = -4.0545670163e-03F;
  p = p * t2 + 2.1862957340e-02F;
  p = p * t2 - 5.5912326350e-02F;
  p = p * t2 + 9.6421973337e-02F;
  p = p * t2 - 1.3908629573e-01F;
  p = p * t2 + 1.9946565663e-01F;
  p = p * t2 - 3.3329860786e-01F;
  p = p * t2 + 9.9999933558e-01F;
  float a = p * t;
  constexpr float kHalfPi = 1.57079637F;
  constexpr float kPi = 3.14159274F;
  if (ay > ax) a = kHalfPi - a;
  if (x < 0.0F) a = kPi - a;
  return y < 0.0F ? -a : a;
}

/// asin(s), rad, for s in [-1, 1] (clamped), as fast_atan2(s, sqrt(1 - s^2)); a NaN stays NaN
/// (so not fast_clamp, whose maxNum would make it -1).
inline float fast_asin(float s) {
  const float c = s > 1.0F ? 1.0F : (s < -1.0F ? -1.0F : s);
  return fast_atan2(c, std::sqrt((1.0F - c) * (1.0F + c)));
}

}  // namespace fc
