// SPDX-License-Identifier: MIT
#include "sim/failure/linear_solve.hpp"

#include <cmath>
#include <utility>

namespace sim {

std::optional<std::vector<double>> solve_linear(DenseMatrix a, std::vector<double> b, double tiny) {
  const std::size_t n = a.n;
  if (b.size() != n) return std::nullopt;
  double scale = 0.0;
  for (double v : a.a) scale = std::fmax(scale, std::fabs(v));
  if (scale == 0.0) return std::nullopt;
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t p = k;
    for (std::size_t r = k + 1; r < n; ++r) {
      if (std::fabs(a(r, k)) > std::fabs(a(p, k))) p = r;
    }
    if (std::fabs(a(p, k)) <= tiny * scale) return std::nullopt;
    if (p != k) {
      for (std::size_t c = 0; c < n; ++c) std::swap(a(k, c), a(p, c));
      std::swap(b[k], b[p]);
    }
    for (std::size_t r = k + 1; r < n; ++r) {
      const double f = a(r, k) / a(k, k);
      if (f == 0.0) continue;
      for (std::size_t c = k; c < n; ++c) a(r, c) -= f * a(k, c);
      b[r] -= f * b[k];
    }
  }
  std::vector<double> x(n, 0.0);
  for (std::size_t k = n; k-- > 0;) {
    double s = b[k];
    for (std::size_t c = k + 1; c < n; ++c) s -= a(k, c) * x[c];
    x[k] = s / a(k, k);
  }
  return x;
}

std::optional<DenseMatrix> invert(const DenseMatrix& a) {
  DenseMatrix inv(a.n);
  for (std::size_t c = 0; c < a.n; ++c) {
    std::vector<double> e(a.n, 0.0);
    e[c] = 1.0;
    const auto x = solve_linear(a, e);
    if (!x) return std::nullopt;
    for (std::size_t r = 0; r < a.n; ++r) inv(r, c) = (*x)[r];
  }
  return inv;
}

}  // namespace sim
