// SPDX-License-Identifier: MIT
// PX4 v1.10 catapult detection: a_x > LAUN_CAT_A (30 m/s^2) continuously for longer than
// LAUN_CAT_T (0.05 s), then LAUN_CAT_MDEL s of idle throttle before full throttle.
#include "shared/control/launch_detector.hpp"

#include <gtest/gtest.h>

namespace {

fc::LaunchConfig enabled(float motor_delay_s = 0.0F) {
  fc::LaunchConfig c;
  c.enabled = true;
  c.motor_delay_s = motor_delay_s;
  return c;
}

TEST(LaunchDetector, DisabledFliesAtOnce) {
  fc::LaunchDetector d;  // LAUN_ALL_ON = 0 by default
  EXPECT_EQ(d.update(0.01F, 0.0F), fc::LaunchState::MotorsEnabled);
  EXPECT_FLOAT_EQ(d.pitch_max(0.7F), 0.7F);
}

TEST(LaunchDetector, NeedsAccelerationLongerThanThreshold) {
  // dt 0.0125 s (exact in binary): after 4 samples the time is exactly 0.05 s, which is not longer
  // than LAUN_CAT_T; the 5th sample (0.0625 s) launches.
  fc::LaunchDetector d(enabled());
  for (int i = 0; i < 4; ++i) EXPECT_EQ(d.update(0.0125F, 35.0F), fc::LaunchState::Waiting);
  EXPECT_EQ(d.update(0.0125F, 35.0F), fc::LaunchState::MotorsEnabled);
  // 30 m/s^2 exactly is not above the threshold.
  fc::LaunchDetector d2(enabled());
  for (int i = 0; i < 20; ++i) d2.update(0.0125F, 30.0F);
  EXPECT_FALSE(d2.launched());
}

TEST(LaunchDetector, AShortBumpResets) {
  fc::LaunchDetector d(enabled());
  for (int i = 0; i < 4; ++i) d.update(0.0125F, 35.0F);
  d.update(0.0125F, 29.0F);  // below 30: the timer restarts
  for (int i = 0; i < 4; ++i) d.update(0.0125F, 35.0F);
  EXPECT_FALSE(d.launched());
  d.update(0.0125F, 35.0F);
  EXPECT_TRUE(d.launched());
}

TEST(LaunchDetector, MotorDelayAndPitchLimit) {
  // LAUN_CAT_MDEL 0.5 s: control first (pitch limited to LAUN_CAT_PMAX), motor after > 0.5 s.
  fc::LaunchDetector d(enabled(0.5F));
  for (int i = 0; i < 5; ++i) d.update(0.0125F, 40.0F);
  EXPECT_EQ(d.state(), fc::LaunchState::ControlEnabled);
  EXPECT_FLOAT_EQ(d.pitch_max(0.78F), 0.52359878F);
  for (int i = 0; i < 40; ++i) d.update(0.0125F, 0.0F);  // 0.5 s: not yet longer than the delay
  EXPECT_EQ(d.state(), fc::LaunchState::ControlEnabled);
  d.update(0.0125F, 0.0F);
  EXPECT_EQ(d.state(), fc::LaunchState::MotorsEnabled);
  EXPECT_FLOAT_EQ(d.pitch_max(0.78F), 0.78F);
}

TEST(LaunchDetector, WaitingLimitsPitch) {
  fc::LaunchDetector d(enabled());
  EXPECT_FLOAT_EQ(d.pitch_max(0.78F), 0.52359878F);
}

}  // namespace
