// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string_view>
#include <vector>

#include "sim/dtw/point2.hpp"

namespace sim {

// Dynamic time warping of two horizontal tracks, cell cost the Euclidean distance in metres:
//   D(i, j) = |a_i - b_j| + min(D(i-1, j-1), D(i-1, j), D(i, j-1)),  D(-1, -1) = 0,
// DTW = D(n-1, m-1) = min over warping paths pi of sum |a_i - b_j| (the paper's sum, m).
//
// Sakoe-Chiba window of half-width w samples, generalised to unequal lengths as a band of constant
// width around the straight line from (0, 0) to (n-1, m-1): cell (i, j) is allowed when
//   |i (m-1) - j (n-1)| <= w max(n-1, m-1),
// i.e. |j - i (m-1)/(n-1)| <= w when n >= m (and symmetrically). For n = m this is |i - j| <= w.
// w >= max(n, m) is the exact DTW. w = 0 needs n = m (the diagonal); otherwise no path would exist.

/// No window: exact DTW.
inline constexpr std::size_t kNoWindow = std::numeric_limits<std::size_t>::max();

/// Which sweep implementation runs (all give bit-identical results; Auto picks the fastest the CPU
/// has).
enum class DtwKernel : std::uint8_t { Auto, Portable, Avx2, Avx512 };

struct DtwOptions {
  std::size_t window = kNoWindow;  ///< Sakoe-Chiba half-width, samples
  bool path_length = true;         ///< also find |pi| (costs ~30%); needed for mean_deviation_m
  DtwKernel kernel = DtwKernel::Auto;
  std::size_t strip_rows =
      0;  ///< cache blocking of the sweep, rows; 0 = default. Never changes results.
};

struct DtwResult {
  double distance_m = 0.0;  ///< sum of matched distances along the optimal path, m
  std::size_t path_length =
      0;  ///< cells on the optimal path, max(n, m) .. n + m - 1 (0 if not asked)
  /// DTW / |pi|: the mean matched deviation, m (NaN if the path length was not asked for).
  double mean_deviation_m() const {
    return path_length > 0 ? distance_m / static_cast<double>(path_length)
                           : std::numeric_limits<double>::quiet_NaN();
  }
};

/// One matched pair of the warping path: a[i] with b[j].
struct DtwStep {
  std::uint32_t i = 0;
  std::uint32_t j = 0;
};

struct DtwPathResult {
  DtwResult result;
  std::vector<DtwStep> path;  ///< from (0, 0) to (n-1, m-1), each step +1 in i, j or both
};

/// DTW in O(n + m) memory: rows in strips, each strip swept by anti-diagonals so the cost of a
/// whole diagonal is computed in SIMD lanes (run-time dispatch to AVX-512 / AVX2 / portable).
/// Throws std::invalid_argument naming the input for empty or non-finite tracks, a zero window with
/// unequal lengths, or a kernel this CPU lacks.
DtwResult dtw(std::span<const Point2> a, std::span<const Point2> b, const DtwOptions& options = {});

/// DTW and its warping path. Memory: one byte per cell inside the window (n m for exact DTW).
/// Ties prefer the diagonal step, then (i-1, j), then (i, j-1), as dtw() does for path_length.
DtwPathResult dtw_path(std::span<const Point2> a, std::span<const Point2> b,
                       std::size_t window = kNoWindow);

bool dtw_kernel_available(DtwKernel k);
/// The kernel Auto resolves to on this CPU.
DtwKernel dtw_best_kernel();
std::string_view to_string(DtwKernel k);

}  // namespace sim
