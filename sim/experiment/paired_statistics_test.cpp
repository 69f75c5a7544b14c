// SPDX-License-Identifier: MIT
#include "sim/experiment/paired_statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace ex = sim::experiment;

TEST(Wilcoxon, ExactPForFivePairs) {
  // |d| in order: 0.5 (-) 1.5 2 3 4 -> ranks 1..5, W+ = 2 + 3 + 4 + 5 = 14, W- = 1.
  // Under H0 each of the 2^5 = 32 sign patterns is equally likely; W+ >= 14 <=> W- <= 1, i.e. the
  // negative ranks are {} or {1}: 2 patterns. Two-sided p = 2 * 2 / 32 = 0.125.
  const std::vector<double> d{1.5, 2.0, 3.0, -0.5, 4.0};
  const ex::WilcoxonResult r = ex::wilcoxon_signed_rank(d);
  EXPECT_EQ(r.n, 5U);
  EXPECT_DOUBLE_EQ(r.w_plus, 14.0);
  EXPECT_TRUE(r.exact);
  EXPECT_DOUBLE_EQ(r.p_value, 0.125);
  // All five positive: only the empty set of negative ranks, p = 2 / 32.
  EXPECT_DOUBLE_EQ(ex::wilcoxon_signed_rank(std::vector<double>{1, 2, 3, 4, 5}).p_value, 0.0625);
  // The sign does not matter for a two-sided test.
  EXPECT_DOUBLE_EQ(
      ex::wilcoxon_signed_rank(std::vector<double>{-1.5, -2.0, -3.0, 0.5, -4.0}).p_value, 0.125);
}

TEST(Wilcoxon, ExactPForTwelvePairs) {
  // |d| = 1..12 (ranks 1..12); the negative ones are ranks 1, 2 and 4: W- = 7, W+ = 78 - 7 = 71.
  // P(W- <= 7) = (number of subsets of {1..12} with sum <= 7) / 2^12. Subsets by sum (distinct
  // parts): 0: {} ; 1: {1} ; 2: {2} ; 3: {3},{1,2} ; 4: {4},{1,3} ; 5: {5},{1,4},{2,3} ;
  // 6: {6},{1,5},{2,4},{1,2,3} ; 7: {7},{1,6},{2,5},{3,4},{1,2,4}: 1+1+1+2+2+3+4+5 = 19.
  // Two-sided p = 2 * 19 / 4096 = 38 / 4096 = 0.00927734375.
  std::vector<double> d;
  for (int i = 1; i <= 12; ++i) d.push_back((i == 1 || i == 2 || i == 4) ? -i : i);
  const ex::WilcoxonResult r = ex::wilcoxon_signed_rank(d);
  EXPECT_EQ(r.n, 12U);
  EXPECT_DOUBLE_EQ(r.w_plus, 71.0);
  EXPECT_DOUBLE_EQ(r.p_value, 38.0 / 4096.0);
}

TEST(Wilcoxon, ZerosDroppedTiesAveraged) {
  // 0 is dropped; |d| = 1, 1, 2 -> ranks 1.5, 1.5, 3; the negative one is a 1: W+ = 1.5 + 3 = 4.5.
  // Sign patterns (2^3 = 8) give W+ in {0, 1.5, 1.5, 3, 3, 4.5, 4.5, 6}: P(W+ >= 4.5) = 3/8,
  // P(W+ <= 4.5) = 7/8, two-sided p = 2 * 3/8 = 0.75.
  const ex::WilcoxonResult r = ex::wilcoxon_signed_rank(std::vector<double>{0.0, 1.0, -1.0, 2.0});
  EXPECT_EQ(r.n, 3U);
  EXPECT_DOUBLE_EQ(r.w_plus, 4.5);
  EXPECT_DOUBLE_EQ(r.p_value, 0.75);
  EXPECT_DOUBLE_EQ(ex::wilcoxon_signed_rank(std::vector<double>{0.0, 0.0}).p_value, 1.0);
}

TEST(Wilcoxon, LargeSamplesUseTheNormalApproximation) {
  std::vector<double> d;
  for (int i = 1; i <= 300; ++i) d.push_back(i % 3 == 0 ? -i : i);
  const ex::WilcoxonResult r = ex::wilcoxon_signed_rank(d);
  EXPECT_FALSE(r.exact);
  EXPECT_GT(r.p_value, 0.0);
  EXPECT_LT(r.p_value, 1e-6);
}

TEST(Bootstrap, HandDerivedIntervalOfASmallSample) {
  // Sample {0, 0, 0, 1}: a resample's mean is k/4 with k ~ Binomial(4, 1/4):
  // P(k <= 0) = 81/256 = 0.316, P(k <= 1) = 189/256 = 0.738, P(k <= 2) = 243/256 = 0.949,
  // P(k <= 3) = 255/256 = 0.996. The 2.5 % quantile is k = 0 and the 97.5 % quantile k = 3
  // (0.949 < 0.975 <= 0.996; with 10^4 resamples the estimate of 0.949 has sd 0.002).
  const std::vector<double> s{0.0, 0.0, 0.0, 1.0};
  const ex::Interval ci = ex::bootstrap_mean_ci95(s);
  EXPECT_DOUBLE_EQ(ci.lo, 0.0);
  EXPECT_DOUBLE_EQ(ci.hi, 0.75);
}

TEST(Bootstrap, FixedSeedSameInterval) {
  const std::vector<double> s{3.1, -0.4, 2.2, 5.0, 1.7, 0.9, 2.8, 4.4, -1.2, 3.3, 2.0, 1.1};
  const ex::Interval a = ex::bootstrap_mean_ci95(s);
  const ex::Interval b = ex::bootstrap_mean_ci95(s);
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  // Close to the normal-theory interval mean +/- 1.96 sd / sqrt(n) (mean 2.075, sd 1.79).
  double mean = 0.0;
  for (const double v : s) mean += v / 12.0;
  double ss = 0.0;
  for (const double v : s) ss += (v - mean) * (v - mean);
  const double half = 1.96 * std::sqrt(ss / 11.0) / std::sqrt(12.0);
  EXPECT_NEAR(a.lo, mean - half, 0.2 * half);
  EXPECT_NEAR(a.hi, mean + half, 0.2 * half);
  EXPECT_LT(a.lo, mean);
  EXPECT_GT(a.hi, mean);
  // A constant sample has a point interval; an empty one none.
  const ex::Interval c = ex::bootstrap_mean_ci95(std::vector<double>{2.5, 2.5, 2.5});
  EXPECT_EQ(c.lo, 2.5);
  EXPECT_EQ(c.hi, 2.5);
  EXPECT_TRUE(std::isnan(ex::bootstrap_mean_ci95(std::vector<double>{}).lo));
}
