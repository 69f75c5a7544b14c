// SPDX-License-Identifier: MIT
#include "shared/failsafe/failsafe.hpp"

#include <gtest/gtest.h>

#include <array>

namespace {

using fc::FlightMode;
using fc::LinkLossAction;
using fc::NavState;
namespace cause = fc::failsafe_cause;

constexpr std::uint64_t kS = 1'000'000;

/// Inputs of a healthy airborne flight at `now`: RC, GCS and state all fresh.
fc::FailsafeInput healthy(std::uint64_t now) {
  fc::FailsafeInput in;
  in.now_us = now;
  in.rc_seen = in.gcs_seen = in.state_seen = true;
  in.rc_last_us = in.gcs_last_us = in.state_last_us = now;
  in.landed = false;
  return in;
}

fc::FailsafeConfig config(LinkLossAction rcl, LinkLossAction dll) {
  fc::FailsafeConfig c;
  c.rc_loss_action = rcl;
  c.dl_loss_action = dll;
  return c;
}

TEST(Failsafe, HealthyMissionStaysMissionWithoutEvents) {
  fc::Failsafe fs;
  for (std::uint64_t t = 0; t < 100 * kS; t += 4000) {
    EXPECT_EQ(fs.update(healthy(t)), NavState::Mission);
    EXPECT_FALSE(fs.event().has_value());
  }
  EXPECT_EQ(fs.causes(), 0);
}

TEST(Failsafe, RcLossAfterComRcLossTExactly) {
  fc::Failsafe fs;  // COM_RC_LOSS_T 0.5 s
  fs.set_mode(FlightMode::Stabilized);
  fc::FailsafeInput in = healthy(10 * kS);
  in.rc_last_us = 10 * kS - 500'000;  // exactly the time-out: not yet
  EXPECT_EQ(fs.update(in), NavState::Stabilized);
  EXPECT_FALSE(fs.rc_lost());
  in.now_us += 1;
  in.gcs_last_us = in.state_last_us = in.now_us;
  EXPECT_EQ(fs.update(in), NavState::Return);  // NAV_RCL_ACT default 2
  ASSERT_TRUE(fs.event().has_value());
  EXPECT_EQ(fs.event()->time_us, 10 * kS + 1);
  EXPECT_EQ(fs.event()->causes_before, 0);
  EXPECT_EQ(fs.event()->causes_after, cause::kRcLoss);
  EXPECT_EQ(fs.event()->from, NavState::Stabilized);
  EXPECT_EQ(fs.event()->to, NavState::Return);
}

TEST(Failsafe, RcLossAloneNeverInterruptsAMission) {
  for (auto rcl : {LinkLossAction::Hold, LinkLossAction::Return, LinkLossAction::Terminate}) {
    fc::Failsafe fs(config(rcl, LinkLossAction::Disabled));
    for (std::uint64_t t = 0; t < 60 * kS; t += 4000) {
      fc::FailsafeInput in = healthy(t);
      in.rc_last_us = 0;  // frames stopped at 0
      EXPECT_EQ(fs.update(in), NavState::Mission);
    }
    EXPECT_TRUE(fs.rc_lost());
  }
}

TEST(Failsafe, MissionFinishedWithRcAndDataLinkLostTakesTheRcAction) {
  fc::Failsafe fs(config(LinkLossAction::Hold, LinkLossAction::Disabled));
  fc::FailsafeInput in = healthy(100 * kS);
  in.rc_last_us = 0;
  in.gcs_last_us = 0;
  EXPECT_EQ(fs.update(in), NavState::Mission);  // mission still running
  in.mission_finished = true;
  EXPECT_EQ(fs.update(in), NavState::Hold);
  in.landed = true;
  EXPECT_EQ(fs.update(in), NavState::Mission);  // on the ground: no failsafe
}

TEST(Failsafe, DataLinkLossCountsOnlyAfterAFirstHeartbeat) {
  fc::Failsafe fs(config(LinkLossAction::Return, LinkLossAction::Return));
  fc::FailsafeInput in = healthy(1000 * kS);
  in.gcs_seen = false;
  in.gcs_last_us = 0;
  EXPECT_EQ(fs.update(in), NavState::Mission);
  EXPECT_FALSE(fs.data_link_lost());
  in.gcs_seen = true;
  in.gcs_last_us = 1000 * kS - 10 * kS;  // COM_DL_LOSS_T 10 s exactly
  EXPECT_EQ(fs.update(in), NavState::Mission);
  in.now_us += 1;
  EXPECT_EQ(fs.update(in), NavState::Return);
  EXPECT_TRUE(fs.data_link_lost());
  EXPECT_EQ(fs.mode(), FlightMode::Return);  // PX4 switches the main state
  // The link comes back: the return goes on.
  in.gcs_last_us = in.now_us;
  EXPECT_EQ(fs.update(in), NavState::Return);
  EXPECT_FALSE(fs.data_link_lost());
  ASSERT_TRUE(fs.event().has_value());
  EXPECT_EQ(fs.event()->causes_after, 0);  // the exit of the loss is an event
}

TEST(Failsafe, DataLinkDefaultIsOffInAMission) {
  fc::Failsafe fs;  // NAV_DLL_ACT 0
  fc::FailsafeInput in = healthy(100 * kS);
  in.gcs_last_us = 0;
  EXPECT_EQ(fs.update(in), NavState::Mission);
  EXPECT_TRUE(fs.data_link_lost());
}

TEST(Failsafe, DataLinkHoldReturnsToTheMissionWhenTheLinkIsBack) {
  fc::Failsafe fs(config(LinkLossAction::Return, LinkLossAction::Hold));
  fc::FailsafeInput in = healthy(100 * kS);
  in.gcs_last_us = 0;
  EXPECT_EQ(fs.update(in), NavState::Hold);
  EXPECT_EQ(fs.mode(), FlightMode::Mission);
  in.gcs_last_us = in.now_us;
  EXPECT_EQ(fs.update(in), NavState::Mission);
}

TEST(Failsafe, DataLinkLossOnTheGroundDoesNothing) {
  fc::Failsafe fs(config(LinkLossAction::Return, LinkLossAction::Terminate));
  fc::FailsafeInput in = healthy(100 * kS);
  in.gcs_last_us = 0;
  in.landed = true;
  EXPECT_EQ(fs.update(in), NavState::Mission);
}

TEST(Failsafe, StabilizedIgnoresTheDataLink) {
  fc::Failsafe fs(config(LinkLossAction::Return, LinkLossAction::Terminate));
  fs.set_mode(FlightMode::Stabilized);
  fc::FailsafeInput in = healthy(100 * kS);
  in.gcs_last_us = 0;
  EXPECT_EQ(fs.update(in), NavState::Stabilized);
}

TEST(Failsafe, HoldTakesTheRcActionOnlyWithoutADataLinkAction) {
  {
    fc::Failsafe fs(config(LinkLossAction::Return, LinkLossAction::Disabled));
    fs.set_mode(FlightMode::Hold);
    fc::FailsafeInput in = healthy(100 * kS);
    in.rc_last_us = 0;
    EXPECT_EQ(fs.update(in), NavState::Return);
  }
  {
    fc::Failsafe fs(config(LinkLossAction::Return, LinkLossAction::Lockdown));
    fs.set_mode(FlightMode::Hold);
    fc::FailsafeInput in = healthy(100 * kS);
    in.rc_last_us = 0;
    EXPECT_EQ(fs.update(in), NavState::Hold);
    in.gcs_last_us = 0;
    EXPECT_EQ(fs.update(in), NavState::Lockdown);
  }
}

TEST(Failsafe, ReturnIgnoresEveryLinkLoss) {
  fc::Failsafe fs(config(LinkLossAction::Terminate, LinkLossAction::Terminate));
  fs.set_mode(FlightMode::Return);
  fc::FailsafeInput in = healthy(100 * kS);
  in.rc_last_us = in.gcs_last_us = 0;
  EXPECT_EQ(fs.update(in), NavState::Return);
}

TEST(Failsafe, RcHoldEndsWhenRcIsBackButTerminationIsLatched) {
  fc::Failsafe hold(config(LinkLossAction::Hold, LinkLossAction::Disabled));
  hold.set_mode(FlightMode::Stabilized);
  fc::FailsafeInput in = healthy(100 * kS);
  in.rc_last_us = 0;
  EXPECT_EQ(hold.update(in), NavState::Hold);
  in.rc_last_us = in.now_us;
  EXPECT_EQ(hold.update(in), NavState::Stabilized);

  fc::Failsafe term(config(LinkLossAction::Terminate, LinkLossAction::Disabled));
  term.set_mode(FlightMode::Stabilized);
  in.rc_last_us = 0;
  EXPECT_EQ(term.update(in), NavState::Termination);
  EXPECT_TRUE(fc::safe_outputs(term.nav_state()));
  in.rc_last_us = in.now_us;
  EXPECT_EQ(term.update(in), NavState::Termination);
  term.set_mode(FlightMode::Mission);
  EXPECT_EQ(term.update(in), NavState::Termination);
}

TEST(Failsafe, LockdownLastsAsLongAsTheLoss) {
  fc::Failsafe fs(config(LinkLossAction::Lockdown, LinkLossAction::Disabled));
  fs.set_mode(FlightMode::Stabilized);
  fc::FailsafeInput in = healthy(100 * kS);
  in.rc_last_us = 0;
  EXPECT_EQ(fs.update(in), NavState::Lockdown);
  in.rc_last_us = in.now_us;
  EXPECT_EQ(fs.update(in), NavState::Stabilized);
}

TEST(Failsafe, NoRcEverIsRcLoss) {
  fc::Failsafe fs;
  fs.set_mode(FlightMode::Stabilized);
  fc::FailsafeInput in = healthy(0);
  in.rc_seen = false;
  EXPECT_EQ(fs.update(in), NavState::Return);
}

TEST(Failsafe, StateLossOverridesEveryModeAndEnds) {
  fc::Failsafe fs;  // FW_FS_STATE_T 0.5 s
  fc::FailsafeInput in = healthy(20 * kS);
  in.state_last_us = 20 * kS - 500'000;
  EXPECT_EQ(fs.update(in), NavState::Mission);
  in.now_us += 4000;
  EXPECT_EQ(fs.update(in), NavState::NoState);
  EXPECT_TRUE(fs.state_lost());
  EXPECT_TRUE(fc::safe_outputs(NavState::NoState));
  ASSERT_TRUE(fs.event().has_value());
  EXPECT_EQ(fs.event()->causes_after, cause::kStateLoss);
  in.state_last_us = in.now_us;  // a good state again
  EXPECT_EQ(fs.update(in), NavState::Mission);
  ASSERT_TRUE(fs.event().has_value());
  EXPECT_EQ(fs.event()->from, NavState::NoState);
  EXPECT_EQ(fs.event()->to, NavState::Mission);
  // The event is only for the update that changed something.
  EXPECT_EQ(fs.update(in), NavState::Mission);
  EXPECT_FALSE(fs.event().has_value());
}

TEST(Failsafe, AModeSelectedIsNoEventAFailsafeOverrideIs) {
  fc::Failsafe fs;
  fs.set_mode(FlightMode::Stabilized);
  EXPECT_EQ(fs.update(healthy(0)), NavState::Stabilized);
  EXPECT_FALSE(fs.event().has_value());
  fs.set_mode(FlightMode::Hold);
  EXPECT_EQ(fs.update(healthy(4000)), NavState::Hold);
  EXPECT_FALSE(fs.event().has_value());
  fc::FailsafeInput in = healthy(10 * kS);
  in.state_last_us = 0;
  EXPECT_EQ(fs.update(in), NavState::NoState);
  ASSERT_TRUE(fs.event().has_value());
  EXPECT_EQ(fs.event()->from, NavState::Hold);
}

TEST(Failsafe, NoStateYetIsStateLoss) {
  fc::Failsafe fs;
  fc::FailsafeInput in = healthy(0);
  in.state_seen = false;
  EXPECT_EQ(fs.update(in), NavState::NoState);
}

TEST(Failsafe, ClockGoingBackIsNoTimePassed) {
  fc::Failsafe fs;
  fs.set_mode(FlightMode::Stabilized);
  fc::FailsafeInput in = healthy(1 * kS);
  in.rc_last_us = 5 * kS;  // frame stamped after now
  EXPECT_EQ(fs.update(in), NavState::Stabilized);
}

TEST(Failsafe, FailsafeChannelValue) {
  fc::FailsafeConfig c;
  std::array<std::uint16_t, 8> ch{1500, 1500, 1000, 1500, 1500, 1500, 1500, 1000};
  EXPECT_FALSE(fc::rc_failsafe_value(ch, c));  // RC_FAILS_THR 0: off
  c.rc_fails_thr_us = 950;
  EXPECT_FALSE(fc::rc_failsafe_value(ch, c));  // throttle at 1000: above
  ch[2] = 900;                                 // the receiver's failsafe throttle
  EXPECT_TRUE(fc::rc_failsafe_value(ch, c));
  ch[2] = 0;  // absent channel: no value
  EXPECT_FALSE(fc::rc_failsafe_value(ch, c));
  c.rc_fails_channel = 9;  // beyond the frame
  EXPECT_FALSE(fc::rc_failsafe_value(ch, c));
  c.rc_fails_channel = 8;
  ch[7] = 900;
  EXPECT_TRUE(fc::rc_failsafe_value(ch, c));
}

TEST(Failsafe, AutoRecoveryNavStatesPerLossAndMode) {
  const auto ar = LinkLossAction::AutoRecover;
  {
    // Data link in a mission: AUTO_RTGS; the mode is kept (no main-state switch as for RTL).
    fc::Failsafe fs(config(LinkLossAction::Return, ar));
    fc::FailsafeInput in = healthy(100 * kS);
    in.gcs_last_us = 0;
    EXPECT_EQ(fs.update(in), NavState::DataLinkRecover);
    EXPECT_EQ(fs.mode(), FlightMode::Mission);
    in.gcs_last_us = in.now_us;  // back in the comms hold (no stay_in_failsafe): the mission
    EXPECT_EQ(fs.update(in), NavState::Mission);
  }
  {
    // RC in Stabilized: AUTO_RCRECOVER, Stabilized again when RC is back.
    fc::Failsafe fs(config(ar, LinkLossAction::Disabled));
    fs.set_mode(FlightMode::Stabilized);
    fc::FailsafeInput in = healthy(100 * kS);
    in.rc_last_us = 0;
    EXPECT_EQ(fs.update(in), NavState::RcRecover);
    in.rc_last_us = in.now_us;
    EXPECT_EQ(fs.update(in), NavState::Stabilized);
  }
  {
    // Hold: the data-link recovery, or the RC one when no data-link action is set.
    fc::Failsafe fs(config(ar, ar));
    fs.set_mode(FlightMode::Hold);
    fc::FailsafeInput in = healthy(100 * kS);
    in.rc_last_us = 0;
    EXPECT_EQ(fs.update(in), NavState::Hold);  // RC alone, NAV_DLL_ACT set: hold goes on
    in.gcs_last_us = 0;
    EXPECT_EQ(fs.update(in), NavState::DataLinkRecover);
    fc::Failsafe rc_only(config(ar, LinkLossAction::Disabled));
    rc_only.set_mode(FlightMode::Hold);
    EXPECT_EQ(rc_only.update(in), NavState::RcRecover);
  }
}

TEST(Failsafe, StayInFailsafeKeepsTheRecoveryInAMissionOnly) {
  fc::Failsafe fs(config(LinkLossAction::Return, LinkLossAction::AutoRecover));
  fc::FailsafeInput in = healthy(100 * kS);
  in.gcs_last_us = 0;
  ASSERT_EQ(fs.update(in), NavState::DataLinkRecover);
  in.gcs_last_us = in.now_us;
  in.stay_in_failsafe = true;  // past the comms hold
  EXPECT_EQ(fs.update(in), NavState::DataLinkRecover);
  EXPECT_FALSE(fs.data_link_lost());
  // Another mode selected ends it (PX4's stay_in_failsafe is read in Mission only).
  fs.set_mode(FlightMode::Hold);
  EXPECT_EQ(fs.update(in), NavState::Hold);
}

TEST(Failsafe, TheNavigatorsTerminationRequestIsLatched) {
  fc::Failsafe fs(config(LinkLossAction::AutoRecover, LinkLossAction::Disabled));
  fs.set_mode(FlightMode::Stabilized);
  fc::FailsafeInput in = healthy(100 * kS);
  in.rc_last_us = 0;
  ASSERT_EQ(fs.update(in), NavState::RcRecover);
  in.flight_termination = true;
  EXPECT_EQ(fs.update(in), NavState::Termination);
  ASSERT_TRUE(fs.event().has_value());
  EXPECT_EQ(fs.event()->from, NavState::RcRecover);
  in.flight_termination = false;
  in.rc_last_us = in.now_us;
  EXPECT_EQ(fs.update(in), NavState::Termination);
}

TEST(Failsafe, DataLinkLossesAreCounted) {
  fc::Failsafe fs;
  fc::FailsafeInput in = healthy(100 * kS);
  EXPECT_EQ(fs.data_link_loss_count(), 0U);
  for (std::uint32_t n = 1; n <= 3; ++n) {
    in.now_us += 20 * kS;  // 20 s without a heartbeat: lost
    in.rc_last_us = in.state_last_us = in.now_us;
    fs.update(in);
    fs.update(in);  // still the same loss
    EXPECT_EQ(fs.data_link_loss_count(), n);
    in.gcs_last_us = in.now_us;  // back
    fs.update(in);
    EXPECT_FALSE(fs.data_link_lost());
  }
}

}  // namespace
