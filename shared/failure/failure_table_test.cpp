// SPDX-License-Identifier: MIT
#include "shared/failure/failure_table.hpp"

#include "shared/failure/joint_failure_table.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <vector>

namespace {

using fc::FailureTable;
using fc::FailureTableError;
using fc::kProbabilityOne;

constexpr std::uint32_t kLoop = 300'000;
constexpr std::uint32_t kGround = 400'000;
// floor(0.3 * 2^32) = floor(1288490188.8); floor(0.4 * 2^32) = floor(1717986918.4).
constexpr std::uint64_t kWLoop = 1288490188ULL;
constexpr std::uint64_t kWGround = 1717986918ULL;

FailureTable default_table(std::uint8_t order = 3) {
  FailureTable t;
  EXPECT_TRUE(t.build_default(order, kLoop, kGround).ok());
  return t;
}

TEST(FailureTable, DefaultRulesGiveTheEighteenStatesInOrder) {
  const FailureTable t = default_table();
  // ground; singles AIL_L..RUD; doubles by mask value; triples by mask value (worked out by hand:
  // AIL_L=1 AIL_R=2 ELE=4 THR=8 RUD=16, skipping any set holding 1|2 or 4|8).
  const std::vector<std::uint8_t> expected{0,  1,  2,  4,  8,  16, 5,  6,  9,
                                           10, 17, 18, 20, 24, 21, 22, 25, 26};
  ASSERT_EQ(t.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(t.mask(i), expected[i]) << i;
  EXPECT_TRUE(t.validate().ok());
}

TEST(FailureTable, ExhaustiveRulesForEveryOrderAndSeveralProbabilities) {
  const std::array<std::pair<std::uint32_t, std::uint32_t>, 5> probs{
      {{300'000, 400'000}, {0, 0}, {1'000'000, 0}, {0, 1'000'000}, {333'333, 333'334}}};
  // States per order, counted by hand: 1 + 5, + 8 doubles, + 4 triples; no valid 4- or 5-sets.
  const std::array<std::size_t, 6> states_by_order{0, 6, 14, 18, 18, 18};
  for (std::uint8_t order = 1; order <= 5; ++order) {
    for (const auto& [loop, ground] : probs) {
      FailureTable t;
      const fc::FailureTableCheck c = t.build_default(order, loop, ground);
      // Degenerate probabilities (stay or ground = 1) may cut edges: reported, the table built.
      const bool full_reach = loop + ground < 1'000'000;
      const std::uint64_t all = (1ULL << t.size()) - 1U;
      if (full_reach) {
        ASSERT_TRUE(c.ok());
      } else {
        ASSERT_EQ(c.ok(), t.reachable_from_ground() == all);
        if (!c.ok()) {
          ASSERT_EQ(c.error, FailureTableError::Unreachable);
        }
      }
      ASSERT_EQ(t.size(), states_by_order[order]);
      for (std::size_t i = 0; i < t.size(); ++i) {
        const std::uint8_t m = t.mask(i);
        EXPECT_FALSE((m & 0x3U) == 0x3U) << "both ailerons in state " << i;
        EXPECT_FALSE((m & 0xCU) == 0xCU) << "ELE+THR in state " << i;
        EXPECT_LE(std::popcount(m), order);
        const FailureTable::Row& r = t.row(i);
        ASSERT_GT(r.count, 0U);
        EXPECT_EQ(r.cum[r.count - 1U], kProbabilityOne) << "row " << i;
        std::uint64_t sum = 0;
        for (std::size_t k = 0; k < r.count; ++k) {
          ASSERT_LT(r.to[k], t.size()) << "edge outside the table";
          const std::uint8_t target = t.mask(r.to[k]);
          const bool legal =
              r.to[k] == i || r.to[k] == 0 || std::popcount(unsigned(m ^ target)) == 1;
          EXPECT_TRUE(legal) << i << " -> " << int(r.to[k]);
          sum += t.weight(i, r.to[k]);
        }
        EXPECT_EQ(sum, kProbabilityOne);
      }
      if (full_reach) {
        EXPECT_EQ(t.reachable_from_ground(), all) << "order " << int(order);
      }
    }
  }
}

TEST(FailureTable, GroundRowSplitsTheRestOverSinglesWithTheRemainderFirst) {
  const FailureTable t = default_table();
  // rest = 2^32 - 1288490188 = 3006477108 = 5 * 601295421 + 3.
  EXPECT_EQ(t.weight(0, 0), kWLoop);
  for (std::size_t s = 1; s <= 5; ++s) EXPECT_EQ(t.weight(0, s), s <= 3 ? 601295422U : 601295421U);
  for (std::size_t s = 6; s < t.size(); ++s) EXPECT_EQ(t.weight(0, s), 0U);
}

TEST(FailureTable, SingleRowGoesToItsThreeDoublesEqually) {
  const FailureTable t = default_table();
  // AIL_L (state 1): doubles AIL_L+ELE (6), AIL_L+THR (8), AIL_L+RUD (10).
  // rest = 2^32 - 1288490188 - 1717986918 = 1288490190 = 3 * 429496730.
  EXPECT_EQ(t.weight(1, 1), kWLoop);
  EXPECT_EQ(t.weight(1, 0), kWGround);
  for (std::size_t s : {6U, 8U, 10U}) EXPECT_EQ(t.weight(1, s), 429496730U);
  EXPECT_EQ(t.row(1).count, 5U);
}

TEST(FailureTable, DoubleElevatorRudderHasFourNeighbours) {
  const FailureTable t = default_table();
  // ELE+RUD (state 12, mask 20): remove -> ELE (3), RUD (5); add -> +AIL_L (14), +AIL_R (15).
  // 1288490190 = 4 * 322122547 + 2: ELE and RUD (first in state order) get one unit more.
  ASSERT_EQ(t.mask(12), 20U);
  EXPECT_EQ(t.weight(12, 3), 322122548U);
  EXPECT_EQ(t.weight(12, 5), 322122548U);
  EXPECT_EQ(t.weight(12, 14), 322122547U);
  EXPECT_EQ(t.weight(12, 15), 322122547U);
  EXPECT_EQ(t.weight(12, 12), kWLoop);
  EXPECT_EQ(t.weight(12, 0), kWGround);
}

TEST(FailureTable, TripleOnlyRemovesOne) {
  const FailureTable t = default_table();
  // AIL_L+ELE+RUD (state 14, mask 21) -> AIL_L+ELE (6), AIL_L+RUD (10), ELE+RUD (12).
  for (std::size_t s : {6U, 10U, 12U}) EXPECT_EQ(t.weight(14, s), 429496730U);
  EXPECT_EQ(t.row(14).count, 5U);
}

TEST(FailureTable, OrderOneSendsTheRestToGround) {
  const FailureTable t = default_table(1);
  ASSERT_EQ(t.size(), 6U);
  for (std::size_t s = 1; s < 6; ++s) {
    EXPECT_EQ(t.weight(s, s), kWLoop);
    EXPECT_EQ(t.weight(s, 0), kProbabilityOne - kWLoop);
  }
}

TEST(FailureTable, SamplePicksTheFirstThresholdAboveTheDrawAtEveryEdge) {
  const FailureTable t = default_table();
  const FailureTable::Row& r = t.row(1);  // targets in state order: 0, 1, 6, 8, 10
  EXPECT_EQ(t.sample(1, 0U), 0U);
  EXPECT_EQ(t.sample(1, static_cast<std::uint32_t>(r.cum[0] - 1U)), 0U);
  EXPECT_EQ(t.sample(1, static_cast<std::uint32_t>(r.cum[0])), 1U);
  EXPECT_EQ(t.sample(1, static_cast<std::uint32_t>(r.cum[3])), 10U);
  EXPECT_EQ(t.sample(1, 0xFFFFFFFFU), 10U);
  // A row with one edge of weight 2^32.
  const FailureTable g;
  EXPECT_EQ(g.sample(0, 0xFFFFFFFFU), 0U);
  EXPECT_EQ(g.sample(0, 0U), 0U);
}

TEST(FailureTable, BadRuleParametersAreRejectedAndLeaveTheTable) {
  FailureTable t = default_table();
  EXPECT_EQ(t.build_default(0, kLoop, kGround).error, FailureTableError::BadOrder);
  EXPECT_EQ(t.build_default(6, kLoop, kGround).error, FailureTableError::BadOrder);
  EXPECT_EQ(t.build_default(3, 700'001, 300'000).error, FailureTableError::BadProbability);
  EXPECT_EQ(t.build_default(3, 1'000'001, 0).error, FailureTableError::BadProbability);
  EXPECT_EQ(t.size(), 18U);
}

// A two-state user table: ground <-> AIL_L, with p(0->1) = 1/4, p(1->0) = 1/2.
struct UserTable {
  std::vector<std::uint8_t> masks{0, 1};
  fc::FailureWeights w{};
  UserTable() {
    w[0][0] = 3 * (kProbabilityOne / 4);
    w[0][1] = kProbabilityOne / 4;
    w[1][0] = kProbabilityOne / 2;
    w[1][1] = kProbabilityOne / 2;
  }
};

TEST(FailureTable, UserTableBuildsAndSamples) {
  UserTable u;
  FailureTable t;
  ASSERT_TRUE(t.build(u.masks, u.w).ok());
  EXPECT_EQ(t.size(), 2U);
  EXPECT_EQ(t.sample(0, 0xBFFFFFFFU), 0U);
  EXPECT_EQ(t.sample(0, 0xC0000000U), 1U);
}

TEST(FailureTable, UserTableErrorsNameTheProblemAndTheState) {
  FailureTable t;
  {
    UserTable u;
    u.masks = {1, 0};
    EXPECT_EQ(t.build(u.masks, u.w).error, FailureTableError::GroundNotFirst);
  }
  {
    UserTable u;
    u.masks = {0, 3};
    const auto c = t.build(u.masks, u.w);
    EXPECT_EQ(c.error, FailureTableError::ForbiddenCombination);
    EXPECT_EQ(c.state, 1U);
  }
  {
    UserTable u;
    u.masks = {0, 12};
    EXPECT_EQ(t.build(u.masks, u.w).error, FailureTableError::ForbiddenCombination);
  }
  {
    UserTable u;
    u.masks = {0, 32};
    EXPECT_EQ(t.build(u.masks, u.w).error, FailureTableError::MaskOutOfRange);
  }
  {
    UserTable u;
    u.masks = {0, 1, 1};
    u.w[2][2] = kProbabilityOne;
    const auto c = t.build(u.masks, u.w);
    EXPECT_EQ(c.error, FailureTableError::DuplicateState);
    EXPECT_EQ(c.state, 2U);
    EXPECT_EQ(c.other, 1U);
  }
  {
    UserTable u;
    u.w[1][1] += 1;  // one unit too many
    const auto c = t.build(u.masks, u.w);
    EXPECT_EQ(c.error, FailureTableError::RowSum);
    EXPECT_EQ(c.state, 1U);
  }
  {
    UserTable u;
    u.w[0][0] = ~0ULL;  // would wrap a naive sum
    u.w[0][1] = 1 + (kProbabilityOne - ~0ULL);
    EXPECT_EQ(t.build(u.masks, u.w).error, FailureTableError::RowSum);
  }
  {
    UserTable u;
    u.masks = {0, 1, 2};
    u.w[2][2] = kProbabilityOne;  // state 2 (AIL_R) has no incoming edge
    const auto c = t.build(u.masks, u.w);
    EXPECT_EQ(c.error, FailureTableError::Unreachable);
    EXPECT_EQ(c.state, 2U);
    EXPECT_EQ(t.size(), 1U) << "rejected: the table is unchanged";
    const auto allowed = t.build(u.masks, u.w, true);
    EXPECT_EQ(allowed.error, FailureTableError::Unreachable) << "still reported";
    EXPECT_EQ(t.size(), 3U) << "accepted when allowed";
  }
  {
    std::vector<std::uint8_t> masks(33, 0);
    EXPECT_EQ(t.build(masks, fc::FailureWeights{}).error, FailureTableError::TooManyStates);
    EXPECT_EQ(t.build({}, fc::FailureWeights{}).error, FailureTableError::NoStates);
  }
  EXPECT_FALSE(fc::to_string(FailureTableError::ForbiddenCombination).empty());
}

}  // namespace

namespace {

// The 2023 module's table, derived by hand from what is known of its build_ttable(lp, gp):
//   e_1 = 1 - (lp + gp), e_2 = e_1 / 2, e_3 = e_1 / 3, g_e = (1 - lp) / 4;
//   NO_FAIL stays with lp and gives g_e to states 1..4 only (so RUD_GUM, 5, gets no edge);
//   every other row stays with lp and returns to NO_FAIL with gp, except INVALID_1/2 (to NO_FAIL
//   with 1) and MASSIVE_1/2 (to NO_FAIL with gp + e_1). The rest e_1 goes, per row, to:
//     LAIL, RAIL -> INVALID_1, ROLL_PITCH, ROLL_THRUST (e_3 each)
//     ELE -> INVALID_1, INVALID_2 (e_2);  THR -> ROLL_PITCH, PITCH_YAW (e_2)
//     RUD -> ROLL_THRUST, INVALID_2, PITCH_YAW (e_3)
//     ROLL_PITCH, PITCH_YAW -> MASSIVE_1; ROLL_THRUST, THRUST_YAW -> MASSIVE_2 (e_1)
//     ROLL_YAW -> MASSIVE_1, MASSIVE_2 (e_2)
// With lp 0.3, gp 0.4: e_1 0.3, e_2 0.15, e_3 0.1, g_e 0.175 (rows below in those units).
// Reachable from NO_FAIL: 1..4; then 6, 7, 8 (from 1, 2), 10 (from 3), 11 (from 4); then 13 (from
// 7, 11), 14 (from 8). Never reached: 5 RUD_GUM, 9 ROLL_YAW, 12 THRUST_YAW.
struct Edge {
  std::uint8_t to;
  double p;
};
const std::vector<std::vector<Edge>> kPaperRows{
    {{0, 0.3}, {1, 0.175}, {2, 0.175}, {3, 0.175}, {4, 0.175}},
    {{0, 0.4}, {1, 0.3}, {6, 0.1}, {7, 0.1}, {8, 0.1}},
    {{0, 0.4}, {2, 0.3}, {6, 0.1}, {7, 0.1}, {8, 0.1}},
    {{0, 0.4}, {3, 0.3}, {6, 0.15}, {10, 0.15}},
    {{0, 0.4}, {4, 0.3}, {7, 0.15}, {11, 0.15}},
    {{0, 0.4}, {5, 0.3}, {8, 0.1}, {10, 0.1}, {11, 0.1}},
    {{0, 1.0}},
    {{0, 0.4}, {7, 0.3}, {13, 0.3}},
    {{0, 0.4}, {8, 0.3}, {14, 0.3}},
    {{0, 0.4}, {9, 0.3}, {13, 0.15}, {14, 0.15}},
    {{0, 1.0}},
    {{0, 0.4}, {11, 0.3}, {13, 0.3}},
    {{0, 0.4}, {12, 0.3}, {14, 0.3}},
    {{0, 0.7}, {13, 0.3}},
    {{0, 0.7}, {14, 0.3}},
};

TEST(FailureTablePaper2023, RowsMatchTheHandDerivation) {
  FailureTable t;
  const fc::FailureTableCheck c = t.build_paper2023(kLoop, kGround);
  EXPECT_EQ(c.error, FailureTableError::Unreachable);
  EXPECT_EQ(c.state, 5U) << "RUD_GUM is the first unreachable state";
  ASSERT_EQ(t.size(), 15U);
  for (std::size_t i = 0; i < 15; ++i) {
    EXPECT_EQ(t.mask(i), fc::kPaper2023Masks[i]);
    std::vector<double> expected(15, 0.0);
    for (const Edge& e : kPaperRows[i]) expected[e.to] = e.p;
    std::uint64_t sum = 0;
    for (std::size_t j = 0; j < 15; ++j) {
      const double p = static_cast<double>(t.weight(i, j)) / static_cast<double>(kProbabilityOne);
      EXPECT_NEAR(p, expected[j], 1e-9)
          << fc::kPaper2023StateNames[i] << " -> " << fc::kPaper2023StateNames[j];
      sum += t.weight(i, j);
    }
    EXPECT_EQ(sum, kProbabilityOne) << "row " << i << " sums to exactly 2^32";
  }
  EXPECT_EQ(t.weight(1, 1), kWLoop);
  EXPECT_EQ(t.weight(1, 0), kWGround);
}

TEST(FailureTablePaper2023, ReachabilityIsTheModulesOwn) {
  FailureTable t;
  (void)t.build_paper2023(kLoop, kGround);
  const std::uint32_t reach = t.reachable_from_ground();
  for (std::size_t i = 0; i < 15; ++i) {
    const bool unreachable = i == 5 || i == 9 || i == 12;
    EXPECT_EQ(((reach >> i) & 1U) != 0, !unreachable) << fc::kPaper2023StateNames[i];
  }
}

TEST(FailureTablePaper2023, KeepsTheChannelPairsTheRulesForbid) {
  FailureTable t;
  (void)t.build_paper2023(kLoop, kGround);
  EXPECT_TRUE(fc::is_forbidden(t.mask(6)));   // INVALID_1: both "ailerons" = roll + pitch
  EXPECT_TRUE(fc::is_forbidden(t.mask(10)));  // INVALID_2: ELE + THR = yaw + throttle
  EXPECT_EQ(t.validate().error, FailureTableError::Unreachable) << "valid but for reachability";
  // A rules table built afterwards forbids them again.
  ASSERT_TRUE(t.build_default(3, kLoop, kGround).ok());
  EXPECT_FALSE(t.find(0b00011).has_value());
}

TEST(FailureTablePaper2023, RejectsBadProbabilities) {
  FailureTable t;
  EXPECT_EQ(t.build_paper2023(600'000, 500'000).error, FailureTableError::BadProbability);
  EXPECT_EQ(t.size(), 1U) << "unchanged";
}

}  // namespace

namespace {

// The sampling guide skips only edges whose threshold is <= the draw: at every threshold and every
// guide boundary (and one either side) the sample is the first edge whose threshold exceeds u.
template <class Table, class Cum>
void expect_guided_sample_is_first_threshold(const Table& t, Cum cum_of) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    const auto& r = t.row(i);
    std::vector<std::uint64_t> us;
    for (std::size_t k = 0; k < r.count; ++k) {
      const std::uint64_t c = cum_of(r, k);
      for (std::uint64_t d : {c - 1U, c, c + 1U}) us.push_back(d);
    }
    for (std::uint64_t g = 0; g < 16; ++g) {
      for (std::uint64_t d : {(g << 28U) - 1U, g << 28U, (g << 28U) + 1U}) us.push_back(d);
    }
    for (const std::uint64_t u64 : us) {
      if (u64 >= (std::uint64_t{1} << 32U)) continue;
      const auto u = static_cast<std::uint32_t>(u64);
      std::size_t k = 0;
      while (cum_of(r, k) <= u) ++k;
      ASSERT_EQ(t.sample(static_cast<std::uint8_t>(i), u), r.to[k]) << "row " << i << " u " << u;
    }
  }
}

TEST(FailureTable, GuidedSamplingTakesTheFirstEdgeAboveTheDraw) {
  fc::FailureTable a;
  ASSERT_TRUE(a.build_default(3, 300'000, 400'000).ok());
  auto cum = [](const fc::FailureTable::Row& r, std::size_t k) { return r.cum[k]; };
  expect_guided_sample_is_first_threshold(a, cum);
  ASSERT_TRUE(a.build_default(2, 50'000, 10'000).ok());
  expect_guided_sample_is_first_threshold(a, cum);
  ASSERT_FALSE(a.build_paper2023(300'000, 400'000).error == fc::FailureTableError::BadProbability);
  expect_guided_sample_is_first_threshold(a, cum);
  static fc::JointFailureTable j;
  fc::JointRules r{};
  r.sensor_weight_ppm = 3'000'000;
  ASSERT_TRUE(j.build(r).ok());
  expect_guided_sample_is_first_threshold(
      j, [](const fc::JointFailureTable::Row& row, std::size_t k) -> std::uint64_t {
        return k + 1U == row.count ? std::uint64_t{1} << 32U : std::uint64_t{row.cum[k]};
      });
}

}  // namespace
