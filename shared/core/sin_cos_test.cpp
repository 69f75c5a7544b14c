// SPDX-License-Identifier: MIT
#include "shared/core/sin_cos.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace {

TEST(SinCos, MatchesTheLibraryOverTheAttitudeRangeAndBeyond) {
  double worst = 0.0;
  float worst_x = 0.0F;
  // Every 1e-4 rad over +-4 pi (all quadrants, both signs), then sparser out to the limit.
  for (int i = -125'664; i <= 125'664; ++i) {
    const float x = static_cast<float>(i) * 1.0e-4F;
    const fc::SinCos sc = fc::sin_cos(x);
    const double e =
        std::max(std::fabs(static_cast<double>(sc.sin) - std::sin(static_cast<double>(x))),
                 std::fabs(static_cast<double>(sc.cos) - std::cos(static_cast<double>(x))));
    if (e > worst) {
      worst = e;
      worst_x = x;
    }
  }
  for (int i = -10'000; i <= 10'000; ++i) {
    const float x = static_cast<float>(i) * 0.9999F;
    const fc::SinCos sc = fc::sin_cos(x);
    worst =
        std::max({worst, std::fabs(static_cast<double>(sc.sin) - std::sin(static_cast<double>(x))),
                  std::fabs(static_cast<double>(sc.cos) - std::cos(static_cast<double>(x)))});
  }
  std::printf("sin_cos: worst absolute error %.3g (at x = %.4f)\n", worst,
              static_cast<double>(worst_x));
  EXPECT_LT(worst, 3e-7);  // 1.4e-7 measured on x86-64; FMA contraction may move it
}

TEST(SinCos, ExactAtZeroAndQuadrantSigns) {
  EXPECT_EQ(fc::sin_cos(0.0F).sin, 0.0F);
  EXPECT_EQ(fc::sin_cos(0.0F).cos, 1.0F);
  const float half_pi = 1.57079633F;
  EXPECT_NEAR(fc::sin_cos(half_pi).sin, 1.0F, 1e-7F);
  EXPECT_NEAR(fc::sin_cos(-half_pi).sin, -1.0F, 1e-7F);
  EXPECT_NEAR(fc::sin_cos(2.0F * half_pi).cos, -1.0F, 1e-7F);
  EXPECT_NEAR(fc::sin_cos(3.0F * half_pi).sin, -1.0F, 1e-7F);
}

TEST(SinCos, LargeAndNonFiniteFallBackToTheLibrary) {
  EXPECT_EQ(fc::sin_cos(3.0e5F).sin, std::sin(3.0e5F));
  EXPECT_TRUE(std::isnan(fc::sin_cos(std::numeric_limits<float>::quiet_NaN()).cos));
  EXPECT_TRUE(std::isnan(fc::sin_cos(std::numeric_limits<float>::infinity()).sin));
}

}  // namespace
