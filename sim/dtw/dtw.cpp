// SPDX-License-Identifier: MIT
#include "sim/dtw/dtw.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/dtw/dtw_sweep.hpp"

namespace sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void check_track(std::span<const Point2> t, const char* name) {
  if (t.empty()) throw std::invalid_argument(std::string("dtw: track ") + name + " is empty");
  if (t.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw std::invalid_argument(std::string("dtw: track ") + name + " has more than 2^32 points");
  }
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (!std::isfinite(t[k].x) || !std::isfinite(t[k].y)) {
      throw std::invalid_argument(std::string("dtw: track ") + name + " point " +
                                  std::to_string(k) + " is not finite");
    }
  }
}

/// The window as the integer band |i (m-1) - j (n-1)| <= band, or -1 for none.
std::int64_t band_of(std::size_t window, std::size_t n, std::size_t m) {
  if (window == 0 && n != m) {
    throw std::invalid_argument("dtw: window 0 needs tracks of equal length (got " +
                                std::to_string(n) + " and " + std::to_string(m) +
                                "); use a window of at least 1");
  }
  if (window == kNoWindow || window >= std::max(n, m)) return -1;
  return static_cast<std::int64_t>(window) * static_cast<std::int64_t>(std::max(n, m) - 1);
}

double cost(const Point2& p, const Point2& q) {
  const double dx = p.x - q.x;
  const double dy = p.y - q.y;
  return std::sqrt(dx * dx + dy * dy);
}

}  // namespace

bool dtw_kernel_available(DtwKernel k) {
  switch (k) {
    case DtwKernel::Auto:
    case DtwKernel::Portable:
      return true;
#if defined(__x86_64__)
    case DtwKernel::Avx2:
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case DtwKernel::Avx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
             __builtin_cpu_supports("avx512vl");
#else
    case DtwKernel::Avx2:
    case DtwKernel::Avx512:
      return false;
#endif
  }
  return false;
}

DtwKernel dtw_best_kernel() {
  if (dtw_kernel_available(DtwKernel::Avx512)) return DtwKernel::Avx512;
  if (dtw_kernel_available(DtwKernel::Avx2)) return DtwKernel::Avx2;
  return DtwKernel::Portable;
}

std::string_view to_string(DtwKernel k) {
  switch (k) {
    case DtwKernel::Auto:
      return "auto";
    case DtwKernel::Portable:
      return "portable";
    case DtwKernel::Avx2:
      return "avx2";
    case DtwKernel::Avx512:
      return "avx512";
  }
  return "unknown";
}

DtwResult dtw(std::span<const Point2> a, std::span<const Point2> b, const DtwOptions& options) {
  check_track(a, "a");
  check_track(b, "b");
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  const std::int64_t band = band_of(options.window, n, m);
  DtwKernel kernel = options.kernel == DtwKernel::Auto ? dtw_best_kernel() : options.kernel;
  if (!dtw_kernel_available(kernel)) {
    throw std::invalid_argument("dtw: kernel " + std::string(to_string(kernel)) +
                                " is not supported by this CPU");
  }

  DtwResult r;
  if (n == 1 && m == 1) {
    r.distance_m = cost(a[0], b[0]);
    r.path_length = options.path_length ? 1 : 0;
    return r;
  }

  std::vector<double> soa(2 * n + 2 * m);
  double* ax = soa.data();
  double* ay = ax + n;
  double* rbx = ay + n;
  double* rby = rbx + m;
  for (std::size_t i = 0; i < n; ++i) {
    ax[i] = a[i].x;
    ay[i] = a[i].y;
  }
  for (std::size_t k = 0; k < m; ++k) {
    rbx[k] = b[m - 1 - k].x;
    rby[k] = b[m - 1 - k].y;
  }
  detail::DtwSweep s;
  s.ax = ax;
  s.ay = ay;
  s.rbx = rbx;
  s.rby = rby;
  s.n = static_cast<std::int64_t>(n);
  s.m = static_cast<std::int64_t>(m);
  s.band = band;
  // A window keeps each diagonal short and in cache by itself; strips would only add empty
  // diagonals.
  if (band >= 0) s.strip_rows = s.n;
  if (options.strip_rows > 0) s.strip_rows = static_cast<std::int64_t>(options.strip_rows);
  std::vector<double> work(detail::dtw_sweep_work_size(s));

  detail::DtwSweepResult sr;
  switch (kernel) {
    case DtwKernel::Avx512:
      sr = detail::dtw_sweep_avx512(s, options.path_length, work.data());
      break;
    case DtwKernel::Avx2:
      sr = detail::dtw_sweep_avx2(s, options.path_length, work.data());
      break;
    default:
      sr = detail::dtw_sweep_portable(s, options.path_length, work.data());
      break;
  }
  r.distance_m = sr.distance;
  r.path_length = options.path_length ? static_cast<std::size_t>(sr.path_length) : 0;
  return r;
}

DtwPathResult dtw_path(std::span<const Point2> a, std::span<const Point2> b, std::size_t window) {
  check_track(a, "a");
  check_track(b, "b");
  const auto n = static_cast<std::int64_t>(a.size());
  const auto m = static_cast<std::int64_t>(b.size());
  const std::int64_t band = band_of(window, a.size(), b.size());

  // Columns of row i inside the window: |i (m-1) - j (n-1)| <= band.
  std::vector<std::int64_t> jlo(static_cast<std::size_t>(n));
  std::vector<std::int64_t> jhi(static_cast<std::size_t>(n));
  std::vector<std::size_t> row_start(static_cast<std::size_t>(n) + 1, 0);
  for (std::int64_t i = 0; i < n; ++i) {
    std::int64_t lo = 0;
    std::int64_t hi = m - 1;
    if (band >= 0 && n > 1) {
      const std::int64_t c = i * (m - 1);
      const std::int64_t lo_num = c - band;  // j >= (c - band)/(n-1)
      const std::int64_t hi_num = c + band;
      lo = std::max<std::int64_t>(
          lo, lo_num >= 0 ? (lo_num + n - 2) / (n - 1) : -((-lo_num) / (n - 1)));
      hi = std::min<std::int64_t>(hi, hi_num / (n - 1));
    }
    jlo[static_cast<std::size_t>(i)] = lo;
    jhi[static_cast<std::size_t>(i)] = hi;
    const std::size_t width = hi >= lo ? static_cast<std::size_t>(hi - lo + 1) : 0;
    row_start[static_cast<std::size_t>(i) + 1] = row_start[static_cast<std::size_t>(i)] + width;
  }
  constexpr std::size_t kMaxCells = std::size_t{1} << 33;
  if (row_start.back() > kMaxCells) {
    throw std::invalid_argument("dtw_path: " + std::to_string(row_start.back()) +
                                " cells exceed the path memory limit; use a window");
  }

  // 0 = diagonal, 1 = from (i-1, j), 2 = from (i, j-1).
  std::vector<std::uint8_t> from(row_start.back());
  std::vector<double> prev(static_cast<std::size_t>(m) + 1, kInf);  // row i-1, index j+1
  std::vector<double> cur(static_cast<std::size_t>(m) + 1, kInf);
  prev[0] = 0.0;  // D(-1, -1)
  for (std::int64_t i = 0; i < n; ++i) {
    const std::int64_t lo = jlo[static_cast<std::size_t>(i)];
    const std::int64_t hi = jhi[static_cast<std::size_t>(i)];
    std::uint8_t* row = from.data() + row_start[static_cast<std::size_t>(i)];
    // Only the window is written; its left neighbour D(i, lo-1) is outside it.
    if (lo >= 0 && lo <= m) cur[static_cast<std::size_t>(lo)] = kInf;
    for (std::int64_t j = lo; j <= hi; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      double best = prev[uj];  // D(i-1, j-1)
      std::uint8_t f = 0;
      if (prev[uj + 1] < best) {
        best = prev[uj + 1];
        f = 1;
      }
      if (cur[uj] < best) {
        best = cur[uj];
        f = 2;
      }
      cur[uj + 1] = cost(a[static_cast<std::size_t>(i)], b[uj]) + best;
      row[j - lo] = f;
    }
    // Row i+1 reads this row up to its own last column; past ours that is outside the window.
    const std::int64_t next_hi = i + 1 < n ? jhi[static_cast<std::size_t>(i) + 1] : hi;
    for (std::int64_t k = std::max(hi + 2, lo + 1); k <= std::min(m, next_hi + 1); ++k) {
      cur[static_cast<std::size_t>(k)] = kInf;
    }
    std::swap(prev, cur);
  }

  DtwPathResult out;
  out.result.distance_m = prev[static_cast<std::size_t>(m)];
  if (!std::isfinite(out.result.distance_m)) return out;
  std::int64_t i = n - 1;
  std::int64_t j = m - 1;
  while (true) {
    out.path.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)});
    if (i == 0 && j == 0) break;
    const std::uint8_t f = from[row_start[static_cast<std::size_t>(i)] +
                                static_cast<std::size_t>(j - jlo[static_cast<std::size_t>(i)])];
    if (f == 0) {
      --i;
      --j;
    } else if (f == 1) {
      --i;
    } else {
      --j;
    }
  }
  std::reverse(out.path.begin(), out.path.end());
  out.result.path_length = out.path.size();
  return out;
}

}  // namespace sim
