// SPDX-License-Identifier: MIT
#include "shared/plan/hilbert_curve.hpp"

namespace fc {

std::size_t hilbert_curve(int order, std::span<PlanPoint> out) {
  const std::size_t total = hilbert_point_count(order);
  if (total == 0 || out.size() < total) return 0;

  // In place, no scratch buffer: blocks 3, 2, 1 are written behind the current curve z = out[0,
  // len), which they only read; block 0 then maps z onto itself element by element.
  out[0] = PlanPoint{0.0F, 0.0F};
  std::size_t len = 1;
  for (int k = 0; k < order; ++k) {
    for (std::size_t j = 0; j < len; ++j) {
      const PlanPoint z = out[j];
      // w = i*conj(z) = (y, x): the curve mirrored about the diagonal.
      out[3 * len + j] = PlanPoint{0.5F * (1.0F - z.y), 0.5F * (-1.0F - z.x)};  // (b - w)/2
      out[2 * len + j] = PlanPoint{0.5F * (z.x + 1.0F), 0.5F * (z.y + 1.0F)};   // (z + a)/2
      out[1 * len + j] = PlanPoint{0.5F * (z.x - 1.0F), 0.5F * (z.y + 1.0F)};   // (z - b)/2
    }
    for (std::size_t j = 0; j < len; ++j) {
      const PlanPoint z = out[j];
      out[j] = PlanPoint{0.5F * (z.y - 1.0F), 0.5F * (z.x - 1.0F)};  // (w - a)/2
    }
    len *= 4;
  }
  return total;
}

}  // namespace fc
