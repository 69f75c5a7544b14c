// SPDX-License-Identifier: MIT
// Integer only (part of the Cortex-M3 no-float proof): joint table generation and checks.
#include "shared/failure/joint_failure_table.hpp"

#include <bit>

namespace fc {
namespace {

constexpr bool one_bit_apart(ComponentMask a, ComponentMask b) {
  return std::popcount(static_cast<unsigned>(a ^ b)) == 1;
}

constexpr std::uint64_t weight_of_ppm(std::uint32_t ppm) {
  return (std::uint64_t{ppm} << 32U) / kPpmOne;
}

/// Class weight of the neighbour that differs from `a` in component bit `changed`.
constexpr std::uint64_t class_weight(ComponentMask changed, const JointRules& r) {
  return (changed & kSensorComponents) != 0U ? r.sensor_weight_ppm : kPpmOne;
}

}  // namespace

JointFailureTable::JointFailureTable() {
  count_ = 1;
  masks_[0] = 0;
  rows_[0].count = 1;
  rows_[0].to[0] = 0;
}

FailureTableCheck JointFailureTable::build(const JointRules& rules) {
  if (rules.max_order < 1U || rules.max_order > kComponentCount || rules.max_actuators < 1U ||
      rules.max_actuators > kActuatorCount) {
    return {FailureTableError::BadOrder, 0, 0};
  }
  if (rules.p_loop_ppm > kPpmOne || rules.p_ground_ppm > kPpmOne - rules.p_loop_ppm ||
      rules.sensor_weight_ppm > kMaxSensorWeightPpm) {
    return {FailureTableError::BadProbability, 0, 0};
  }
  // Count first: a rule set with more states than the table holds changes nothing.
  std::size_t n = 0;
  for (unsigned m = 0; m <= kAllComponents; ++m) {
    if (joint_mask_valid(static_cast<ComponentMask>(m), rules)) ++n;
  }
  if (n > kMaxJointStates) return {FailureTableError::TooManyStates, 0, 0};

  rules_ = rules;
  n = 0;
  for (unsigned order = 0; order <= rules.max_order; ++order) {
    for (unsigned m = 0; m <= kAllComponents; ++m) {
      const auto mask = static_cast<ComponentMask>(m);
      if (std::popcount(m) == static_cast<int>(order) && joint_mask_valid(mask, rules)) {
        masks_[n++] = mask;
      }
    }
  }
  count_ = static_cast<std::uint8_t>(n);

  const std::uint64_t w_loop = weight_of_ppm(rules.p_loop_ppm);
  const std::uint64_t w_ground = weight_of_ppm(rules.p_ground_ppm);
  for (std::size_t i = 0; i < n; ++i) {
    // Dense over at most kMaxJointTargets targets: stay, ground, neighbours (in state order).
    std::array<std::uint8_t, kMaxJointTargets> to{};
    std::array<std::uint64_t, kMaxJointTargets> w{};
    std::array<std::uint64_t, kMaxJointTargets> c{};
    std::size_t k = 0;
    std::uint64_t c_sum = 0;
    std::uint64_t rest = kProbabilityOne - w_loop;
    if (i != 0) rest -= w_ground;
    for (std::size_t j = 0; j < n; ++j) {
      const bool neighbour = j != 0 && one_bit_apart(masks_[i], masks_[j]);
      if (j != i && j != 0 && !neighbour) continue;
      to[k] = static_cast<std::uint8_t>(j);
      w[k] = j == i ? w_loop : 0U;
      if (j == 0 && i != 0) w[k] += w_ground;
      if (neighbour) {
        c[k] = class_weight(static_cast<ComponentMask>(masks_[i] ^ masks_[j]), rules);
        c_sum += c[k];
      }
      ++k;
    }
    if (c_sum == 0U) {
      w[0] += rest;  // no neighbour to share with (or all of weight 0): the rest goes to ground
    } else {
      std::uint64_t given = 0;
      for (std::size_t e = 0; e < k; ++e) {
        const std::uint64_t part = rest * c[e] / c_sum;  // rest < 2^32, c <= 1e8: no overflow
        w[e] += part;
        given += part;
      }
      // The remainder (fewer units than there are neighbours), one unit each in state order.
      for (std::size_t e = 0; e < k && given < rest; ++e) {
        if (c[e] != 0U) {
          ++w[e];
          ++given;
        }
      }
    }
    Row& r = rows_[i];
    r = Row{};
    std::uint64_t cum = 0;
    for (std::size_t e = 0; e < k; ++e) {
      if (w[e] == 0U) continue;
      cum += w[e];
      r.to[r.count] = to[e];
      // The last threshold, 2^32, wraps to 0: sample() stops on it.
      r.cum[r.count] = static_cast<std::uint32_t>(cum);
      ++r.count;
    }
    for (std::size_t g = 0; g < kSampleGuideSize; ++g) {
      std::uint8_t e = 0;
      while (e + 1U < r.count && r.cum[e] <= (std::uint32_t{static_cast<std::uint32_t>(g)} << 28U))
        ++e;
      r.guide[g] = e;
    }
  }
  return validate();
}

FailureTableCheck JointFailureTable::validate() const {
  if (count_ == 0U) return {FailureTableError::NoStates, 0, 0};
  if (masks_[0] != 0U) return {FailureTableError::GroundNotFirst, 0, 0};
  for (std::size_t i = 0; i < count_; ++i) {
    const auto s = static_cast<std::uint8_t>(i);
    if ((masks_[i] & ~kAllComponents) != 0U) return {FailureTableError::MaskOutOfRange, s, 0};
    if (!joint_mask_valid(masks_[i], rules_))
      return {FailureTableError::ForbiddenCombination, s, 0};
    for (std::size_t j = 0; j < i; ++j) {
      if (masks_[j] == masks_[i]) {
        return {FailureTableError::DuplicateState, s, static_cast<std::uint8_t>(j)};
      }
    }
    const Row& r = rows_[i];
    bool ok = r.count != 0U;
    for (std::size_t k = 0; ok && k < r.count; ++k) {
      ok = r.to[k] < count_ && (k == 0 || r.to[k] > r.to[k - 1U]);
      // Thresholds strictly increase below 2^32 (every edge has a non-zero weight).
      if (ok && k + 1U < r.count) ok = k == 0 ? r.cum[k] > 0U : r.cum[k] > r.cum[k - 1U];
    }
    if (!ok) return {FailureTableError::RowSum, s, 0};
  }
  // Reachability from ground: breadth first over the sparse rows.
  std::array<bool, kMaxJointStates> seen{};
  std::array<std::uint8_t, kMaxJointStates> queue{};
  std::size_t head = 0;
  std::size_t tail = 0;
  seen[0] = true;
  queue[tail++] = 0;
  while (head < tail) {
    const Row& r = rows_[queue[head++]];
    for (std::size_t k = 0; k < r.count; ++k) {
      if (!seen[r.to[k]]) {
        seen[r.to[k]] = true;
        queue[tail++] = r.to[k];
      }
    }
  }
  for (std::size_t i = 0; i < count_; ++i) {
    if (!seen[i]) return {FailureTableError::Unreachable, static_cast<std::uint8_t>(i), 0};
  }
  return {};
}

std::uint64_t JointFailureTable::weight(std::size_t from, std::size_t to) const {
  const Row& r = rows_[from];
  for (std::size_t k = 0; k < r.count; ++k) {
    if (r.to[k] != to) continue;
    const std::uint64_t hi = k + 1U == r.count ? kProbabilityOne : std::uint64_t{r.cum[k]};
    const std::uint64_t lo = k == 0 ? 0U : std::uint64_t{r.cum[k - 1U]};
    return hi - lo;
  }
  return 0;
}

std::optional<std::uint8_t> JointFailureTable::find(ComponentMask mask) const {
  for (std::size_t i = 0; i < count_; ++i) {
    if (masks_[i] == mask) return static_cast<std::uint8_t>(i);
  }
  return std::nullopt;
}

}  // namespace fc
