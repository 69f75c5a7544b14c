// SPDX-License-Identifier: MIT
#include "shared/control/landing_slope.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "shared/control/landing_config.hpp"

namespace {

// PX4 v1.10 defaults: FW_LND_ANG 5 deg, FW_LND_FLALT 3 m, FW_LND_HVIRT 10 m, FW_LND_TLALT -1.
// By hand: H0 = 13, d1 = 3 / tan 5 = 34.29, c = 13 * 34.29 / 3 = 148.6, L = ln(1.3) * c = 38.99,
// L - d1 = 4.70 m.
TEST(LandingSlope, DefaultGeometry) {
  const fc::LandingSlope s = fc::LandingConfig{}.slope();
  EXPECT_NEAR(s.flare_start_distance_m(), 34.290F, 1e-3F);
  EXPECT_NEAR(s.flare_length_m(), 38.99F, 0.01F);
  EXPECT_NEAR(s.motor_limit_alt_m(), 1.98F, 1e-5F);  // 0.66 * FW_LND_FLALT
  EXPECT_NEAR(s.flare_alt_m(), 3.0F, 0.0F);
  // The slope: 0 at L - d1, FLALT at L, tan(5 deg) per metre.
  EXPECT_NEAR(s.slope_altitude(4.70F), 0.0F, 1e-3F);
  EXPECT_NEAR(s.slope_altitude(s.flare_length_m()), 3.0F, 1e-4F);
  EXPECT_NEAR(s.slope_altitude(400.0F), (400.0F - 4.70F) * std::tan(0.0872665F), 1e-3F);
  // The flare: FLALT at L (meets the slope), 0 at the landing point, never below 0 on the way.
  EXPECT_NEAR(s.flare_altitude(s.flare_length_m()), 3.0F, 1e-4F);
  EXPECT_NEAR(s.flare_altitude(0.0F), 0.0F, 1e-4F);
  EXPECT_NEAR(s.flare_altitude(100.0F), 3.0F, 1e-4F);  // flat beyond L (clamped)
  // Same gradient as the slope where they meet; HVIRT / c at the ground (sink / speed 0.067).
  const float h = 0.01F;
  const float g_meet =
      (s.flare_altitude(s.flare_length_m()) - s.flare_altitude(s.flare_length_m() - h)) / h;
  EXPECT_NEAR(g_meet, std::tan(0.0872665F), 1e-3F);
  EXPECT_NEAR((s.flare_altitude(h) - s.flare_altitude(0.0F)) / h, 10.0F / 148.6F, 1e-3F);
  // Past the landing point the "save" variants are 0.
  EXPECT_EQ(s.slope_altitude_save(50.0F, true), 0.0F);
  EXPECT_EQ(s.flare_altitude_save(20.0F, true), 0.0F);
  EXPECT_EQ(s.flare_altitude_save(0.0F, false), s.flare_altitude(0.0F));
}

TEST(LandingSlope, ThrottleLimitHeightAndSteeperSlope) {
  fc::LandingSlope s;
  s.configure(8.0F * 3.14159265F / 180.0F, 3.0F, 10.0F, 1.5F);
  EXPECT_EQ(s.motor_limit_alt_m(), 1.5F);
  EXPECT_NEAR(s.flare_start_distance_m(), 3.0F / std::tan(8.0F * 3.14159265F / 180.0F), 1e-3F);
  EXPECT_NEAR(s.slope_altitude(s.flare_length_m()), 3.0F, 1e-4F);
  EXPECT_NEAR(s.flare_altitude(0.0F), 0.0F, 1e-4F);
}

}  // namespace
