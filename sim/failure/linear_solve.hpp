// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <optional>
#include <vector>

namespace sim {

/// Dense n x n matrix, row-major, double (host-side analysis only).
struct DenseMatrix {
  std::size_t n = 0;
  std::vector<double> a;  ///< a[r * n + c]
  explicit DenseMatrix(std::size_t size = 0) : n(size), a(size * size, 0.0) {}
  double& operator()(std::size_t r, std::size_t c) { return a[r * n + c]; }
  double operator()(std::size_t r, std::size_t c) const { return a[r * n + c]; }
};

/// Solves A x = b by Gaussian elimination with partial pivoting. nullopt when A is singular
/// (a pivot below `tiny` times the largest entry of A).
std::optional<std::vector<double>> solve_linear(DenseMatrix a, std::vector<double> b,
                                                double tiny = 1e-12);

/// A^-1 column by column; nullopt when singular.
std::optional<DenseMatrix> invert(const DenseMatrix& a);

}  // namespace sim
