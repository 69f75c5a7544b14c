// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>

namespace fc {

/// A point of a plan in a plane, m (or unit-square coordinates before scaling).
struct PlanPoint {
  float x = 0.0F;
  float y = 0.0F;
};

/// Highest Hilbert order supported: 4^8 = 65536 points, and every coordinate stays exact in float.
inline constexpr int kHilbertMaxOrder = 8;

/// Number of vertices of the order-n curve: 4^n (0 for an order outside 1..kHilbertMaxOrder).
constexpr std::size_t hilbert_point_count(int order) {
  if (order < 1 || order > kHilbertMaxOrder) return 0;
  return std::size_t{1} << (2 * static_cast<unsigned>(order));
}

/// The paper's Hilbert recursion in complex form:
///   a = 1+i, b = 1-i, z = 0;  for k = 1..n:  w = i*conj(z);  z = [w-a; z-b; z+a; b-w] / 2.
/// Writes the 4^n vertices of the order-n curve into `out` (x = Re z, y = Im z). They lie on the
/// grid of cell centres of the square [-1, 1]^2 split into 2^n x 2^n cells: consecutive vertices
/// are one cell (2 / 2^n) apart, the curve starts in the lower-left cell and ends in the
/// lower-right cell. Returns the number of points written, or 0 (nothing written) for a bad order
/// or a short buffer.
std::size_t hilbert_curve(int order, std::span<PlanPoint> out);

}  // namespace fc
