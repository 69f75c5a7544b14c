// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "shared/core/actuator.hpp"
#include "shared/failure/failure_table.hpp"
#include "shared/failure/joint_failure_table.hpp"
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

/// The joint chain (actuators and sensors) in the long run, solved exactly in double.
struct JointChainAnalysis {
  DenseMatrix matrix;
  std::vector<double> stationary;
  std::vector<double> dwell_s;  ///< mean dwell per state, s
  /// Per component (actuators, then sensors): the stationary fraction of time it is failed, and
  /// its mean failure length: that fraction over the rate of its onsets (steps from a state
  /// without it to one with it), s.
  std::array<double, fc::kComponentCount> failed_fraction{};
  std::array<double, fc::kComponentCount> failure_dwell_s{};
  double step_period_s = 1.0;
};

DenseMatrix transition_matrix(const fc::JointFailureTable& table);
JointChainAnalysis analyse_joint_chain(const fc::JointFailureTable& table,
                                       std::uint32_t step_period_us);

/// The sampler against the exact chain: `steps` bare steps of fc::JointFailureChain from ground
/// for `seed`; the largest |count - expected| / sigma over every edge (binomial within its row)
/// and over every state's occupancy (the Markov-chain variance from the fundamental matrix).
struct SamplerCheck {
  std::uint64_t steps = 0;
  double worst_edge_sigma = 0.0;
  double worst_occupancy_sigma = 0.0;
  std::size_t edges = 0;      ///< edges checked
  std::size_t off_edges = 0;  ///< draws that took a transition the matrix does not have
};
SamplerCheck check_joint_sampler(const fc::JointFailureTable& table, std::uint32_t seed,
                                 std::uint64_t steps);

/// "AIL_L+GPS", or "ground".
std::string component_mask_name(fc::ComponentMask mask);

}  // namespace sim
