// SPDX-License-Identifier: MIT
#include "sim/failure/failure_analysis.hpp"

#include <cmath>
#include <limits>

#include "sim/failure/failure_input_error.hpp"

namespace sim {

DenseMatrix transition_matrix(const fc::FailureTable& table) {
  DenseMatrix p(table.size());
  for (std::size_t i = 0; i < table.size(); ++i) {
    for (std::size_t j = 0; j < table.size(); ++j) {
      p(i, j) = static_cast<double>(table.weight(i, j)) / static_cast<double>(fc::kProbabilityOne);
    }
  }
  return p;
}

std::vector<double> stationary_distribution(const DenseMatrix& p) {
  const std::size_t n = p.n;
  DenseMatrix a(n);
  for (std::size_t r = 0; r < n; ++r) {
    for (std::size_t c = 0; c < n; ++c) a(r, c) = p(c, r) - (r == c ? 1.0 : 0.0);
  }
  std::vector<double> b(n, 0.0);
  for (std::size_t c = 0; c < n; ++c) a(n - 1, c) = 1.0;
  b[n - 1] = 1.0;
  const auto x = solve_linear(a, b);
  if (!x) {
    throw FailureInputError(
        "stationary distribution is not unique (the chain has more than one closed class)");
  }
  return *x;
}

ChainAnalysis analyse_chain(const fc::FailureTable& table, std::uint32_t step_period_us) {
  ChainAnalysis r;
  r.matrix = transition_matrix(table);
  r.stationary = stationary_distribution(r.matrix);
  r.step_period_s = static_cast<double>(step_period_us) * 1e-6;
  r.reachable = table.reachable_from_ground();
  for (std::size_t i = 0; i < table.size(); ++i) {
    const double leave = 1.0 - r.matrix(i, i);
    r.dwell_s.push_back(leave > 0.0 ? r.step_period_s / leave
                                    : std::numeric_limits<double>::infinity());
    for (std::size_t a = 0; a < fc::kActuatorCount; ++a) {
      if ((table.mask(i) >> a) & 1U) r.failed_fraction[a] += r.stationary[i];
    }
  }
  return r;
}

std::string mask_name(std::uint8_t mask) {
  if (mask == 0) return "ground";
  std::string s;
  for (std::size_t a = 0; a < fc::kActuatorCount; ++a) {
    if ((mask >> a) & 1U) {
      if (!s.empty()) s += '+';
      s += fc::kActuatorNames[a];
    }
  }
  return s;
}

}  // namespace sim
