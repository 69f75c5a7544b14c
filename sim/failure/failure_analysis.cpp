// SPDX-License-Identifier: MIT
#include "sim/failure/failure_analysis.hpp"

#include <cmath>
#include <limits>
#include <memory>

#include "shared/failure/failure_chain.hpp"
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

DenseMatrix transition_matrix(const fc::JointFailureTable& table) {
  DenseMatrix p(table.size());
  for (std::size_t i = 0; i < table.size(); ++i) {
    for (std::size_t j = 0; j < table.size(); ++j) {
      p(i, j) = static_cast<double>(table.weight(i, j)) / static_cast<double>(fc::kProbabilityOne);
    }
  }
  return p;
}

JointChainAnalysis analyse_joint_chain(const fc::JointFailureTable& table,
                                       std::uint32_t step_period_us) {
  JointChainAnalysis r;
  r.matrix = transition_matrix(table);
  r.stationary = stationary_distribution(r.matrix);
  r.step_period_s = static_cast<double>(step_period_us) * 1e-6;
  const std::size_t n = table.size();
  std::array<double, fc::kComponentCount> onsets{};  // per step, stationary
  for (std::size_t i = 0; i < n; ++i) {
    const double leave = 1.0 - r.matrix(i, i);
    r.dwell_s.push_back(leave > 0.0 ? r.step_period_s / leave
                                    : std::numeric_limits<double>::infinity());
    for (std::size_t c = 0; c < fc::kComponentCount; ++c) {
      if ((table.mask(i) >> c) & 1U) {
        r.failed_fraction[c] += r.stationary[i];
        continue;
      }
      for (std::size_t j = 0; j < n; ++j) {
        if ((table.mask(j) >> c) & 1U) onsets[c] += r.stationary[i] * r.matrix(i, j);
      }
    }
  }
  for (std::size_t c = 0; c < fc::kComponentCount; ++c) {
    r.failure_dwell_s[c] = onsets[c] > 0.0 ? r.failed_fraction[c] / onsets[c] * r.step_period_s
                                           : std::numeric_limits<double>::quiet_NaN();
  }
  return r;
}

SamplerCheck check_joint_sampler(const fc::JointFailureTable& table, std::uint32_t seed,
                                 std::uint64_t steps) {
  const std::size_t n = table.size();
  const DenseMatrix p = transition_matrix(table);
  const std::vector<double> pi = stationary_distribution(p);
  auto chain = std::make_unique<fc::JointFailureChain>(table);
  chain->configure(seed, 1'000'000);
  chain->restart();
  std::vector<std::uint64_t> visits(n, 0);
  std::vector<std::uint64_t> counts(n * n, 0);
  std::uint8_t s = chain->state();
  for (std::uint64_t k = 0; k < steps; ++k) {
    const std::uint8_t next = chain->step();
    ++visits[s];
    ++counts[s * n + next];
    s = next;
  }
  SamplerCheck out;
  out.steps = steps;
  for (std::size_t i = 0; i < n; ++i) {
    const double ni = static_cast<double>(visits[i]);
    for (std::size_t j = 0; j < n; ++j) {
      const double c = static_cast<double>(counts[i * n + j]);
      const double pij = p(i, j);
      if (pij == 0.0) {
        if (c != 0.0) ++out.off_edges;
        continue;
      }
      if (ni == 0.0) continue;
      ++out.edges;
      const double sigma = std::sqrt(ni * pij * (1.0 - pij));
      if (sigma > 0.0)
        out.worst_edge_sigma = std::max(out.worst_edge_sigma, std::fabs(c - ni * pij) / sigma);
    }
  }
  // Occupancy variance pi_j (2 z_jj - 1 - pi_j), Z = (I - P + 1 pi^T)^-1 (Kemeny and Snell 4.6).
  DenseMatrix m(n);
  for (std::size_t r = 0; r < n; ++r) {
    for (std::size_t c = 0; c < n; ++c) m(r, c) = (r == c ? 1.0 : 0.0) - p(r, c) + pi[c];
  }
  const auto z = invert(m);
  if (!z) throw FailureInputError("fundamental matrix is singular");
  for (std::size_t j = 0; j < n; ++j) {
    const double var = pi[j] * (2.0 * (*z)(j, j) - 1.0 - pi[j]);
    if (var <= 0.0) continue;
    const double sigma = std::sqrt(static_cast<double>(steps) * var);
    out.worst_occupancy_sigma = std::max(
        out.worst_occupancy_sigma,
        std::fabs(static_cast<double>(visits[j]) - static_cast<double>(steps) * pi[j]) / sigma);
  }
  return out;
}

std::string component_mask_name(fc::ComponentMask mask) {
  if (mask == 0) return "ground";
  std::string s;
  for (std::size_t c = 0; c < fc::kComponentCount; ++c) {
    if ((mask >> c) & 1U) {
      if (!s.empty()) s += '+';
      s += fc::component_name(c);
    }
  }
  return s;
}

}  // namespace sim
