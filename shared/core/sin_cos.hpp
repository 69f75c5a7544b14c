// SPDX-License-Identifier: MIT
#pragma once
#include <cmath>

namespace fc {

/// sin and cos of one angle.
struct SinCos {
  float sin = 0.0F;
  float cos = 1.0F;
};

/// sin and cos of `x`, rad, from one range reduction: about 30 instructions on the Cortex-M7
/// against ~60 for each of newlib's sinf/cosf, which the 250 Hz loops call six times per tick.
/// Within 3e-7 of the exact values for |x| <= 1e4 rad (sin_cos_test); larger or non-finite x
/// falls back to the library.
inline SinCos sin_cos(float x) {
  constexpr float kTwoOverPi = 0.636619772F;
  constexpr float kReductionLimit = 1.0e4F;  // rad; k * kPiOver2Lo stays exact below this
  if (!(std::fabs(x) <= kReductionLimit)) return {std::sin(x), std::cos(x)};
  // x = k pi/2 + r, |r| <= pi/4; pi/2 in two parts (Cody-Waite) so that k pi/2 is exact.
  constexpr float kPiOver2Hi = 1.5703125F;         // 8 significant bits
  constexpr float kPiOver2Lo = 4.83826794897e-4F;  // pi/2 - kPiOver2Hi
  const float k = std::round(x * kTwoOverPi);
  const float r = (x - k * kPiOver2Hi) - k * kPiOver2Lo;
  const float r2 = r * r;
  // Minimax polynomials on [-pi/4, pi/4] (Cephes sinf/cosf coefficients).
  const float s =
      r + r * r2 * (-1.6666654611e-1F + r2 * (8.3321608736e-3F + r2 * -1.9515295891e-4F));
  const float c =
      1.0F - 0.5F * r2 +
      r2 * r2 *
          (4.166664568298827e-2F + r2 * (-1.388731625493765e-3F + r2 * 2.443315711809948e-5F));
  switch (static_cast<int>(k) & 3) {
    case 0:
      return {s, c};
    case 1:
      return {c, -s};
    case 2:
      return {-s, -c};
    default:
      return {-c, s};
  }
}

}  // namespace fc
