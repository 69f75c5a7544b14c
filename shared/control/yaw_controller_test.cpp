// SPDX-License-Identifier: MIT
#include "shared/control/yaw_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

constexpr float kDeg = 0.017453292F;
// PX4 v1.10 defaults FW_YR_P 0.05, FW_YR_I 0.1, FW_YR_FF 0.3, FW_YR_IMAX 0.2.
const fc::RateGains kYaw{0.05F, 0.1F, 0.3F, 0.2F};

TEST(YawController, CoordinatedTurnRate) {
  fc::YawController c;
  // phi 0.3, theta 0.1, V 15: tan(0.3) cos(0.1) g / 15 = 0.309336*0.995004*9.80665/15 = 0.201227
  EXPECT_NEAR(c.angle_step(0.3F, 0.1F, 0.5F, 15.0F, 10.0F), 0.201227F, 1e-5F);
}

TEST(YawController, RollClampedByRollSetpoint) {
  fc::YawController c;
  // |phi_sp| = 0.2 < phi = 0.3: tan(0.2) g / 15 = 0.202710*9.80665/15 = 0.132527
  EXPECT_NEAR(c.angle_step(0.3F, 0.0F, -0.2F, 15.0F, 10.0F), 0.132527F, 1e-5F);
  // Wings level commanded: no turn rate whatever the bank.
  EXPECT_FLOAT_EQ(c.angle_step(0.3F, 0.0F, 0.0F, 15.0F, 10.0F), 0.0F);
}

TEST(YawController, RollClampedTo80DegAndSlowAirspeedToVmin) {
  fc::YawController c;
  // phi 85 deg, phi_sp 90 deg -> 80 deg; V 5 < Vmin 10: tan(80 deg) g / 10 = 5.671282*0.980665
  // = 5.561628
  EXPECT_NEAR(c.angle_step(85 * kDeg, 0.0F, 90 * kDeg, 5.0F, 10.0F), 5.561628F, 1e-3F);
}

TEST(YawController, InvertedKeepsPreviousSetpoint) {
  fc::YawController c;
  const float prev = c.angle_step(0.3F, 0.1F, 0.5F, 15.0F, 10.0F);
  EXPECT_FLOAT_EQ(c.angle_step(100 * kDeg, 0.0F, 120 * kDeg, 15.0F, 10.0F), prev);
  EXPECT_FLOAT_EQ(c.angle_step(std::nanf(""), 0.0F, 0.5F, 15.0F, 10.0F), prev);
}

TEST(YawController, RateLoopOwnForm) {
  fc::YawController c;
  c.set_rate_gains(kYaw);
  // S = 1.5, V = Vmin = 10: e = 0.2; I = 0.1*0.2*0.004 = 0.00008 (no S)
  // u = (0.2*0.3 + 0.2*0.05 + 0.00008) * 2.25 = 0.07008*2.25 = 0.15768
  EXPECT_NEAR(c.rate_step(0.2F, 0.0F, 1.5F, 10.0F, 10.0F, 0.004F, false), 0.15768F, 1e-6F);
  EXPECT_NEAR(c.integrator(), 0.00008F, 1e-9F);
}

TEST(YawController, HalfVminGateReadsTheAirspeedRaisedToVmin) {
  // PX4 ecl_yaw_controller: airspeed = max(airspeed, Vmin) first, then the integrator runs while
  // airspeed > 0.5 Vmin, so 4.9 m/s (raised to 10) still integrates: I = 0.1 * 0.2 * 0.004.
  fc::YawController c;
  c.set_rate_gains(kYaw);
  c.rate_step(0.2F, 0.0F, 1.0F, 4.9F, 10.0F, 0.004F, false);
  EXPECT_NEAR(c.integrator(), 0.00008F, 1e-9F);
}

TEST(YawController, AntiWindupLockAndLimit) {
  fc::YawController c;
  c.set_rate_gains(kYaw);
  // e = 10, dt 0.5: I = 0.1*10*0.5 = 0.5 -> 0.2; u = (0 + 0.5 + 0.2) * 1 = 0.7
  EXPECT_NEAR(c.rate_step(0.0F, -10.0F, 1.0F, 15.0F, 10.0F, 0.5F, false), 0.7F, 1e-6F);
  EXPECT_FLOAT_EQ(c.integrator(), 0.2F);
  // Saturate: e = 30 -> u = 1.5 + 0.2 > 1; the next positive error must not grow I (at the limit
  // anyway) and a negative one shrinks it: e = -1 -> 0.2 - 0.1*1*0.004 = 0.1996
  c.rate_step(0.0F, -30.0F, 1.0F, 15.0F, 10.0F, 0.004F, false);
  EXPECT_GT(c.last_output(), 1.0F);
  c.rate_step(0.0F, 1.0F, 1.0F, 15.0F, 10.0F, 0.004F, false);
  EXPECT_NEAR(c.integrator(), 0.1996F, 1e-6F);
  c.rate_step(0.0F, -5.0F, 1.0F, 15.0F, 10.0F, 0.6F, false);  // dt > 0.5: locked
  EXPECT_NEAR(c.integrator(), 0.1996F, 1e-6F);
  c.reset_integrator();
  EXPECT_EQ(c.integrator(), 0.0F);
}

}  // namespace
