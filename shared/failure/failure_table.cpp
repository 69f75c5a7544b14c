// SPDX-License-Identifier: MIT
// Integer only (part of the Cortex-M3 no-float proof): table generation, checks, thresholds.
#include "shared/failure/failure_table.hpp"

namespace fc {
namespace {

constexpr unsigned popcount(std::uint8_t m) {
  unsigned n = 0;
  for (; m != 0U; m = static_cast<std::uint8_t>(m & (m - 1U))) ++n;
  return n;
}

constexpr bool one_bit_apart(std::uint8_t a, std::uint8_t b) {
  return popcount(a ^ b) == 1U;
}

/// Weight of a ppm probability: floor(p * 2^32 / 1e6). p <= 1e6, so p * 2^32 < 2^52: no overflow.
constexpr std::uint64_t weight_of_ppm(std::uint32_t ppm) {
  return (std::uint64_t{ppm} << 32U) / kPpmOne;
}

/// Splits `total` over `n` targets: floor(total / n) each, one extra unit to the first
/// (total mod n) in order, so the parts sum exactly to total.
constexpr std::uint64_t share(std::uint64_t total, std::size_t n, std::size_t k) {
  const std::uint64_t base = total / n;
  return base + ((k < total % n) ? 1U : 0U);
}

/// Bit i set when state i is reachable from state 0, given edge(i, j) -> bool. Closure by rounds:
/// at most n rounds of n x n checks (init only).
template <class Edge>
std::uint32_t reachable(std::size_t n, Edge edge) {
  std::uint32_t reach = 1U;
  for (std::size_t round = 0; round < n; ++round) {
    std::uint32_t next = reach;
    for (std::size_t i = 0; i < n; ++i) {
      if ((reach & (std::uint32_t{1} << i)) == 0U) continue;
      for (std::size_t j = 0; j < n; ++j) {
        if (edge(i, j)) next |= std::uint32_t{1} << j;
      }
    }
    if (next == reach) break;
    reach = next;
  }
  return reach;
}

}  // namespace

std::string_view to_string(FailureTableError e) {
  switch (e) {
    case FailureTableError::None:
      return "ok";
    case FailureTableError::NoStates:
      return "the table has no states";
    case FailureTableError::TooManyStates:
      return "more states than the table holds";
    case FailureTableError::GroundNotFirst:
      return "state 0 must be ground (no failed actuator)";
    case FailureTableError::MaskOutOfRange:
      return "mask names an actuator that does not exist";
    case FailureTableError::DuplicateState:
      return "the same set of actuators appears twice";
    case FailureTableError::ForbiddenCombination:
      return "forbidden combination (both ailerons, or elevator with throttle)";
    case FailureTableError::BadOrder:
      return "max order must be in [1, 5]";
    case FailureTableError::BadProbability:
      return "p_loop + p_ground exceeds 1";
    case FailureTableError::RowSum:
      return "row does not sum to one";
    case FailureTableError::BadSensorEffect:
      return "a sensor effect its sensor does not have";
    case FailureTableError::Unreachable:
      return "state is unreachable from ground";
  }
  return "unknown error";
}

FailureTable::FailureTable() {
  count_ = 1;
  masks_[0] = 0;
  rows_[0].count = 1;
  rows_[0].to[0] = 0;
  rows_[0].cum[0] = kProbabilityOne;
}

FailureTableCheck FailureTable::build_default(std::uint8_t max_order, std::uint32_t p_loop_ppm,
                                              std::uint32_t p_ground_ppm) {
  if (max_order < 1U || max_order > kActuatorCount) return {FailureTableError::BadOrder, 0, 0};
  if (p_loop_ppm > kPpmOne || p_ground_ppm > kPpmOne - p_loop_ppm) {
    return {FailureTableError::BadProbability, 0, 0};
  }

  allow_forbidden_ = false;
  std::size_t n = 0;
  for (unsigned order = 0; order <= max_order; ++order) {
    for (unsigned m = 0; m <= kAllActuatorsMask; ++m) {
      const auto mask = static_cast<std::uint8_t>(m);
      if (popcount(mask) == order && !is_forbidden(mask)) masks_[n++] = mask;
    }
  }
  count_ = static_cast<std::uint8_t>(n);

  const std::uint64_t w_loop = weight_of_ppm(p_loop_ppm);
  const std::uint64_t w_ground = weight_of_ppm(p_ground_ppm);
  for (std::size_t i = 0; i < n; ++i) {
    // Targets sharing "the rest": singles from ground, non-ground neighbours otherwise.
    std::size_t n_shared = 0;
    for (std::size_t j = 1; j < n; ++j) {
      if (one_bit_apart(masks_[i], masks_[j])) ++n_shared;
    }
    std::array<std::uint64_t, kMaxFailureStates> w{};
    w[i] = w_loop;
    std::uint64_t rest = kProbabilityOne - w_loop;
    if (i != 0) {
      w[0] = w_ground;
      rest -= w_ground;
    }
    if (n_shared == 0) {
      w[0] += rest;  // SPEC: with no such neighbour the rest goes to ground (ground: it stays)
    } else {
      std::size_t k = 0;
      for (std::size_t j = 1; j < n; ++j) {
        if (one_bit_apart(masks_[i], masks_[j])) w[j] += share(rest, n_shared, k++);
      }
    }
    set_row(i, w);
  }
  return validate();
}

FailureTableCheck FailureTable::build_paper2023(std::uint32_t p_loop_ppm,
                                                std::uint32_t p_ground_ppm) {
  if (p_loop_ppm > kPpmOne || p_ground_ppm > kPpmOne - p_loop_ppm) {
    return {FailureTableError::BadProbability, 0, 0};
  }
  // The module's rows (lp stay, gp to NO_FAIL, e_k = (1 - lp - gp) / k, g_e = (1 - lp) / 4), with
  // its index slips kept: its NO_FAIL row covers states 1..4 only (so RUD, 5, has no edge in), and
  // the ELE, THR and RUD rows name the neighbours one would expect of other rows. Shares of a
  // rest follow build_default's rule (floor, remainder one unit to the first targets).
  const std::uint64_t lp = weight_of_ppm(p_loop_ppm);
  const std::uint64_t gp = weight_of_ppm(p_ground_ppm);
  const std::uint64_t rest_ground = kProbabilityOne - lp;  // NO_FAIL's g_e * 4
  const std::uint64_t rest = kProbabilityOne - lp - gp;    // e_1
  struct Spec {
    std::uint8_t ground;  // 0: gp, 1: 1, 2: gp + e_1
    std::array<std::uint8_t, 3> to;
    std::uint8_t n;  // targets sharing e_1
  };
  constexpr std::uint8_t kNone = 0xFF;
  constexpr std::array<Spec, 15> kRows{{
      {0, {kNone, kNone, kNone}, 0},  // NO_FAIL: below (g_e to 1..4, none to 5)
      {0, {6, 7, 8}, 3},              // LAIL -> INVALID_1, ROLL_PITCH, ROLL_THRUST (e_3)
      {0, {6, 7, 8}, 3},              // RAIL -> the same
      {0, {6, 10, kNone}, 2},         // ELE -> INVALID_1, INVALID_2 (e_2)
      {0, {7, 11, kNone}, 2},         // THR -> ROLL_PITCH, PITCH_YAW (e_2)
      {0, {8, 10, 11}, 3},            // RUD -> ROLL_THRUST, INVALID_2, PITCH_YAW (e_3)
      {1, {kNone, kNone, kNone}, 0},  // INVALID_1 -> NO_FAIL with 1
      {0, {13, kNone, kNone}, 1},     // ROLL_PITCH -> MASSIVE_1 (e_1)
      {0, {14, kNone, kNone}, 1},     // ROLL_THRUST -> MASSIVE_2
      {0, {13, 14, kNone}, 2},        // ROLL_YAW -> MASSIVE_1, MASSIVE_2 (e_2)
      {1, {kNone, kNone, kNone}, 0},  // INVALID_2 -> NO_FAIL with 1
      {0, {13, kNone, kNone}, 1},     // PITCH_YAW -> MASSIVE_1
      {0, {14, kNone, kNone}, 1},     // THRUST_YAW -> MASSIVE_2
      {2, {kNone, kNone, kNone}, 0},  // MASSIVE_1 -> NO_FAIL with gp + e_1
      {2, {kNone, kNone, kNone}, 0},  // MASSIVE_2 -> NO_FAIL with gp + e_1
  }};
  count_ = static_cast<std::uint8_t>(kPaper2023Masks.size());
  allow_forbidden_ = true;
  for (std::size_t i = 0; i < count_; ++i) masks_[i] = kPaper2023Masks[i];
  for (std::size_t i = 0; i < count_; ++i) {
    std::array<std::uint64_t, kMaxFailureStates> w{};
    const Spec& r = kRows[i];
    if (i == 0) {
      w[0] = lp;
      for (std::size_t k = 0; k < 4; ++k) w[1 + k] = share(rest_ground, 4, k);
    } else if (r.ground == 1) {
      w[0] = kProbabilityOne;
    } else {
      w[i] = lp;
      w[0] = r.ground == 2 ? rest_ground : gp;
      for (std::size_t k = 0; k < r.n; ++k) w[r.to[k]] += share(rest, r.n, k);
    }
    set_row(i, w);
  }
  return validate();
}

FailureTableCheck FailureTable::build(std::span<const std::uint8_t> masks,
                                      const FailureWeights& weights, bool allow_unreachable) {
  const std::size_t n = masks.size();
  if (const FailureTableCheck c = check_masks(masks); !c.ok()) return c;
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t sum = 0;
    for (std::size_t j = 0; j < n; ++j) {
      // Saturate so an absurd weight cannot wrap the sum back into range.
      const std::uint64_t wij = weights[i][j];
      sum = (wij > kProbabilityOne || sum > kProbabilityOne) ? kProbabilityOne + 1U : sum + wij;
    }
    if (sum != kProbabilityOne) return {FailureTableError::RowSum, static_cast<std::uint8_t>(i), 0};
  }
  const std::uint32_t reach =
      reachable(n, [&](std::size_t i, std::size_t j) { return weights[i][j] != 0U; });
  const FailureTableCheck reach_check = first_unreachable(n, reach);
  if (!reach_check.ok() && !allow_unreachable) return reach_check;

  count_ = static_cast<std::uint8_t>(n);
  allow_forbidden_ = false;
  for (std::size_t i = 0; i < n; ++i) {
    masks_[i] = masks[i];
    set_row(i, weights[i]);
  }
  return reach_check;
}

void FailureTable::set_row(std::size_t i, const std::array<std::uint64_t, kMaxFailureStates>& w) {
  Row& r = rows_[i];
  r = Row{};
  std::uint64_t cum = 0;
  for (std::size_t j = 0; j < count_; ++j) {
    if (w[j] == 0U) continue;
    cum += w[j];
    r.to[r.count] = static_cast<std::uint8_t>(j);
    r.cum[r.count] = cum;
    ++r.count;
  }
  for (std::size_t g = 0; g < kSampleGuideSize; ++g) {
    std::uint8_t k = 0;
    while (k + 1U < r.count && r.cum[k] <= (std::uint64_t{g} << 28U)) ++k;
    r.guide[g] = k;
  }
}

FailureTableCheck FailureTable::check_masks(std::span<const std::uint8_t> masks,
                                            bool allow_forbidden) {
  if (masks.empty()) return {FailureTableError::NoStates, 0, 0};
  if (masks.size() > kMaxFailureStates) return {FailureTableError::TooManyStates, 0, 0};
  if (masks[0] != 0U) return {FailureTableError::GroundNotFirst, 0, 0};
  for (std::size_t i = 0; i < masks.size(); ++i) {
    const auto s = static_cast<std::uint8_t>(i);
    if ((masks[i] & ~kAllActuatorsMask) != 0U) return {FailureTableError::MaskOutOfRange, s, 0};
    if (!allow_forbidden && is_forbidden(masks[i]))
      return {FailureTableError::ForbiddenCombination, s, 0};
    for (std::size_t j = 0; j < i; ++j) {
      if (masks[j] == masks[i]) {
        return {FailureTableError::DuplicateState, s, static_cast<std::uint8_t>(j)};
      }
    }
  }
  return {};
}

FailureTableCheck FailureTable::first_unreachable(std::size_t n, std::uint32_t reach) {
  for (std::size_t i = 0; i < n; ++i) {
    if ((reach & (std::uint32_t{1} << i)) == 0U) {
      return {FailureTableError::Unreachable, static_cast<std::uint8_t>(i), 0};
    }
  }
  return {};
}

FailureTableCheck FailureTable::validate() const {
  if (const FailureTableCheck c = check_masks({masks_.data(), count_}, allow_forbidden_); !c.ok())
    return c;
  for (std::size_t i = 0; i < count_; ++i) {
    const Row& r = rows_[i];
    bool ok = r.count != 0 && r.cum[r.count - 1U] == kProbabilityOne;
    for (std::size_t k = 0; ok && k < r.count; ++k) {
      ok = r.to[k] < count_ && r.cum[k] > (k == 0 ? 0U : r.cum[k - 1U]);
    }
    if (!ok) return {FailureTableError::RowSum, static_cast<std::uint8_t>(i), 0};
  }
  return first_unreachable(count_, reachable_from_ground());
}

std::uint32_t FailureTable::reachable_from_ground() const {
  return reachable(count_, [this](std::size_t i, std::size_t j) { return weight(i, j) != 0U; });
}

std::uint64_t FailureTable::weight(std::size_t from, std::size_t to) const {
  const Row& r = rows_[from];
  for (std::size_t k = 0; k < r.count; ++k) {
    if (r.to[k] == to) return r.cum[k] - (k == 0 ? 0U : r.cum[k - 1U]);
  }
  return 0;
}

std::optional<std::uint8_t> FailureTable::find(std::uint8_t mask) const {
  for (std::size_t i = 0; i < count_; ++i) {
    if (masks_[i] == mask) return static_cast<std::uint8_t>(i);
  }
  return std::nullopt;
}

}  // namespace fc
