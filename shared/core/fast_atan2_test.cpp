// SPDX-License-Identifier: MIT
#include "shared/core/fast_atan2.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace {

double error(float got, double want) {
  return std::fabs(static_cast<double>(got) - want);
}

TEST(FastAtan2, MatchesTheLibraryAllAroundTheCircle) {
  double worst = 0.0;
  // Directions every ~1e-4 rad at several radii, so every octant and both fix-ups are covered.
  for (const float radius : {1.0e-6F, 0.3F, 1.0F, 7.0F, 1.0e5F}) {
    for (int i = 0; i < 62'832; ++i) {
      const double ang = -3.14159 + static_cast<double>(i) * 1.0e-4;
      const float y = radius * static_cast<float>(std::sin(ang));
      const float x = radius * static_cast<float>(std::cos(ang));
      worst = std::max(worst, error(fc::fast_atan2(y, x),
                                    std::atan2(static_cast<double>(y), static_cast<double>(x))));
    }
  }
  std::printf("fast_atan2: worst absolute error %.3g rad\n", worst);
  EXPECT_LT(worst, 4e-7);
}

TEST(FastAtan2, AxesZeroAndNonFinite) {
  EXPECT_EQ(fc::fast_atan2(0.0F, 1.0F), 0.0F);
  EXPECT_EQ(fc::fast_atan2(0.0F, 0.0F), 0.0F);
  EXPECT_NEAR(fc::fast_atan2(1.0F, 0.0F), 1.5707963F, 2e-7F);
  EXPECT_NEAR(fc::fast_atan2(-1.0F, 0.0F), -1.5707963F, 2e-7F);
  EXPECT_NEAR(fc::fast_atan2(0.0F, -1.0F), 3.1415927F, 2e-7F);
  EXPECT_TRUE(std::isnan(fc::fast_atan2(std::numeric_limits<float>::quiet_NaN(), 1.0F)));
  EXPECT_EQ(fc::fast_atan2(1.0F, std::numeric_limits<float>::infinity()), 0.0F);
}

TEST(FastAsin, MatchesTheLibraryOnMinusOneToOne) {
  double worst = 0.0;
  for (int i = -100'000; i <= 100'000; ++i) {
    const float s = static_cast<float>(i) * 1.0e-5F;
    worst = std::max(worst, error(fc::fast_asin(s), std::asin(static_cast<double>(s))));
  }
  std::printf("fast_asin: worst absolute error %.3g rad\n", worst);
  EXPECT_LT(worst, 4e-7);
  EXPECT_NEAR(fc::fast_asin(1.5F), 1.5707963F, 2e-7F);  // clamped
}

}  // namespace
