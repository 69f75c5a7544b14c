// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "shared/core/actuator.hpp"
#include "shared/failure/failure_table.hpp"
#include "sim/failure/linear_solve.hpp"

namespace sim {

/// What the chain does in the long run, solved exactly (not simulated), in double.
struct ChainAnalysis {
  DenseMatrix matrix;              ///< P[from][to], exactly weight / 2^32
  std::vector<double> stationary;  ///< pi with pi P = pi, sum 1
  std::vector<double> dwell_s;  ///< mean dwell per state: period / (1 - p_ii), s (inf if p_ii = 1)
  std::array<double, fc::kActuatorCount> failed_fraction{};  ///< sum of pi over states failing it
  std::uint32_t reachable = 0;  ///< bit i: state i reachable from ground
  double step_period_s = 1.0;
};

/// Transition matrix of the table as doubles (exact: weights are < 2^53).
DenseMatrix transition_matrix(const fc::FailureTable& table);

/// Stationary distribution by Gaussian elimination on (P^T - I) with its last row replaced by the
/// normalisation sum(pi) = 1. Throws FailureInputError when it is not unique (more than one closed
/// class, e.g. an unreachable absorbing state).
std::vector<double> stationary_distribution(const DenseMatrix& p);

ChainAnalysis analyse_chain(const fc::FailureTable& table, std::uint32_t step_period_us);

/// "AIL_L+RUD", or "ground" for the empty mask.
std::string mask_name(std::uint8_t mask);

}  // namespace sim
