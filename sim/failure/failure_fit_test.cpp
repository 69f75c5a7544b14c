// SPDX-License-Identifier: MIT
#include "sim/failure/failure_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "shared/failure/failure_chain.hpp"
#include "shared/failure/failure_params.hpp"
#include "shared/ulog/flight_log.hpp"
#include "sim/failure/failure_input_error.hpp"
#include "sim/failure/failure_log_reader.hpp"
#include "sim/failure/special_functions.hpp"

namespace {

constexpr std::uint32_t kPeriod = 1'000'000;

/// `steps` sampled steps of `t` as a recorded run's timeline: one observation per step (in one
/// buffer kept across calls: the coverage test samples 400 of them).
std::span<const sim::ObservedSegment> sampled(const fc::FailureTable& t, std::uint32_t seed,
                                              std::uint64_t steps) {
  static std::vector<sim::ObservedSegment> s(1);
  fc::FailureChain chain(t);
  chain.configure(seed, kPeriod);
  chain.restart();
  s[0].source = "sampled";
  s[0].obs.clear();
  s[0].obs.reserve(steps);
  for (std::uint64_t k = 1; k <= steps; ++k)
    s[0].obs.push_back({k * kPeriod, t.mask(chain.step()), k});
  return s;
}

std::vector<std::uint8_t> masks_of(const fc::FailureTable& t) {
  std::vector<std::uint8_t> m;
  for (std::size_t i = 0; i < t.size(); ++i) m.push_back(t.mask(i));
  return m;
}

bool inside(double x, const sim::FitInterval& i) {
  return x >= i.lo && x <= i.hi;
}

fc::FailureConfig rules_config(std::uint8_t max_order) {
  fc::FailureConfig c;
  c.max_order = max_order;
  c.step_period_us = kPeriod;
  return c;
}

/// A dense 5-state matrix (every entry positive): the free family's round trip.
struct DenseChain {
  fc::FailureTable table;
  std::array<std::array<double, 5>, 5> p{};  ///< exactly the sampled probabilities
};
DenseChain dense_chain() {
  const std::array<std::uint8_t, 5> masks{0b00000, 0b00001, 0b00010, 0b00100, 0b10000};
  constexpr std::array<std::array<double, 5>, 5> kP{{{0.50, 0.20, 0.15, 0.10, 0.05},
                                                     {0.30, 0.40, 0.10, 0.12, 0.08},
                                                     {0.25, 0.05, 0.45, 0.15, 0.10},
                                                     {0.20, 0.10, 0.10, 0.35, 0.25},
                                                     {0.35, 0.15, 0.05, 0.05, 0.40}}};
  DenseChain d;
  fc::FailureWeights w{};
  for (std::size_t i = 0; i < 5; ++i) {
    std::uint64_t sum = 0;
    for (std::size_t j = 0; j < 4; ++j) {
      w[i][j] = static_cast<std::uint64_t>(kP[i][j] * static_cast<double>(fc::kProbabilityOne));
      sum += w[i][j];
    }
    w[i][4] = fc::kProbabilityOne - sum;
    for (std::size_t j = 0; j < 5; ++j)
      d.p[i][j] = static_cast<double>(w[i][j]) / static_cast<double>(fc::kProbabilityOne);
  }
  EXPECT_TRUE(d.table.build(masks, w).ok());
  return d;
}

TEST(SpecialFunctions, ClosedForms) {
  // Beta(1, b): F(x) = 1 - (1 - x)^b; Beta(a, 1): F(x) = x^a.
  EXPECT_NEAR(sim::beta_quantile(1.0, 3.0, 0.3), 1.0 - std::pow(0.7, 1.0 / 3.0), 1e-12);
  EXPECT_NEAR(sim::beta_quantile(2.5, 1.0, 0.9), std::pow(0.9, 1.0 / 2.5), 1e-12);
  EXPECT_NEAR(sim::incomplete_beta(2.0, 2.0, 0.5), 0.5, 1e-14);
  // Large counts, as a fit has: the quantile inverts the distribution function.
  const double x = sim::beta_quantile(3000.5, 7000.5, 0.025);
  EXPECT_NEAR(sim::incomplete_beta(3000.5, 7000.5, x), 0.025, 1e-10);
  // chi-square: df 2 is exp(-x / 2); df 1 at 3.841458820694124 is 0.05.
  EXPECT_NEAR(sim::chi_square_survival(5.0, 2.0), std::exp(-2.5), 1e-13);
  EXPECT_NEAR(sim::chi_square_survival(3.841458820694124, 1.0), 0.05, 1e-12);
  EXPECT_NEAR(sim::chi_square_survival(40.0, 30.0), 0.10486, 1e-4);  // tables: 0.1049
  EXPECT_NEAR(sim::chi_square_1_quantile(0.95), 3.841458820694124, 1e-9);
}

TEST(RuleFamily, DerivedFromTheBuilderAsTheRulesSay) {
  const std::vector<sim::RuleFamily> fams = sim::rule_families(rules_config(5));
  ASSERT_EQ(fams.size(), 3U);  // orders 1, 2, 3; 4 and 5 have order 3's states
  const sim::RuleFamily& f = fams[2];
  ASSERT_EQ(f.masks.size(), 18U);
  EXPECT_EQ(f.rows[0].kind, sim::RuleRowKind::LoopRest);
  EXPECT_EQ(f.rows[0].targets.size(), 5U);  // ground -> the singles
  for (std::size_t i = 1; i < 18; ++i) EXPECT_EQ(f.rows[i].kind, sim::RuleRowKind::LoopGroundRest);
  EXPECT_EQ(f.rows[1].targets.size(), 3U);  // AIL_L -> AIL_L+ELE, AIL_L+THR, AIL_L+RUD
  EXPECT_EQ(fams[0].rows[1].kind, sim::RuleRowKind::LoopRest);  // order 1: the rest to ground
  EXPECT_EQ(fams[0].rows[1].targets, std::vector<std::uint8_t>{0});
  fc::FailureConfig paper = rules_config(3);
  paper.table = fc::FailureTableKind::Paper2023;
  const sim::RuleFamily p = sim::rule_families(paper).at(0);
  EXPECT_EQ(p.rows[6].kind, sim::RuleRowKind::Fixed);      // INVALID_1: ground with 1
  EXPECT_EQ(p.rows[13].kind, sim::RuleRowKind::LoopRest);  // MASSIVE_1: lp, the rest to ground
}

// A small labelled timeline, worked by hand (step 1 s, the default rules):
//   cells 0..7: ground, ground, AIL_L, AIL_L, AIL_L+RUD, ground (5.1 s AIL_L then 5.6 s none in
//   one cell: the cell takes its last state, one change merged), ground, ground (end at 7 s).
//   Steps: g->g 3, g->AIL_L 1, AIL_L->AIL_L 1, AIL_L->AIL_L+RUD 1, AIL_L+RUD->g 1.
//   Rule counts: stays S = 3 + 1 = 4; from ground to a single M = 1; to ground G = 1; to a
//   neighbour E = 1. p_loop = S / (S + M + G + E) = 4/7; q = G / (G + E) = 1/2; p_ground =
//   q (1 - p_loop) = 3/14.
TEST(FailureFit, HandComputedSmallTimeline) {
  const char* text =
      "time_s,failed\n0,none\n1.0,\n2.2,AIL_L\n4.5,AIL_L+RUD\n5.1,AIL_L\n5.6,none\n7.0,end\n";
  fc::FailureTable table;
  ASSERT_TRUE(table.build_default(3, 300'000, 400'000).ok());
  const sim::FitInputModel in{&table, rules_config(3), 1.0F, {}, 0};
  const auto segs = sim::parse_fit_input(text, "hand.csv", in);
  const sim::TransitionCounts c = sim::count_transitions(segs, kPeriod);
  const std::uint8_t g = 0, l = 0b00001, lr = 0b10001;
  EXPECT_EQ(c.steps, 7U);
  EXPECT_EQ(c.cells, 8U);
  EXPECT_EQ(c.collapsed, 1U);
  EXPECT_EQ(c.n[g][g], 3U);
  EXPECT_EQ(c.n[g][l], 1U);
  EXPECT_EQ(c.n[l][l], 1U);
  EXPECT_EQ(c.n[l][lr], 1U);
  EXPECT_EQ(c.n[lr][g], 1U);

  const auto fams = sim::rule_families(rules_config(3));
  const sim::RuleFit r2 = sim::fit_rule_family(c, fams[1]);  // order 2
  EXPECT_FALSE(sim::fit_rule_family(c, fams[0]).covers);     // order 1 has no AIL_L+RUD
  EXPECT_EQ(r2.stays, 4U);
  EXPECT_EQ(r2.rest_moves, 1U);
  EXPECT_EQ(r2.ground_moves, 1U);
  EXPECT_EQ(r2.other_moves, 1U);
  EXPECT_DOUBLE_EQ(r2.p_loop, 4.0 / 7.0);
  EXPECT_DOUBLE_EQ(r2.p_ground, 3.0 / 14.0);
  // l = 4 log lp + log((1 - lp) / 5) + log((1 - lp - gp) / 3) + log gp, 1 - lp - gp = 3/14.
  const double ll =
      4 * std::log(4.0 / 7.0) + std::log(3.0 / 35.0) + std::log(1.0 / 14.0) + std::log(3.0 / 14.0);
  EXPECT_NEAR(r2.log_likelihood, ll, 1e-12);
  // The interval ends have deviance 3.84 exactly; the estimate is inside.
  const auto dev = [](double lp) {
    const auto ll1 = [](double x) { return 4 * std::log(x) + 3 * std::log(1 - x); };
    return 2 * (ll1(4.0 / 7.0) - ll1(lp));
  };
  EXPECT_NEAR(dev(r2.p_loop_ci.lo), 3.841458820694124, 1e-6);
  EXPECT_NEAR(dev(r2.p_loop_ci.hi), 3.841458820694124, 1e-6);

  // Free matrix: ML 3/4, 1/4 from ground; prior 1 per row, a = 1/18 per entry: posterior mean
  // (1 + 1/18) / (4 + 1), the entry's posterior Beta(1 + 1/18, 3 + 17/18).
  const sim::FreeMatrixFit f = sim::fit_free_matrix(c, masks_of(table), 1.0);
  EXPECT_DOUBLE_EQ(f.ml[0][0], 0.75);
  EXPECT_DOUBLE_EQ(f.ml[0][1], 0.25);
  EXPECT_NEAR(f.mean[0][1], (1.0 + 1.0 / 18.0) / 5.0, 1e-15);
  EXPECT_EQ(f.interval[0][2].lo, 0.0);  // never seen: the lower end stays 0
  EXPECT_NEAR(sim::incomplete_beta(1.0 + 1.0 / 18.0, 3.0 + 17.0 / 18.0, f.interval[0][1].hi), 0.975,
              1e-10);
  EXPECT_NEAR(sim::incomplete_beta(1.0 + 1.0 / 18.0, 3.0 + 17.0 / 18.0, f.interval[0][1].lo), 0.025,
              1e-10);
  EXPECT_NEAR(f.log_likelihood, 3 * std::log(0.75) + std::log(0.25) + 2 * std::log(0.5), 1e-12);
  // LR test: df = (6 - 1) + (5 - 1) + (4 - 1) - 2 (ground, AIL_L, AIL_L+RUD rows of order 2).
  const sim::LikelihoodRatioTest t = sim::likelihood_ratio_test(f, r2);
  EXPECT_DOUBLE_EQ(t.df, 10.0);
  EXPECT_NEAR(t.statistic, 2 * (f.log_likelihood - ll), 1e-12);
}

// Round trip, rule family: 10^5 steps of the default rules; lp, gp and the max order come back,
// each true value inside its 95% interval (one seed; the coverage test below measures how often).
TEST(FailureFit, RoundTripRuleChain) {
  fc::FailureTable table;
  ASSERT_TRUE(table.build_default(3, 300'000, 400'000).ok());
  const sim::TransitionCounts c = sim::count_transitions(sampled(table, 7, 100'000), kPeriod);
  EXPECT_EQ(c.steps, 100'000U);
  sim::RuleFit best;
  best.log_likelihood = -std::numeric_limits<double>::infinity();
  for (const sim::RuleFamily& f : sim::rule_families(rules_config(3))) {
    const sim::RuleFit r = sim::fit_rule_family(c, f);
    if (r.covers && r.log_likelihood > best.log_likelihood) best = r;
  }
  EXPECT_EQ(best.family.max_order, 3);
  EXPECT_EQ(best.impossible, 0U);
  EXPECT_TRUE(inside(0.3, best.p_loop_ci)) << best.p_loop_ci.lo << " " << best.p_loop_ci.hi;
  EXPECT_TRUE(inside(0.4, best.p_ground_ci)) << best.p_ground_ci.lo << " " << best.p_ground_ci.hi;
  EXPECT_LT(best.p_loop_ci.hi - best.p_loop_ci.lo, 0.01);
  // The free matrix on the same data: every entry of the flown table inside its interval, at the
  // Bonferroni level that makes the 324 intervals hold together with 95%.
  const std::size_t k = table.size();
  const sim::FreeMatrixFit f =
      sim::fit_free_matrix(c, masks_of(table), 1.0, 1.0 - 0.05 / static_cast<double>(k * k));
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = 0; j < k; ++j) {
      const double p = static_cast<double>(table.weight(i, j)) / 4294967296.0;
      EXPECT_TRUE(inside(p, f.interval[i][j])) << i << "->" << j;
    }
  }
  // The rules explain data drawn from them.
  EXPECT_GT(sim::likelihood_ratio_test(f, best).p_value, 0.05);
}

TEST(FailureFit, RoundTripFreeMatrix) {
  const DenseChain d = dense_chain();
  const sim::TransitionCounts c = sim::count_transitions(sampled(d.table, 11, 100'000), kPeriod);
  const sim::FreeMatrixFit f = sim::fit_free_matrix(c, masks_of(d.table), 1.0, 1.0 - 0.05 / 25.0);
  for (std::size_t i = 0; i < 5; ++i) {
    for (std::size_t j = 0; j < 5; ++j) {
      EXPECT_TRUE(inside(d.p[i][j], f.interval[i][j])) << i << "->" << j;
      EXPECT_NEAR(f.ml[i][j], d.p[i][j], 0.02);
    }
  }
}

// Coverage: 200 repeats of 10^5 sampled steps each (the chain itself, 2 x 10^7 steps; about a
// second), the share of repeats whose 95% interval holds the true value.
TEST(FailureFit, IntervalCoverage) {
  constexpr int kRepeats = 200;
  fc::FailureTable table;
  ASSERT_TRUE(table.build_default(3, 300'000, 400'000).ok());
  const sim::RuleFamily fam = sim::rule_families(rules_config(3)).back();
  const DenseChain d = dense_chain();
  int lp_in = 0, gp_in = 0;
  std::array<std::array<int, 5>, 5> free_in{};
  for (int r = 0; r < kRepeats; ++r) {
    const auto seed = static_cast<std::uint32_t>(1000 + r);
    const sim::RuleFit x =
        sim::fit_rule_family(sim::count_transitions(sampled(table, seed, 100'000), kPeriod), fam);
    lp_in += inside(0.3, x.p_loop_ci) ? 1 : 0;
    gp_in += inside(0.4, x.p_ground_ci) ? 1 : 0;
    const sim::FreeMatrixFit f = sim::fit_free_matrix(
        sim::count_transitions(sampled(d.table, seed, 100'000), kPeriod), masks_of(d.table), 1.0);
    for (std::size_t i = 0; i < 5; ++i) {
      for (std::size_t j = 0; j < 5; ++j) free_in[i][j] += inside(d.p[i][j], f.interval[i][j]);
    }
  }
  const double lp_cov = lp_in / static_cast<double>(kRepeats);
  const double gp_cov = gp_in / static_cast<double>(kRepeats);
  EXPECT_NEAR(lp_cov, 0.95, 0.03);
  EXPECT_NEAR(gp_cov, 0.95, 0.03);
  int pooled = 0;
  for (const auto& row : free_in) {
    for (const int n : row) {
      pooled += n;
      // One entry's 200 repeats: 95% +- 3% is two standard errors, so 1 in 20 entries may miss
      // it by chance; a gross error (below 88%, 4.5 standard errors) may not.
      EXPECT_GE(n, static_cast<int>(0.88 * kRepeats));
    }
  }
  const double free_cov = pooled / (25.0 * kRepeats);
  EXPECT_NEAR(free_cov, 0.95, 0.03);
  std::printf(
      "coverage over %d repeats: p_loop %.3f, p_ground %.3f, free matrix (25 entries) %.4f\n",
      kRepeats, lp_cov, gp_cov, free_cov);
}

// The test's calibration with few steps: 100 data sets of 1500 steps from the rules. The
// chi-square p-value rejects the true rules too often there; the bootstrap's holds its 5%.
TEST(FailureFit, BootstrapTestHoldsItsLevelWithFewSteps) {
  fc::FailureTable table;
  ASSERT_TRUE(table.build_default(3, 300'000, 400'000).ok());
  const sim::RuleFamily fam = sim::rule_families(rules_config(3)).back();
  const std::vector<std::uint8_t> masks = masks_of(table);
  int chi_rejects = 0, boot_rejects = 0;
  constexpr int kSets = 100;
  for (int r = 0; r < kSets; ++r) {
    const sim::TransitionCounts c =
        sim::count_transitions(sampled(table, static_cast<std::uint32_t>(5000 + r), 1500), kPeriod);
    const sim::RuleFit x = sim::fit_rule_family(c, fam, 0.95, false);
    sim::LikelihoodRatioTest t = sim::likelihood_ratio_test(sim::fit_free_matrix(c, masks, 1.0), x);
    sim::bootstrap_likelihood_ratio_test(t, c, x, masks, 199, static_cast<std::uint64_t>(r));
    chi_rejects += t.p_value < 0.05 ? 1 : 0;
    boot_rejects += t.bootstrap_p_value < 0.05 ? 1 : 0;
  }
  std::printf(
      "true rules, 1500 steps: rejected at 5%% by chi-square %d, by the bootstrap %d of %d\n",
      chi_rejects, boot_rejects, kSets);
  EXPECT_LE(boot_rejects, 11);  // 5 expected; 11 is beyond 2.7 standard errors
}

// Rules whose ground row stays more than the others (0.6 against 0.3): no single p_loop fits,
// and 10^4 steps show it.
TEST(FailureFit, TestRejectsAChainOutsideTheRules) {
  fc::FailureTable rules;
  ASSERT_TRUE(rules.build_default(3, 300'000, 400'000).ok());
  fc::FailureTable sticky;
  ASSERT_TRUE(sticky.build_default(3, 600'000, 300'000).ok());  // only its ground row is used
  fc::FailureWeights w{};
  for (std::size_t i = 0; i < rules.size(); ++i) {
    for (std::size_t j = 0; j < rules.size(); ++j)
      w[i][j] = i == 0 ? sticky.weight(i, j) : rules.weight(i, j);
  }
  fc::FailureTable mixed;
  const std::vector<std::uint8_t> masks = masks_of(rules);
  ASSERT_TRUE(mixed.build(masks, w).ok());
  const sim::TransitionCounts c = sim::count_transitions(sampled(mixed, 3, 10'000), kPeriod);
  const sim::RuleFit x = sim::fit_rule_family(c, sim::rule_families(rules_config(3)).back());
  sim::LikelihoodRatioTest t = sim::likelihood_ratio_test(sim::fit_free_matrix(c, masks, 1.0), x);
  sim::bootstrap_likelihood_ratio_test(t, c, x, masks, 199);
  EXPECT_LT(t.p_value, 0.01);
  EXPECT_LT(t.bootstrap_p_value, 0.01);
}

TEST(FailureFit, ImpossibleStepsRejectTheRules) {
  // ground -> AIL_L+RUD in one step: the rules cannot (one actuator at a time).
  fc::FailureTable table;
  ASSERT_TRUE(table.build_default(3, 300'000, 400'000).ok());
  const sim::FitInputModel in{&table, rules_config(3), 1.0F, {}, 0};
  const auto segs = sim::parse_fit_input(
      "time_s,failed\n0,none\n1,AIL_L\n2,\n3,AIL_L+RUD\n4,AIL_L\n5,end\n", "jump.csv", in);
  const sim::TransitionCounts c = sim::count_transitions(segs, kPeriod);
  const sim::RuleFit r = sim::fit_rule_family(c, sim::rule_families(rules_config(3)).back());
  EXPECT_EQ(r.impossible, 1U);
  EXPECT_EQ(r.impossible_from, 0);
  EXPECT_EQ(r.impossible_to, 0b10001);
  EXPECT_EQ(sim::where_text(segs[0], c.first[0][0b10001].where), "jump.csv:5");
  const sim::LikelihoodRatioTest t =
      sim::likelihood_ratio_test(sim::fit_free_matrix(c, masks_of(table), 1.0), r);
  EXPECT_EQ(t.p_value, 0.0);
}

void expect_error(const char* text, const fc::FailureConfig& cfg, const std::string& needle) {
  fc::FailureTable table;
  ASSERT_TRUE(table.build_default(cfg.max_order, 300'000, 400'000).ok());
  const sim::FitInputModel in{&table, cfg, 1.0F, {}, 0};
  try {
    (void)sim::parse_fit_input(text, "in.csv", in);
    ADD_FAILURE() << "accepted: " << text;
  } catch (const sim::FailureInputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(FailureFitInput, BadInputNamesFileLineAndProblem) {
  expect_error("time_s,failed\n0,AIL_X\n", rules_config(3),
               "in.csv:2: unknown component \"AIL_X\"");
  expect_error("time_s,failed\n0,\n1,AIL_L+ELE+RUD\n", rules_config(2),
               "in.csv:3: state AIL_L+ELE+RUD is outside the valid set: 3 actuators failed at "
               "once, beyond FW_AF_MAX_ORDER = 2 (widen the rules with --param FW_AF_MAX_ORDER=3)");
  expect_error("time_s,failed\n# c\n0,AIL_L+AIL_R\n", rules_config(3),
               "in.csv:3: state AIL_L+AIL_R is outside the valid set: it fails both ailerons");
  expect_error("time_s,failed\n2,\n1,AIL_L\n", rules_config(3), "in.csv:3: time 1 s is before");
  expect_error("time_s,failed\nx,AIL_L\n", rules_config(3), "in.csv:2: time_s \"x\" is not");
  expect_error("time_us,state\n1000000,18\n", rules_config(3),
               "state 18 outside the failure table");
  expect_error("hello\n", rules_config(3), "in.csv: not a ULog, a timeline CSV");
}

TEST(FailureFitInput, LabelledEndSplitsSegments) {
  fc::FailureTable table;
  ASSERT_TRUE(table.build_default(3, 300'000, 400'000).ok());
  const sim::FitInputModel in{&table, rules_config(3), 1.0F, {}, 0};
  // Two flights: 3 steps, then 2 steps; nothing counted across the gap.
  const auto segs = sim::parse_fit_input(
      "time_s,failed\n0,\n1,RUD\n3,end\n100,RUD\n101.5,\n102,end\n", "two.csv", in);
  ASSERT_EQ(segs.size(), 2U);
  const sim::TransitionCounts c = sim::count_transitions(segs, kPeriod);
  EXPECT_EQ(c.steps, 5U);
  EXPECT_EQ(c.n[0][16], 1U);
  EXPECT_EQ(c.n[16][16], 2U);  // 1 -> 2 -> 3 in the first, 100 -> 101 in the second
  EXPECT_EQ(c.n[16][0], 1U);
  EXPECT_EQ(c.n[0][0], 1U);  // 101 -> 102
}

// A ULog written by the project's own writer: failure_state from switch-on, a dropout gap.
std::vector<std::uint8_t> g_bytes;
bool append(void*, std::span<const std::uint8_t> b) {
  g_bytes.insert(g_bytes.end(), b.begin(), b.end());
  return true;
}

TEST(FailureFitInput, UlogFailureStateFromSwitchOn) {
  g_bytes.clear();
  fc::ulog::FlightLog log{fc::ulog::ByteSink{nullptr, &append}};
  fc::ParamStore params(fc::kFailureParams);
  ASSERT_EQ(params.set("FW_AF_TRANS_FREQ", 1.0F), fc::ParamError::None);
  ASSERT_EQ(log.begin(0, {}, &params), fc::ulog::WriteError::None);
  const auto sample = [&](std::uint64_t t, std::uint32_t transitions, std::uint8_t mask) {
    fc::ulog::FailureState f;
    f.timestamp = t;
    f.transitions = transitions;
    f.failed_mask = mask;
    ASSERT_EQ(log.log(f), fc::ulog::WriteError::None);
  };
  // As the experiment's recorder writes it: the first sample at the switch-on (10 s, ground),
  // then one per change (11 s AIL_L, 13 s ground), the end sample at 15 s; steps at 11, 12, ...
  // After a 4 s silence, RUD from 19 s.
  sample(10'000'000, 0, 0);
  sample(11'000'000, 1, 1);
  sample(13'000'000, 2, 0);
  sample(15'000'000, 2, 0);
  sample(19'000'000, 3, 16);
  sample(20'000'000, 3, 16);
  fc::FailureTable table;
  ASSERT_TRUE(table.build_default(3, 300'000, 400'000).ok());
  const std::string_view bytes(reinterpret_cast<const char*>(g_bytes.data()), g_bytes.size());
  {
    // Silence is no gap (max_gap 0): the state holds between samples.
    const sim::FitInputModel in{&table, rules_config(3), 1.0F, {}, 0};
    const auto segs = sim::parse_fit_input(bytes, "f.ulg", in);
    ASSERT_EQ(segs.size(), 1U);
    EXPECT_EQ(segs[0].origin_us, 10'000'000U);
    const sim::TransitionCounts c = sim::count_transitions(segs, kPeriod);
    // 10->11 g->AIL_L, 11->12 stay, 12->13 AIL_L->g, 13..18 g->g (5), 18->19 g->RUD, 19->20 stay.
    EXPECT_EQ(c.steps, 10U);
    EXPECT_EQ(c.n[0][1], 1U);
    EXPECT_EQ(c.n[1][1], 1U);
    EXPECT_EQ(c.n[1][0], 1U);
    EXPECT_EQ(c.n[0][0], 5U);
    EXPECT_EQ(c.n[0][16], 1U);
    EXPECT_EQ(c.n[16][16], 1U);
  }
  // A recorder that logs every step gives --max-gap: the 4 s silence splits the log (the 2 s
  // ones do not).
  const sim::FitInputModel in{&table, rules_config(3), 1.0F, {}, 3'000'000};
  const auto segs = sim::parse_fit_input(bytes, "f.ulg", in);
  ASSERT_EQ(segs.size(), 2U);
  EXPECT_EQ(segs[0].origin_us, 10'000'000U);
  EXPECT_EQ(segs[1].origin_us, 19'000'000U);
  const sim::TransitionCounts c = sim::count_transitions(segs, kPeriod);
  EXPECT_EQ(c.steps, 6U);
  EXPECT_EQ(c.n[0][0], 2U);
  EXPECT_EQ(c.n[16][16], 1U);
  // A log flown at another step rate is refused, naming both.
  const sim::FitInputModel other{&table, rules_config(3), 0.5F, {}, 1'000'000};
  try {
    (void)sim::parse_fit_input(bytes, "f.ulg", other);
    ADD_FAILURE() << "a log of another step rate was accepted";
  } catch (const sim::FailureInputError& e) {
    EXPECT_NE(std::string(e.what()).find("f.ulg: flown with FW_AF_TRANS_FREQ = 1 Hz, the fit's "
                                         "step grid is 0.5 Hz"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
