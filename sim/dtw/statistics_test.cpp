// SPDX-License-Identifier: MIT
#include "sim/dtw/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace {

TEST(Statistics, FourValues) {
  const std::vector<double> v{4, 1, 3, 2};
  const auto s = sim::summarize(v);
  EXPECT_EQ(s.n, 4U);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.sd, std::sqrt(5.0 / 3.0));  // (2.25 + 0.25 + 0.25 + 2.25) / 3
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.q1, 1.75);  // rank 0.75: 1 + 0.75 (2 - 1)
  EXPECT_DOUBLE_EQ(s.q3, 3.25);  // rank 2.25: 3 + 0.25 (4 - 3)
}

TEST(Statistics, ThreeValuesUnsorted) {
  const std::vector<double> v{7, 1, 3};
  const auto s = sim::summarize(v);
  EXPECT_DOUBLE_EQ(s.mean, 11.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.sd, std::sqrt(84.0 / 9.0));  // (100 + 64 + 4) / 9 / 2
  EXPECT_DOUBLE_EQ(s.median, 3.0);
  EXPECT_DOUBLE_EQ(s.q1, 2.0);  // rank 0.5 between 1 and 3
  EXPECT_DOUBLE_EQ(s.q3, 5.0);  // rank 1.5 between 3 and 7
}

TEST(Statistics, SmallSamples) {
  const auto one = sim::summarize(std::vector<double>{5});
  EXPECT_EQ(one.n, 1U);
  EXPECT_EQ(one.mean, 5.0);
  EXPECT_TRUE(std::isnan(one.sd));
  EXPECT_EQ(one.q1, 5.0);
  EXPECT_EQ(one.median, 5.0);
  EXPECT_EQ(one.q3, 5.0);
  const auto none = sim::summarize(std::vector<double>{});
  EXPECT_EQ(none.n, 0U);
  EXPECT_TRUE(std::isnan(none.mean));
  EXPECT_TRUE(std::isnan(none.median));
}

TEST(Statistics, QuantileEnds) {
  const std::vector<double> sorted{10, 20, 30};
  EXPECT_EQ(sim::quantile_sorted(sorted, 0.0), 10.0);
  EXPECT_EQ(sim::quantile_sorted(sorted, 1.0), 30.0);
  EXPECT_EQ(sim::quantile_sorted(sorted, 0.9), 28.0);  // rank 1.8: 20 + 0.8 * 10
}

TEST(Statistics, NonFiniteIsNamed) {
  try {
    sim::summarize(std::vector<double>{1, 2, std::numeric_limits<double>::quiet_NaN()});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "summarize: value 2 is not finite");
  }
}

}  // namespace
