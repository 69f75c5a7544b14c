// SPDX-License-Identifier: MIT
#include "shared/failure/joint_failure_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "shared/failure/failure_chain.hpp"
#include "shared/failure/failure_golden.hpp"

namespace {

using fc::ComponentMask;
using fc::JointFailureTable;
using fc::JointRules;

constexpr std::uint64_t kOne = std::uint64_t{1} << 32U;
constexpr std::uint32_t kSecond = 1'000'000;

// Written from the documented rules, not from the code: bits 0..4 AIL_L AIL_R ELE THR RUD, 5..10
// GPS ARSP BARO MAG GYRO ACC.
bool reference_valid(unsigned m, const JointRules& r) {
  const unsigned act = m & 31U;
  const unsigned att = m & ((1U << 8) | (1U << 9) | (1U << 10));
  return m < 2048U && std::popcount(m) <= r.max_order && std::popcount(act) <= r.max_actuators &&
         (act & 3U) != 3U && (act & 12U) != 12U && std::popcount(att) <= 1;
}

std::vector<unsigned> reference_masks(const JointRules& r) {
  std::vector<unsigned> out;
  for (unsigned m = 0; m < 2048U; ++m) {
    if (reference_valid(m, r)) out.push_back(m);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](unsigned a, unsigned b) { return std::popcount(a) < std::popcount(b); });
  return out;
}

std::vector<std::vector<std::uint64_t>> reference_weights(const std::vector<unsigned>& masks,
                                                          const JointRules& r) {
  const std::size_t n = masks.size();
  const std::uint64_t stay = (std::uint64_t{r.p_loop_ppm} << 32U) / 1'000'000U;
  const std::uint64_t ground = (std::uint64_t{r.p_ground_ppm} << 32U) / 1'000'000U;
  std::vector<std::vector<std::uint64_t>> w(n, std::vector<std::uint64_t>(n, 0));
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::size_t> nb;
    std::vector<std::uint64_t> cls;
    std::uint64_t sum = 0;
    for (std::size_t j = 1; j < n; ++j) {
      const unsigned d = masks[i] ^ masks[j];
      if (std::popcount(d) != 1) continue;
      nb.push_back(j);
      cls.push_back(d >= 32U ? r.sensor_weight_ppm : 1'000'000U);
      sum += cls.back();
    }
    w[i][i] += stay;
    const std::uint64_t rest = i == 0 ? kOne - stay : kOne - stay - ground;
    if (i != 0) w[i][0] += ground;
    if (sum == 0) {
      w[i][0] += rest;
      continue;
    }
    std::uint64_t given = 0;
    for (std::size_t k = 0; k < nb.size(); ++k) {
      w[i][nb[k]] += rest * cls[k] / sum;
      given += rest * cls[k] / sum;
    }
    for (std::size_t k = 0; k < nb.size() && given < rest; ++k) {
      if (cls[k] != 0) {
        ++w[i][nb[k]];
        ++given;
      }
    }
  }
  return w;
}

void expect_matches_reference(const JointFailureTable& t, const JointRules& r) {
  const std::vector<unsigned> masks = reference_masks(r);
  ASSERT_EQ(t.size(), masks.size());
  for (std::size_t i = 0; i < masks.size(); ++i) ASSERT_EQ(t.mask(i), masks[i]) << i;
  const auto w = reference_weights(masks, r);
  for (std::size_t i = 0; i < t.size(); ++i) {
    std::uint64_t sum = 0;
    for (std::size_t j = 0; j < t.size(); ++j) {
      ASSERT_EQ(t.weight(i, j), w[i][j]) << i << " -> " << j;
      sum += t.weight(i, j);
    }
    ASSERT_EQ(sum, kOne) << "row " << i;
  }
}

TEST(JointFailureTable, DefaultRulesGiveEveryValidSetOnceWithTheRuleWeights) {
  static JointFailureTable t;
  const JointRules r{};
  ASSERT_TRUE(t.build(r).ok());
  EXPECT_EQ(t.size(), 184U);
  // Exhaustive over all 2^11 sets: a set is a state exactly when it is valid.
  for (unsigned m = 0; m < 2048U; ++m) {
    EXPECT_EQ(t.find(static_cast<ComponentMask>(m)).has_value(), reference_valid(m, r)) << m;
  }
  expect_matches_reference(t, r);
  EXPECT_TRUE(t.validate().ok());
  // Never two attitude-critical sensors, never both ailerons.
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_LE(std::popcount(unsigned(t.mask(i) & fc::kAttitudeSensors)), 1);
    EXPECT_NE(t.mask(i) & 3U, 3U);
  }
}

TEST(JointFailureTable, ClassWeightsSplitTheRestInProportion) {
  static JointFailureTable t;
  JointRules r{};
  r.sensor_weight_ppm = 2'500'000;  // a sensor fails 2.5 times as often as an actuator
  ASSERT_TRUE(t.build(r).ok());
  expect_matches_reference(t, r);
  const auto gps = t.find(fc::bit_of_sensor(fc::Sensor::Gps));
  const auto ail = t.find(fc::bit_of(fc::Actuator::AilL));
  ASSERT_TRUE(gps && ail);
  const double ratio = double(t.weight(0, *gps)) / double(t.weight(0, *ail));
  EXPECT_NEAR(ratio, 2.5, 1e-7);  // within the one-unit remainder of ~1.7e8
  // Other orders and limits, exhaustively against the reference.
  for (std::uint8_t order = 1; order <= 4; ++order) {
    for (std::uint8_t acts = 1; acts <= 3; ++acts) {
      JointRules q{};
      q.max_order = order;
      q.max_actuators = acts;
      q.p_loop_ppm = 123'457;
      q.p_ground_ppm = 654'321;
      q.sensor_weight_ppm = 700'001;
      const fc::FailureTableCheck c = t.build(q);
      if (c.error == fc::FailureTableError::TooManyStates) {
        EXPECT_GT(reference_masks(q).size(), fc::kMaxJointStates);
        continue;
      }
      ASSERT_TRUE(c.ok()) << int(order) << " " << int(acts);
      expect_matches_reference(t, q);
    }
  }
}

// Without sensor failures (class weight 0) the joint table is the actuator chain's, weight for
// weight, and the joint chain draws the actuator chain's golden sequence: the rule generalises.
TEST(JointFailureTable, WithoutSensorsItIsTheActuatorChain) {
  static JointFailureTable t;
  JointRules r{};
  r.sensor_weight_ppm = 0;
  EXPECT_EQ(t.build(r).error, fc::FailureTableError::Unreachable) << "sensor sets unreachable";
  fc::FailureTable a;
  ASSERT_TRUE(a.build_default(3, 300'000, 400'000).ok());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto ji = t.find(a.mask(i));
    ASSERT_TRUE(ji.has_value());
    for (std::size_t j = 0; j < a.size(); ++j) {
      EXPECT_EQ(t.weight(*ji, *t.find(a.mask(j))), a.weight(i, j)) << i << " -> " << j;
    }
  }
  static fc::JointFailureChain chain{t};
  chain.configure(fc::kGoldenSeed, kSecond);
  std::size_t k = 0;
  for (std::uint64_t now = 0; k < fc::kGoldenStates.size(); now += 4000) {
    const auto tr = chain.update(now, now >= 5 * kSecond);
    if (!tr || tr->kind != fc::ChainEventKind::Step) continue;
    EXPECT_EQ(tr->mask, a.mask(fc::kGoldenStates[k])) << "step " << k;
    ++k;
  }
}

TEST(JointFailureTable, BadRulesAreRefusedAndLeaveTheTable) {
  static JointFailureTable t;
  ASSERT_TRUE(t.build(JointRules{}).ok());
  JointRules r{};
  r.max_order = 0;
  EXPECT_EQ(t.build(r).error, fc::FailureTableError::BadOrder);
  r = JointRules{};
  r.max_actuators = 6;
  EXPECT_EQ(t.build(r).error, fc::FailureTableError::BadOrder);
  r = JointRules{};
  r.p_loop_ppm = 600'000;
  r.p_ground_ppm = 400'001;
  EXPECT_EQ(t.build(r).error, fc::FailureTableError::BadProbability);
  r = JointRules{};
  r.sensor_weight_ppm = fc::kMaxSensorWeightPpm + 1U;
  EXPECT_EQ(t.build(r).error, fc::FailureTableError::BadProbability);
  r = JointRules{};
  r.max_order = 5;
  EXPECT_EQ(t.build(r).error, fc::FailureTableError::TooManyStates);
  EXPECT_EQ(t.size(), 184U) << "unchanged";
  EXPECT_TRUE(t.validate().ok());
}

std::vector<fc::FailureTimelineEntry> read_joint_golden() {
  std::ifstream in(std::string(FC_FAILURE_TESTDATA) + "/golden_seed42_joint.csv");
  EXPECT_TRUE(in.good()) << "golden file missing";
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "time_us,state");
  std::vector<fc::FailureTimelineEntry> out;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::uint64_t t = 0;
    unsigned s = 0;
    char comma = 0;
    ls >> t >> comma >> s;
    out.push_back({t, static_cast<std::uint8_t>(s)});
  }
  return out;
}

TEST(JointFailureChain, GoldenFirstFiftyStatesForSeed42) {
  const auto golden = read_joint_golden();
  ASSERT_EQ(golden.size(), 50U);
  for (std::size_t k = 0; k < golden.size(); ++k) {
    EXPECT_EQ(golden[k].since_on_us, (k + 1) * std::uint64_t{kSecond});
    EXPECT_EQ(fc::kGoldenJointStates[k], golden[k].state) << "header and file agree";
  }
  static JointFailureTable t;
  ASSERT_TRUE(t.build(JointRules{}).ok());
  // An independent sampler over the reference weights and the documented PRNG.
  const auto masks = reference_masks(JointRules{});
  const auto w = reference_weights(masks, JointRules{});
  fc::Xoshiro128ss rng(fc::kGoldenSeed);
  std::size_t s = 0;
  for (const auto& g : golden) {
    const std::uint64_t u = rng.next();
    std::uint64_t cum = 0;
    for (std::size_t j = 0; j < w[s].size(); ++j) {
      cum += w[s][j];
      if (w[s][j] != 0 && u < cum) {
        s = j;
        break;
      }
    }
    EXPECT_EQ(s, g.state);
  }
  static fc::JointFailureChain chain{t};
  chain.configure(fc::kGoldenSeed, kSecond);
  std::vector<fc::FailureTimelineEntry> got;
  bool sensor_seen = false;
  for (std::uint64_t now = 0; got.size() < golden.size(); now += 4000) {
    const auto tr = chain.update(now, now >= 5 * kSecond);
    if (!tr || tr->kind != fc::ChainEventKind::Step) continue;
    got.push_back({tr->since_on_us, tr->to});
    EXPECT_EQ(tr->mask, t.mask(tr->to));
    sensor_seen = sensor_seen || (tr->mask & fc::kSensorComponents) != 0U;
  }
  for (std::size_t k = 0; k < golden.size(); ++k) {
    EXPECT_EQ(got[k].since_on_us, golden[k].since_on_us);
    EXPECT_EQ(got[k].state, golden[k].state) << k;
  }
  EXPECT_TRUE(sensor_seen) << "the golden sequence fails sensors too";
}

TEST(JointFailureChain, ReSeedsAtSwitchOnAndReplaysATimeline) {
  static JointFailureTable t;
  ASSERT_TRUE(t.build(JointRules{}).ok());
  static fc::JointFailureChain rec{t};
  rec.configure(777, kSecond);
  std::vector<fc::FailureTimelineEntry> first;
  std::vector<fc::FailureTimelineEntry> second;
  std::vector<ComponentMask> masks;
  for (std::uint64_t now = 0; now < 80 * std::uint64_t{kSecond}; now += 4000) {
    const bool on = now < 30 * std::uint64_t{kSecond} || now >= 40 * std::uint64_t{kSecond};
    const auto tr = rec.update(now, on);
    if (tr && tr->kind == fc::ChainEventKind::Step) {
      (now < 30 * std::uint64_t{kSecond} ? first : second).push_back({tr->since_on_us, tr->to});
    }
    if (tr && tr->kind == fc::ChainEventKind::SwitchOff) {
      EXPECT_EQ(tr->mask, 0U);
    }
    masks.push_back(rec.mask());
  }
  ASSERT_GE(second.size(), 29U);
  for (std::size_t k = 0; k < 29; ++k) EXPECT_EQ(second[k].state, first[k].state) << k;

  static fc::JointFailureChain player{t};
  player.configure(1, kSecond);
  ASSERT_EQ(player.set_replay(first), fc::TimelineError::None);
  std::size_t i = 0;
  for (std::uint64_t now = 0; now < 30 * std::uint64_t{kSecond}; now += 4000, ++i) {
    (void)player.update(now, true);
    ASSERT_EQ(player.mask(), masks[i]) << "tick " << i;
  }
  const std::vector<fc::FailureTimelineEntry> bad{{1000, 184}};
  EXPECT_EQ(player.set_replay(bad), fc::TimelineError::StateOutOfRange);
}

}  // namespace
