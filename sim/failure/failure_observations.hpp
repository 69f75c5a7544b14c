// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "shared/failure/failure_table.hpp"

namespace sim {

/// One observation of the failure state: at `t_us` the failed actuators were `mask`.
struct FailureObservation {
  std::uint64_t t_us = 0;
  std::uint8_t mask = 0;
  std::uint64_t where = 0;  ///< line, entry or byte offset (ObservedSegment::where_kind)
};

/// A stretch of one file observed without a gap: the chain's steps fall at origin_us + k * period
/// (k = 1, 2, ...). Cell k is [origin + k T, origin + (k + 1) T): the state after step k.
struct ObservedSegment {
  std::string source;  ///< the file
  enum class Where : std::uint8_t { Line, Entry, Byte };
  Where where_kind = Where::Line;  ///< what FailureObservation::where counts
  std::uint64_t origin_us = 0;
  std::uint8_t initial_mask = 0;        ///< the state of cell 0 before any observation in it
  std::optional<std::uint64_t> end_us;  ///< end of the observed span (default: last observation)
  std::vector<FailureObservation> obs;  ///< non-decreasing times, all >= origin_us
};

/// "FILE:LINE", "FILE: entry N" or "FILE: byte N".
std::string where_text(const ObservedSegment& s, std::uint64_t where);

/// Where a transition was first seen.
struct TransitionSite {
  std::uint32_t segment = 0;
  std::uint64_t where = 0;
};

/// Steps counted on the chain's grid, by mask: n[from][to] (masks are 5-bit, so 32 x 32).
struct TransitionCounts {
  std::array<std::array<std::uint64_t, fc::kMaxFailureStates>, fc::kMaxFailureStates> n{};
  std::array<std::array<TransitionSite, fc::kMaxFailureStates>, fc::kMaxFailureStates> first{};
  std::uint32_t observed_masks = 0;  ///< bit m: mask m held some cell
  std::uint64_t steps = 0;           ///< transitions counted (self-loops included)
  std::uint64_t cells = 0;
  std::uint64_t observations = 0;
  std::uint64_t collapsed = 0;  ///< state changes lost because a cell held more than one
  std::size_t segments = 0;
  std::uint64_t from_ground = 0;  ///< steps whose from-state is ground
  /// Per segment: the state of its cell 0 and its steps (what a simulation of the data needs).
  std::vector<std::pair<std::uint8_t, std::uint64_t>> segment_steps;
};

/// Aggregates observations to the step grid. The rule: an observation at t belongs to cell
/// floor((t - origin) / T); a cell takes the state of its last observation; a cell with none holds
/// the previous cell's state; each pair of consecutive cells of a segment is one step. A segment
/// ends at its end_us (or its last observation); nothing is counted across segments.
TransitionCounts count_transitions(std::span<const ObservedSegment> segments,
                                   std::uint32_t step_period_us);

}  // namespace sim
