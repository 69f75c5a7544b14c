// SPDX-License-Identifier: MIT
// Internal to sim_dtw: the anti-diagonal DTW sweep, compiled once per instruction set.
#pragma once
#include <cstddef>
#include <cstdint>

namespace sim::detail {

/// Inputs of one sweep, structure-of-arrays so the cost of a whole anti-diagonal vectorises.
struct DtwSweep {
  const double* ax = nullptr;  ///< a, x coordinates, n values, m
  const double* ay = nullptr;
  const double* rbx = nullptr;  ///< b reversed (rbx[k] = b[m-1-k].x), m values, m
  const double* rby = nullptr;
  std::int64_t n = 0;
  std::int64_t m = 0;
  std::int64_t band =
      -1;  ///< allowed |i (m-1) - j (n-1)| <= band; -1 = no window. Needs n + m > 2.
  std::int64_t strip_rows =
      1024;  ///< rows swept together (cache blocking); any value >= 1 gives the same result
};

struct DtwSweepResult {
  double distance = 0.0;     ///< D(n-1, m-1); +inf if the window admits no path
  double path_length = 0.0;  ///< cells on the optimal path (0 when not tracked)
};

/// Doubles of scratch the sweep needs: three diagonals of a strip and three of path lengths, plus
/// the row carried between strips and its path lengths. O(strip + m).
constexpr std::size_t dtw_sweep_work_size(const DtwSweep& s) {
  const std::int64_t strip = s.strip_rows < 1 ? 1 : (s.strip_rows < s.n ? s.strip_rows : s.n);
  return 6 * static_cast<std::size_t>(strip + 2) + 2 * static_cast<std::size_t>(s.m + 1);
}

DtwSweepResult dtw_sweep_portable(const DtwSweep& s, bool with_length, double* work);
DtwSweepResult dtw_sweep_avx2(const DtwSweep& s, bool with_length, double* work);
DtwSweepResult dtw_sweep_avx512(const DtwSweep& s, bool with_length, double* work);

}  // namespace sim::detail
