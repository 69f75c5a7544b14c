// SPDX-License-Identifier: MIT
// The DTW recurrence swept by anti-diagonals d = i + j. Every cell of a diagonal depends only on
// the two previous diagonals, so the serial min+add chain of a row-by-row loop disappears and the
// cost sqrt((ax-bx)^2 + (ay-by)^2) of a whole diagonal runs in SIMD lanes (double throughout:
// correctly rounded sqrt, no FMA contraction, so every kernel gives the textbook's values bit for
// bit). Buffers are indexed by i with one guard cell on each side. The cells [lo, hi] of a diagonal
// inside the matrix and the window each grow by 0 or 1 per diagonal, which is what makes two guard
// writes per diagonal sufficient. This file is built with -O3 -fno-math-errno -ffp-contract=off
// (see CMakeLists.txt).
#include "sim/dtw/dtw_sweep.hpp"

#include <algorithm>
#include <limits>

namespace sim::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

constexpr std::int64_t floor_div(std::int64_t a, std::int64_t b) {  // b > 0
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}
constexpr std::int64_t ceil_div(std::int64_t a, std::int64_t b) {
  return -floor_div(-a, b);
}

/// One diagonal, distance only. p1 = diagonal d-1, p2 = diagonal d-2, all offset to cell lo.
[[gnu::always_inline]] inline void diagonal(
    std::int64_t count, double* __restrict out, const double* __restrict p1,
    const double* __restrict p2, const double* __restrict ax, const double* __restrict ay,
    const double* __restrict bx, const double* __restrict by) {
  for (std::int64_t k = 0; k < count; ++k) {
    const double dx = ax[k] - bx[k];
    const double dy = ay[k] - by[k];
    const double cost = __builtin_sqrt(dx * dx + dy * dy);
    double best = p2[k - 1];                     // D(i-1, j-1)
    best = p1[k - 1] < best ? p1[k - 1] : best;  // D(i-1, j)
    best = p1[k] < best ? p1[k] : best;          // D(i, j-1)
    out[k] = cost + best;
  }
}

/// One diagonal with path lengths: the same choice (ties to diagonal, then up, then left), and the
/// chosen predecessor's length + 1.
[[gnu::always_inline]] inline void diagonal_len(
    std::int64_t count, double* __restrict out, double* __restrict lout,
    const double* __restrict p1, const double* __restrict p2, const double* __restrict l1,
    const double* __restrict l2, const double* __restrict ax, const double* __restrict ay,
    const double* __restrict bx, const double* __restrict by) {
  for (std::int64_t k = 0; k < count; ++k) {
    const double dx = ax[k] - bx[k];
    const double dy = ay[k] - by[k];
    const double cost = __builtin_sqrt(dx * dx + dy * dy);
    double best = p2[k - 1];
    double len = l2[k - 1];
    const bool up = p1[k - 1] < best;
    best = up ? p1[k - 1] : best;
    len = up ? l1[k - 1] : len;
    const bool left = p1[k] < best;
    best = left ? p1[k] : best;
    len = left ? l1[k] : len;
    out[k] = cost + best;
    lout[k] = len + 1.0;
  }
}

template <bool kLength>
[[gnu::always_inline]] inline DtwSweepResult sweep(const DtwSweep& s, double* work) {
  // Rows go in strips of h; inside a strip, by anti-diagonals. The strip's buffers (its diagonals
  // and its rows of a) stay in L1/L2 however long the tracks are; `top` carries the strip's last
  // row D(r0 + h - 1, j) to the next strip, and feeds the guard cell -1 of each diagonal, which is
  // the row above the strip: at diagonal e, index -1 is cell (r0 - 1, e + 1).
  const std::int64_t n = s.n;
  const std::int64_t m = s.m;
  const std::int64_t strip = std::max<std::int64_t>(1, std::min(s.strip_rows, n));
  const std::int64_t stride = strip + 2;
  double* diag[3] = {work + 1, work + stride + 1, work + 2 * stride + 1};  // e-2, e-1, e
  double* lens[3] = {work + 3 * stride + 1, work + 4 * stride + 1, work + 5 * stride + 1};
  double* top = work + 6 * stride + 1;  // index -1 .. m-1
  double* top_len = top + (m + 1);      // index -1 .. m-1
  std::fill(top - 1, top + m, kInf);
  top[-1] = 0.0;  // D(-1, -1)
  if constexpr (kLength) std::fill(top_len - 1, top_len + m, 0.0);
  auto top_at = [&](std::int64_t j) { return j < m ? top[j] : kInf; };
  auto top_len_at = [&](std::int64_t j) { return j < m ? top_len[j] : 0.0; };
  const std::int64_t den = n + m - 2;

  for (std::int64_t r0 = 0; r0 < n; r0 += strip) {
    const std::int64_t h = std::min(strip, n - r0);
    std::fill(work, work + 3 * stride, kInf);
    diag[0][-1] = top[-1];  // diagonal -2: cell (r0-1, -1)
    diag[1][-1] = top[0];   // diagonal -1: cell (r0-1, 0)
    if constexpr (kLength) {
      lens[0][-1] = top_len[-1];
      lens[1][-1] = top_len[0];
    }
    const std::int64_t last = h - 1 + m - 1;
    const std::int64_t band_shift = r0 * (m - 1);
    for (std::int64_t e = 0; e <= last; ++e) {
      std::int64_t lo = std::max<std::int64_t>(0, e - (m - 1));
      std::int64_t hi = std::min<std::int64_t>(e, h - 1);
      if (s.band >= 0) {
        // |(r0+i)(m-1) - (e-i)(n-1)| <= band  <=>  |i (n+m-2) + r0 (m-1) - e (n-1)| <= band
        lo = std::max(lo, ceil_div(e * (n - 1) - band_shift - s.band, den));
        hi = std::min(hi, floor_div(e * (n - 1) - band_shift + s.band, den));
        // The window may lie wholly before or past this strip: keep the guards inside the buffers.
        lo = std::min(lo, h);
        hi = std::max<std::int64_t>(hi, -1);
      }
      double* out = diag[2];
      double* lout = lens[2];
      const std::int64_t count = hi - lo + 1;
      if (count > 0) {
        // b[j] = b[e - i] = rb[m-1-e+i]; at i = lo the index m-1-e+lo is >= 0.
        const std::int64_t rb0 = m - 1 - e + lo;
        const double* ax = s.ax + r0 + lo;
        const double* ay = s.ay + r0 + lo;
        if constexpr (kLength) {
          diagonal_len(count, out + lo, lout + lo, diag[1] + lo, diag[0] + lo, lens[1] + lo,
                       lens[0] + lo, ax, ay, s.rbx + rb0, s.rby + rb0);
        } else {
          diagonal(count, out + lo, diag[1] + lo, diag[0] + lo, ax, ay, s.rbx + rb0, s.rby + rb0);
        }
      }
      // Guards: the next two diagonals read this one only in [lo-1, hi+1]. Below the strip's first
      // row that is the row above the strip; elsewhere it is outside the matrix or the window.
      out[lo - 1] = lo == 0 ? top_at(e + 1) : kInf;
      out[hi + 1] = kInf;
      if constexpr (kLength) {
        lout[lo - 1] = lo == 0 ? top_len_at(e + 1) : 0.0;
        lout[hi + 1] = 0.0;
      }
      // The strip's last row, for the next strip. top[jb] was last read at diagonal jb - 1 < e.
      const std::int64_t jb = e - (h - 1);
      if (jb >= 0 && jb < m) {
        const bool computed = lo <= h - 1 && h - 1 <= hi;
        top[jb] = computed ? out[h - 1] : kInf;
        if constexpr (kLength) top_len[jb] = computed ? lout[h - 1] : 0.0;
      }
      double* t = diag[0];
      diag[0] = diag[1];
      diag[1] = diag[2];
      diag[2] = t;
      if constexpr (kLength) {
        double* u = lens[0];
        lens[0] = lens[1];
        lens[1] = lens[2];
        lens[2] = u;
      }
    }
    top[-1] = kInf;  // D(r0 + h - 1, -1)
    if constexpr (kLength) top_len[-1] = 0.0;
  }
  DtwSweepResult r;
  r.distance = top[m - 1];
  if constexpr (kLength) r.path_length = top_len[m - 1];
  return r;
}

}  // namespace

DtwSweepResult dtw_sweep_portable(const DtwSweep& s, bool with_length, double* work) {
  return with_length ? sweep<true>(s, work) : sweep<false>(s, work);
}

#if defined(__x86_64__)
__attribute__((target("avx2,fma"))) DtwSweepResult dtw_sweep_avx2(const DtwSweep& s,
                                                                  bool with_length, double* work) {
  return with_length ? sweep<true>(s, work) : sweep<false>(s, work);
}

// clang 14 has no prefer-vector-width target attribute (only the -mprefer-vector-width option).
#if defined(__clang__)
#define FC_DTW_AVX512_TARGET "avx512f,avx512dq,avx512vl"
#else
#define FC_DTW_AVX512_TARGET "avx512f,avx512dq,avx512vl,prefer-vector-width=512"
#endif
__attribute__((target(FC_DTW_AVX512_TARGET))) DtwSweepResult dtw_sweep_avx512(const DtwSweep& s,
                                                                              bool with_length,
                                                                              double* work) {
  return with_length ? sweep<true>(s, work) : sweep<false>(s, work);
}
#else
// Other hosts: the portable sweep (dtw_kernel_available() reports these as missing).
DtwSweepResult dtw_sweep_avx2(const DtwSweep& s, bool with_length, double* work) {
  return dtw_sweep_portable(s, with_length, work);
}
DtwSweepResult dtw_sweep_avx512(const DtwSweep& s, bool with_length, double* work) {
  return dtw_sweep_portable(s, with_length, work);
}
#endif

}  // namespace sim::detail
