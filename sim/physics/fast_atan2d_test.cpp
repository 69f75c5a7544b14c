// SPDX-License-Identifier: MIT
#include "sim/physics/fast_atan2d.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace {

TEST(FastAtan2d, WithinOneEMinus15AllAroundTheCircle) {
  double worst = 0.0;
  // Directions every ~1e-5 rad at radii over 312 decades, so every octant, both halves of the
  // range reduction and the fix-ups are covered.
  for (const double radius : {1e-300, 1e-12, 0.3, 1.0, 17.0, 1e12}) {
    for (int i = 0; i <= 628'318; ++i) {
      const double ang = -3.14159 + static_cast<double>(i) * 1.0e-5;
      const double y = radius * std::sin(ang);
      const double x = radius * std::cos(ang);
      worst = std::max(worst, std::fabs(sim::fast_atan2d(y, x) - std::atan2(y, x)));
    }
  }
  std::printf("fast_atan2d: worst absolute error %.3g rad\n", worst);
  EXPECT_LT(worst, 1e-15);
}

TEST(FastAtan2d, AxesZerosAndNonFiniteFollowLibm) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const double y : {0.0, -0.0, 1.0, -1.0, inf, -inf}) {
    for (const double x : {0.0, -0.0, 1.0, -1.0, inf, -inf}) {
      EXPECT_NEAR(sim::fast_atan2d(y, x), std::atan2(y, x), 1e-15) << y << ", " << x;
      EXPECT_EQ(std::signbit(sim::fast_atan2d(y, x)), std::signbit(std::atan2(y, x)))
          << y << ", " << x;
    }
  }
  EXPECT_TRUE(std::isnan(sim::fast_atan2d(nan, 1.0)));
  EXPECT_TRUE(std::isnan(sim::fast_atan2d(1.0, nan)));
  // The reduction's boundary and the octant edges.
  const double t8 = std::tan(std::numbers::pi / 8.0);
  for (const double t : {std::nextafter(t8, 0.0), t8, std::nextafter(t8, 1.0), 1.0}) {
    EXPECT_NEAR(sim::fast_atan2d(t, 1.0), std::atan(t), 1e-15) << t;
  }
}

}  // namespace
