// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "shared/failure/failure_component.hpp"
#include "shared/failure/failure_table.hpp"

namespace fc {

/// The joint chain's rules: the actuator chain's (p_loop, p_ground, its most actuators, its
/// forbidden pairs) and the sensors' (a total order, at most one attitude-critical sensor, a
/// sensor neighbour's weight relative to an actuator neighbour's in the split of "the rest").
struct JointRules {
  std::uint8_t max_order = 3;      ///< most components (actuators + sensors) failed at once
  std::uint8_t max_actuators = 3;  ///< most actuators failed at once (FW_AF_MAX_ORDER)
  std::uint32_t p_loop_ppm = 300'000;
  std::uint32_t p_ground_ppm = 400'000;
  /// Class weight of a sensor neighbour, an actuator neighbour's being kPpmOne (equal split).
  std::uint32_t sensor_weight_ppm = kPpmOne;
};

/// Largest sensor class weight: 100 times an actuator's (keeps rest * weight below 2^64).
inline constexpr std::uint32_t kMaxSensorWeightPpm = 100U * kPpmOne;
/// Room for the default rules (184 states at order 3) with some to spare; indices fit a byte.
inline constexpr std::size_t kMaxJointStates = 192;
/// A row's targets: stay, ground and one neighbour per component.
inline constexpr std::size_t kMaxJointTargets = 2 + kComponentCount;

/// True when a joint mask breaks no forbidden set and no order limit of `r`.
constexpr bool joint_mask_valid(ComponentMask m, const JointRules& r) {
  auto bits = [](unsigned v) {
    unsigned n = 0;
    for (; v != 0U; v &= v - 1U) ++n;
    return n;
  };
  if ((m & ~kAllComponents) != 0U) return false;
  if (bits(m) > r.max_order || bits(m & kActuatorComponents) > r.max_actuators) return false;
  for (const ComponentLimit& l : kForbiddenSets) {
    if (bits(m & l.set) > l.most) return false;
  }
  return true;
}

/// The joint chain over actuators and sensors: each state a set of failed components (bits 0..4
/// the actuators, 5..10 the sensors), generated from JointRules by the actuator chain's rule
/// generalised: ground stays w(p_loop) and splits the rest over the singles; any other state
/// stays w(p_loop), returns to ground w(p_ground) and splits the rest over its valid non-ground
/// neighbours (one component added or removed), or gives it to ground when it has none. The rest
/// is split by class weight c_j (kPpmOne for an actuator neighbour, sensor_weight_ppm for a sensor
/// one): floor(rest * c_j / sum c) each, the remainder one unit each to the first targets in state
/// order; with equal weights this is the actuator chain's floor(rest / n) split, to the unit.
/// States are ordered by number of failures, then mask value, so a joint table without sensors
/// equals the actuator chain's table state for state and weight for weight. Integer only.
class JointFailureTable {
 public:
  /// Sparse row: targets in state order and cumulative thresholds; the last target's threshold
  /// is 2^32 (not stored), so sampling always ends on an edge.
  struct Row {
    std::uint8_t count = 0;
    std::array<std::uint8_t, kMaxJointTargets> to{};
    std::array<std::uint32_t, kMaxJointTargets> cum{};
    /// As FailureTable::Row::guide: the walk for a draw u starts at guide[u >> 28].
    std::array<std::uint8_t, kSampleGuideSize> guide{};
  };

  /// Ground alone, staying with probability 1.
  JointFailureTable();

  /// Builds from the rules; on a rule error (BadOrder, BadProbability, TooManyStates) the table
  /// is left unchanged. Degenerate probabilities leave states unreachable: built, Unreachable.
  FailureTableCheck build(const JointRules& rules);
  /// Everything build() guarantees: masks valid for the rules and unique, ground first, rows
  /// summing to 2^32 with increasing thresholds, every state reachable.
  FailureTableCheck validate() const;

  std::size_t size() const { return count_; }
  ComponentMask mask(std::size_t state) const { return masks_[state]; }
  const Row& row(std::size_t state) const { return rows_[state]; }
  const JointRules& rules() const { return rules_; }
  /// Transition weight from -> to in 2^-32 units (0 when there is no edge).
  std::uint64_t weight(std::size_t from, std::size_t to) const;
  std::optional<std::uint8_t> find(ComponentMask mask) const;

  /// Next state from `from` for a uniform draw u: the first edge whose threshold exceeds u.
  std::uint8_t sample(std::uint8_t from, std::uint32_t u) const {
    const Row& r = rows_[from];
    // As FailureTable::sample: the thresholds but the last are in [1, 2^32) and the last is
    // stored as 0 (2^32 wrapped), so cum - 1 < u is cum <= u before it and false on it: the walk
    // stops on the last edge at the latest without a bound check per edge.
    const std::uint32_t* c = &r.cum[r.guide[u >> 28U]];
    while (*c - 1U < u) ++c;
    return r.to[static_cast<std::size_t>(c - r.cum.data())];
  }

 private:
  std::uint8_t count_ = 0;
  JointRules rules_{};
  std::array<ComponentMask, kMaxJointStates> masks_{};
  std::array<Row, kMaxJointStates> rows_{};
};

}  // namespace fc
