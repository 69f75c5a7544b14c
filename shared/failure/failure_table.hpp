// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "shared/core/actuator.hpp"

namespace fc {

/// Every subset of the 5 actuators fits: the table never needs more states than this.
inline constexpr std::size_t kMaxFailureStates = std::size_t{1} << kActuatorCount;
/// Probability 1 in the chain's integer scale: a row's weights sum to exactly this.
inline constexpr std::uint64_t kProbabilityOne = std::uint64_t{1} << 32U;
/// Probability 1 in parts per million, the scale of the rule parameters p_loop and p_ground.
inline constexpr std::uint32_t kPpmOne = 1'000'000;
/// Entries of a row's sampling guide: one per top 4 bits of the draw.
inline constexpr std::size_t kSampleGuideSize = 16;
/// Masks with bits outside the 5 actuators are invalid.
inline constexpr std::uint8_t kAllActuatorsMask = (1U << kActuatorCount) - 1U;

/// Pairs that may never fail together: both ailerons, and elevator with throttle (SPEC).
inline constexpr std::array<std::uint8_t, 2> kForbiddenPairs{
    static_cast<std::uint8_t>(bit_of(Actuator::AilL) | bit_of(Actuator::AilR)),
    static_cast<std::uint8_t>(bit_of(Actuator::Ele) | bit_of(Actuator::Thr))};

/// True when a mask contains a forbidden pair.
constexpr bool is_forbidden(std::uint8_t mask) {
  for (const std::uint8_t pair : kForbiddenPairs) {
    if ((mask & pair) == pair) return true;
  }
  return false;
}

/// The 2023 module's states in its order, as masks (bit i = index i of AIL_L, AIL_R, ELE, THR,
/// RUD): NO_FAIL, LAIL, RAIL, ELE, THR, RUD, INVALID_1, ROLL_PITCH, ROLL_THRUST, ROLL_YAW,
/// INVALID_2, PITCH_YAW, THRUST_YAW, MASSIVE_1, MASSIVE_2.
inline constexpr std::array<std::uint8_t, 15> kPaper2023Masks{
    0b00000, 0b00001, 0b00010, 0b00100, 0b01000, 0b10000, 0b00011, 0b00101,
    0b01001, 0b10001, 0b01100, 0b10100, 0b11000, 0b10101, 0b11001};
inline constexpr std::array<std::string_view, 15> kPaper2023StateNames{
    "NO_FAIL",   "LAIL_GUM",  "RAIL_GUM",   "ELE_GUM",     "THR_GUM",
    "RUD_GUM",   "INVALID_1", "ROLL_PITCH", "ROLL_THRUST", "ROLL_YAW",
    "INVALID_2", "PITCH_YAW", "THRUST_YAW", "MASSIVE_1",   "MASSIVE_2"};

enum class FailureTableError : std::uint8_t {
  None,
  NoStates,              ///< the table is empty
  TooManyStates,         ///< more than kMaxFailureStates
  GroundNotFirst,        ///< state 0 must be the empty mask (no failure)
  MaskOutOfRange,        ///< a mask has bits beyond the 5 actuators
  DuplicateState,        ///< two states have the same mask
  ForbiddenCombination,  ///< a state fails both ailerons or elevator and throttle
  BadOrder,              ///< max_order outside [1, 5]
  BadProbability,        ///< p_loop + p_ground > 1 (ppm)
  RowSum,                ///< a row's weights do not sum to exactly 2^32
  BadSensorEffect,       ///< a sensor effect its sensor does not have (kSensorEffectChoices)
  Unreachable,           ///< a state cannot be reached from ground (reported last: may be accepted)
};

std::string_view to_string(FailureTableError e);

/// Outcome of building or validating a table: the first problem and the states it concerns.
struct FailureTableCheck {
  FailureTableError error = FailureTableError::None;
  std::uint8_t state = 0;  ///< offending state (row), if any
  std::uint8_t other = 0;  ///< second state (duplicate), if any
  constexpr bool ok() const { return error == FailureTableError::None; }
};

/// Dense transition weights in 2^-32 units, [from][to]; only the first size() rows/columns count.
using FailureWeights = std::array<std::array<std::uint64_t, kMaxFailureStates>, kMaxFailureStates>;

/// The states of the compound failure chain (each a mask of failed actuators, bit i = actuator i)
/// and its transition rows as cumulative integer thresholds. Integer only: the same table, to the
/// bit, on every platform. Default-constructed it is ground alone, staying with probability 1.
class FailureTable {
 public:
  /// One row, sparse: the targets with non-zero probability, in ascending state order, and the
  /// cumulative weights. cum[count - 1] == 2^32, so sampling always finds an edge.
  struct Row {
    std::uint8_t count = 0;
    std::array<std::uint8_t, kMaxFailureStates> to{};
    std::array<std::uint64_t, kMaxFailureStates> cum{};
    /// guide[g]: the first edge whose threshold exceeds g * 2^28, so that a draw u starts its walk
    /// at guide[u >> 28] (every edge before it has a threshold <= u): the same edge, fewer steps.
    std::array<std::uint8_t, kSampleGuideSize> guide{};
  };

  FailureTable();

  /// SPEC's rules. States: every subset of at most max_order actuators with no forbidden pair,
  /// ordered by number of failures, then by mask value (ground, AIL_L, AIL_R, ELE, THR, RUD, ...).
  /// Rows, with p_loop and p_ground in ppm:
  ///   ground: stay w(p_loop); the rest split equally over the singles.
  ///   other:  stay w(p_loop); ground w(p_ground); the rest split equally over the valid non-ground
  ///           neighbours (one actuator added or removed); with none, the rest goes to ground.
  /// w(p) = floor(p * 2^32 / 10^6); "the rest" = 2^32 minus the explicit weights, split as
  /// floor(rest / n) with the remainder given one unit each to the first targets in state order.
  /// On a parameter error the table is left unchanged. Degenerate probabilities (p_loop or
  /// p_ground = 1) leave states unreachable: the table is built and Unreachable is returned.
  FailureTableCheck build_default(std::uint8_t max_order, std::uint32_t p_loop_ppm,
                                  std::uint32_t p_ground_ppm);

  /// The 15-state table of the 2023 failure module, built from p_loop (lp) and p_ground (gp) in
  /// ppm exactly as that module builds it, unreachable states and all (see kPaper2023Masks and
  /// failure_table.cpp). Its masks include both ailerons and elevator with throttle: the module
  /// meant them as control channels (roll + pitch, yaw + throttle), so this table is exempt from
  /// the forbidden pairs. Returns Unreachable (state 5, RUD) for lp + gp < 1.
  FailureTableCheck build_paper2023(std::uint32_t p_loop_ppm, std::uint32_t p_ground_ppm);

  /// A user table: masks[0] must be ground; weights[i][j] for i, j < masks.size(). Everything
  /// validate() checks is checked before it replaces the current table; unreachable states are
  /// accepted when allowed (the Unreachable result is still returned, naming the first one).
  FailureTableCheck build(std::span<const std::uint8_t> masks, const FailureWeights& weights,
                          bool allow_unreachable = false);

  /// Full structural check of the current table (everything build() checks).
  FailureTableCheck validate() const;

  /// Bit i set when state i is reachable from ground (state 0).
  std::uint32_t reachable_from_ground() const;

  std::size_t size() const { return count_; }
  std::uint8_t mask(std::size_t state) const { return masks_[state]; }
  const Row& row(std::size_t state) const { return rows_[state]; }
  /// Transition weight from -> to in 2^-32 units (0 when there is no edge).
  std::uint64_t weight(std::size_t from, std::size_t to) const;
  std::optional<std::uint8_t> find(std::uint8_t mask) const;

  /// Next state from `from` for a uniform draw u: the first edge whose cumulative weight exceeds u.
  std::uint8_t sample(std::uint8_t from, std::uint32_t u) const {
    // Every row of a state has an edge (build and validate refuse a row that does not).
    const Row& r = rows_[from];
    // The walk compares the thresholds' low 32-bit words (one load each on a 32-bit core). Every
    // threshold but the last is in [1, 2^32), so low - 1 < u is low <= u; the last, 2^32, has the
    // low word 0 and low - 1 wraps to 2^32 - 1, never below u: the walk stops there at the latest
    // without a bound check per edge.
    const std::uint64_t* c = &r.cum[r.guide[u >> 28U]];
    while (static_cast<std::uint32_t>(*c) - 1U < u) ++c;
    return r.to[static_cast<std::size_t>(c - r.cum.data())];
  }

 private:
  static FailureTableCheck check_masks(std::span<const std::uint8_t> masks,
                                       bool allow_forbidden = false);
  static FailureTableCheck first_unreachable(std::size_t n, std::uint32_t reach);
  /// Row i from dense weights over the current count_ states (zero weights are no edge).
  void set_row(std::size_t i, const std::array<std::uint64_t, kMaxFailureStates>& w);

  std::uint8_t count_ = 0;
  bool allow_forbidden_ = false;  ///< the 2023 table only
  std::array<std::uint8_t, kMaxFailureStates> masks_{};
  std::array<Row, kMaxFailureStates> rows_{};
};

}  // namespace fc
