// SPDX-License-Identifier: MIT
#include "shared/failsafe/auto_recovery.hpp"

#include <gtest/gtest.h>

namespace {

constexpr float kDt = 0.02F;      // the position control's step
constexpr float kAccept = 60.0F;  // 1.2 NAV_LOITER_RAD
constexpr float kAltAccept = 10.0F;

fc::AutoRecoveryConfig config() {
  fc::AutoRecoveryConfig c;
  c.rc_loiter_time_s = 3.0F;
  c.comms_hold = {Eigen::Vector2f(400.0F, 0.0F), 80.0F};
  c.comms_hold_time_s = 2.0F;
  c.airfield_home = {Eigen::Vector2f(0.0F, 300.0F), 60.0F};
  c.airfield_home_time_s = 1.0F;
  c.max_dl_losses = 2;
  return c;
}

/// Steps at `pos`/`alt` until the stage changes or `max_s` passed; returns the seconds stepped.
float run_until_change(fc::AutoRecovery& r, const Eigen::Vector2f& pos, float alt, float max_s) {
  const fc::RecoveryStage s0 = r.stage();
  float t = 0.0F;
  while (r.stage() == s0 && t < max_s) {
    r.update(kDt, pos, alt, kAccept, kAltAccept);
    t += kDt;
  }
  return t;
}

TEST(AutoRecovery, RcLossLoitersWhereItHappenedThenTerminates) {
  fc::AutoRecovery r(config());
  const Eigen::Vector2f at(120.0F, -40.0F);
  EXPECT_EQ(r.start_rc(at, 75.0F), fc::RecoveryStage::RcLoiter);
  EXPECT_EQ(r.target().ne, at);
  EXPECT_FLOAT_EQ(r.target().alt_m, 75.0F);
  EXPECT_FALSE(r.stay_in_failsafe());
  EXPECT_FALSE(r.termination_requested());
  // Reached on the first step (the aircraft is at the centre), then NAV_RCL_LT = 3 s of waiting.
  const float t = run_until_change(r, at, 75.0F, 10.0F);
  EXPECT_NEAR(t, 3.0F + kDt, 1.5F * kDt);
  EXPECT_EQ(r.stage(), fc::RecoveryStage::Terminate);
  EXPECT_TRUE(r.termination_requested());
  EXPECT_TRUE(r.stay_in_failsafe());
}

TEST(AutoRecovery, RcLoiterTimeNotPositiveTerminatesAtOnce) {
  for (const float lt : {0.0F, -1.0F}) {
    fc::AutoRecoveryConfig c = config();
    c.rc_loiter_time_s = lt;
    fc::AutoRecovery r(c);
    EXPECT_EQ(r.start_rc(Eigen::Vector2f::Zero(), 50.0F), fc::RecoveryStage::Terminate) << lt;
    EXPECT_TRUE(r.termination_requested());
  }
}

TEST(AutoRecovery, TheWaitStartsOnlyOnceTheCircleIsReached) {
  fc::AutoRecovery r(config());
  r.start_dl(1);
  ASSERT_EQ(r.stage(), fc::RecoveryStage::CommsHold);
  // Far away: 30 s go by and nothing happens.
  EXPECT_GE(run_until_change(r, Eigen::Vector2f(-500.0F, 0.0F), 80.0F, 30.0F), 30.0F);
  EXPECT_FALSE(r.reached());
  // Horizontally inside but 20 m too low: not reached (NAV_FW_ALT_RAD).
  r.update(kDt, Eigen::Vector2f(400.0F, 0.0F), 60.0F, kAccept, kAltAccept);
  EXPECT_FALSE(r.reached());
  // At the acceptance radius's edge: reached (3-D distance 59.9 m).
  r.update(kDt, Eigen::Vector2f(400.0F, 59.0F), 70.0F, kAccept, kAltAccept);
  EXPECT_TRUE(r.reached());
  EXPECT_FLOAT_EQ(r.time_left_s(), 2.0F);
  // The wait counts wherever the aircraft is from then on (PX4: time since first inside).
  const float t = run_until_change(r, Eigen::Vector2f(400.0F, 200.0F), 80.0F, 10.0F);
  EXPECT_NEAR(t, 2.0F, 1.5F * kDt);
  EXPECT_EQ(r.stage(), fc::RecoveryStage::AirfieldHome);
}

TEST(AutoRecovery, DataLinkLossFliesCommsHoldThenAirfieldHomeThenTerminates) {
  const fc::AutoRecoveryConfig c = config();
  fc::AutoRecovery r(c);
  EXPECT_EQ(r.start_dl(1), fc::RecoveryStage::CommsHold);
  EXPECT_EQ(r.target().ne, c.comms_hold.ne);
  EXPECT_FLOAT_EQ(r.target().alt_m, 80.0F);
  EXPECT_FALSE(r.stay_in_failsafe());  // the link back in the comms hold: the mission goes on
  run_until_change(r, c.comms_hold.ne, c.comms_hold.alt_m, 10.0F);
  ASSERT_EQ(r.stage(), fc::RecoveryStage::AirfieldHome);
  EXPECT_EQ(r.target().ne, c.airfield_home.ne);
  EXPECT_FLOAT_EQ(r.target().alt_m, 60.0F);
  EXPECT_TRUE(r.stay_in_failsafe());  // PX4: past the comms hold it stays in the recovery
  EXPECT_FALSE(r.termination_requested());
  const float t = run_until_change(r, c.airfield_home.ne, c.airfield_home.alt_m, 10.0F);
  EXPECT_NEAR(t, 1.0F + kDt, 1.5F * kDt);
  EXPECT_EQ(r.stage(), fc::RecoveryStage::Terminate);
  EXPECT_TRUE(r.termination_requested());
  // Terminate is the end: further steps change nothing.
  run_until_change(r, Eigen::Vector2f::Zero(), 0.0F, 1.0F);
  EXPECT_EQ(r.stage(), fc::RecoveryStage::Terminate);
}

TEST(AutoRecovery, MoreLossesThanNavDllNGoStraightToAirfieldHome) {
  fc::AutoRecovery r(config());  // NAV_DLL_N = 2
  EXPECT_EQ(r.start_dl(2), fc::RecoveryStage::CommsHold);
  EXPECT_EQ(r.start_dl(3), fc::RecoveryStage::AirfieldHome);
  EXPECT_TRUE(r.stay_in_failsafe());
}

TEST(AutoRecovery, SkippingTheCommsHoldGoesToAirfieldHomeWithoutStaying) {
  fc::AutoRecoveryConfig c = config();
  c.skip_comms_hold = true;
  fc::AutoRecovery r(c);
  EXPECT_EQ(r.start_dl(1), fc::RecoveryStage::AirfieldHome);
  // PX4 sets stay_in_failsafe only on the way from the comms hold or past NAV_DLL_N.
  EXPECT_FALSE(r.stay_in_failsafe());
}

TEST(AutoRecovery, EachActivationStartsAfreshAndStopEndsIt) {
  const fc::AutoRecoveryConfig c = config();
  fc::AutoRecovery r(c);
  r.start_dl(1);
  run_until_change(r, c.comms_hold.ne, c.comms_hold.alt_m, 10.0F);
  ASSERT_EQ(r.stage(), fc::RecoveryStage::AirfieldHome);
  r.stop();
  EXPECT_FALSE(r.active());
  EXPECT_FALSE(r.termination_requested());
  // The next loss (the second) starts at the comms hold again, with its full wait.
  EXPECT_EQ(r.start_dl(2), fc::RecoveryStage::CommsHold);
  EXPECT_FALSE(r.reached());
  EXPECT_FLOAT_EQ(r.time_left_s(), 2.0F);
  EXPECT_FALSE(r.stay_in_failsafe());
}

TEST(AutoRecovery, AZeroWaitAdvancesOnArrival) {
  fc::AutoRecoveryConfig c = config();
  c.comms_hold_time_s = 0.0F;
  fc::AutoRecovery r(c);
  r.start_dl(1);
  r.update(kDt, c.comms_hold.ne, c.comms_hold.alt_m, kAccept, kAltAccept);
  EXPECT_EQ(r.stage(), fc::RecoveryStage::AirfieldHome);
}

}  // namespace
