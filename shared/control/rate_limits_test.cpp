// SPDX-License-Identifier: MIT
#include "shared/control/rate_limits.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

TEST(RateLimits, ClampsEachAxis) {
  // roll 1.0, pitch +0.8 / -0.5, yaw 0.6 rad/s.
  const fc::BodyRateLimits l{1.0F, 0.8F, 0.5F, 0.6F};
  const Eigen::Vector3f a = fc::clamp_body_rates({2.0F, 1.0F, -3.0F}, l);
  EXPECT_FLOAT_EQ(a.x(), 1.0F);
  EXPECT_FLOAT_EQ(a.y(), 0.8F);
  EXPECT_FLOAT_EQ(a.z(), -0.6F);
  const Eigen::Vector3f b = fc::clamp_body_rates({-2.0F, -1.0F, 0.3F}, l);
  EXPECT_FLOAT_EQ(b.x(), -1.0F);
  EXPECT_FLOAT_EQ(b.y(), -0.5F);  // pitch-down limit is its own
  EXPECT_FLOAT_EQ(b.z(), 0.3F);   // inside: unchanged
}

TEST(RateLimits, ZeroPinsTheRate) {
  // v1.10 ECL: rate_sp = constrain(rate_sp, -max, max); a limit of 0 gives 0 (no "0.01 means
  // unlimited" rule).
  const Eigen::Vector3f a = fc::clamp_body_rates({5.0F, -5.0F, 5.0F}, {0.0F, 0.0F, 0.0F, 0.0F});
  EXPECT_FLOAT_EQ(a.x(), 0.0F);
  EXPECT_FLOAT_EQ(a.y(), 0.0F);
  EXPECT_FLOAT_EQ(a.z(), 0.0F);
}

TEST(RateLimits, DefaultsAreV110) {
  // FW_R_RMAX 70, FW_P_RMAX_POS / NEG 60 / 60, FW_Y_RMAX 50 deg/s.
  const Eigen::Vector3f a = fc::clamp_body_rates({5.0F, -5.0F, 5.0F}, fc::BodyRateLimits{});
  EXPECT_FLOAT_EQ(a.x(), 70.0F * 0.017453292F);
  EXPECT_FLOAT_EQ(a.y(), -60.0F * 0.017453292F);
  EXPECT_FLOAT_EQ(a.z(), 50.0F * 0.017453292F);
}

TEST(RateLimits, NanPassesThroughForTheRateLoopToReject) {
  const Eigen::Vector3f a = fc::clamp_body_rates({std::nanf(""), 0.0F, 0.0F}, {1, 1, 1, 1});
  EXPECT_TRUE(std::isnan(a.x()));
}

}  // namespace
