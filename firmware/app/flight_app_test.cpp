// SPDX-License-Identifier: MIT
#include "firmware/app/flight_app.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "firmware/app/param_table.hpp"
#include "shared/core/schedule.hpp"
#include "shared/core/testing/allocation_counter.hpp"

namespace {

fc::VehicleState cruising(std::uint64_t t_us) {
  fc::VehicleState s;
  s.time_us = t_us;
  s.pos_ned = {0.0F, 0.0F, -50.0F};
  s.vel_ned = {15.0F, 0.0F, 0.0F};
  s.accel_b = {0.0F, 0.0F, -9.81F};
  s.airspeed_ias = s.airspeed_tas = 15.0F;
  s.airspeed_valid = true;
  s.landed = false;
  return s;
}

hal::RcFrame rc_with_switch(std::uint16_t ch8_us) {
  hal::RcFrame rc;
  rc.channel_count = 8;
  rc.pulse_us.fill(1500);
  rc.pulse_us[7] = ch8_us;
  return rc;
}

const std::array<fc::MissionItem, 2> kMission{{
    {fc::MissionCommand::Waypoint, 500.0F, 0.0F, 50.0F},
    {fc::MissionCommand::LoiterUnlimited, 500.0F, 500.0F, 50.0F},
}};

struct App {
  fc::ParamStore params{fw::kParamTable};
  fw::AppConfigResult cfg = fw::load_app_config(params);
  fw::FlightApp app{cfg.config};
};

TEST(FlightApp, DefaultParametersLoad) {
  App a;
  EXPECT_TRUE(a.cfg.ok()) << a.cfg.param << ": " << a.cfg.reason;
  EXPECT_TRUE(a.app.load_mission(kMission).ok());
}

TEST(FlightApp, RejectedStateHoldsOutputsAndIsCounted) {
  App a;
  ASSERT_TRUE(a.app.load_mission(kMission).ok());
  const auto rc = rc_with_switch(1000);
  const fc::ActuatorCommands first = a.app.tick(0, cruising(0), rc);
  fc::VehicleState bad = cruising(4000);
  bad.rates_b.x() = std::nanf("");
  const fc::ActuatorCommands held = a.app.tick(4000, bad, rc);
  EXPECT_EQ(a.app.status().nonfinite_state_count, 1U);
  for (std::size_t i = 0; i < fc::kActuatorCount; ++i) {
    EXPECT_EQ(held.value[i], first.value[i]);
    EXPECT_TRUE(std::isfinite(held.value[i]));
  }
}

TEST(FlightApp, PositionControlRunsAtFiftyHertz) {
  App a;
  ASSERT_TRUE(a.app.load_mission(kMission).ok());
  const auto rc = rc_with_switch(1000);
  // The plane drifts east of the track, so every position update moves the roll setpoint; the
  // setpoint may change only on ticks the schedule gives to position control (every 5th).
  float last_roll_sp = NAN;
  int changes = 0;
  for (std::uint64_t k = 0; k < 250; ++k) {
    fc::VehicleState s = cruising(k * fc::kBaseTickUs);
    s.pos_ned = {0.06F * static_cast<float>(k), 20.0F + 0.05F * static_cast<float>(k), -50.0F};
    a.app.tick(k * fc::kBaseTickUs, s, rc);
    const float roll_sp = a.app.status().attitude_sp.roll_sp_rad;
    if (roll_sp != last_roll_sp) {
      EXPECT_TRUE(fc::due(fc::Stage::PositionControl, k) || k == 0) << "tick " << k;
      ++changes;
    }
    last_roll_sp = roll_sp;
  }
  EXPECT_GE(changes, 40);  // 50 updates in 1 s; a few may repeat a slew-limited value
  EXPECT_EQ(a.app.status().tick, 250U);
}

TEST(FlightApp, FailureSwitchInjectsAndReleasesInTheSameTick) {
  App a;
  ASSERT_TRUE(a.app.load_mission(kMission).ok());
  const auto off = rc_with_switch(1000);
  const auto on = rc_with_switch(2000);
  std::uint64_t t = 0;
  for (int k = 0; k < 250; ++k, t += fc::kBaseTickUs) a.app.tick(t, cruising(t), off);
  EXPECT_EQ(a.app.status().failure_mask, 0);
  EXPECT_FALSE(a.app.status().failure_switch);

  // 20 s with the switch on: the chain steps once a second; with p_loop = 0.3 it leaves ground
  // at least once unless it stays 20 times (0.3^20), and the seed makes the run fixed anyway.
  bool saw_failure = false;
  for (int k = 0; k < 20 * 250; ++k, t += fc::kBaseTickUs) {
    a.app.tick(t, cruising(t), on);
    const auto& s = a.app.status();
    if (s.failure_mask != 0) {
      saw_failure = true;
      EXPECT_TRUE(s.failure_switch);
    }
  }
  EXPECT_TRUE(saw_failure);

  // Switch off: pass-through on this very tick.
  a.app.tick(t, cruising(t), off);
  const auto& s = a.app.status();
  EXPECT_EQ(s.failure_mask, 0);
  for (std::size_t i = 0; i < fc::kActuatorCount; ++i) {
    EXPECT_EQ(s.output.value[i], s.commanded.value[i]);
  }
}

TEST(FlightApp, DefaultConfigurationIsTakenWhole) {
  App a;
  EXPECT_TRUE(a.app.config_check().ok());
  EXPECT_EQ(a.app.status().config_fault, fw::ConfigFault::None);
}

TEST(FlightApp, RefusedFailureTableIsReportedAndInjectsNothing) {
  App a;
  fw::AppConfig bad = a.cfg.config;
  bad.failure.max_order = 0;  // no table from rules of order 0
  fw::FlightApp app{bad};
  EXPECT_FALSE(app.config_check().ok());
  EXPECT_EQ(app.config_check().failure.error, fc::FailureTableError::BadOrder);
  EXPECT_TRUE(app.config_check().failure_fallback.ok());
  EXPECT_FALSE(app.config().failure.enabled);
  ASSERT_TRUE(app.load_mission(kMission).ok());
  const auto on = rc_with_switch(2000);
  std::uint64_t t = 0;
  for (int k = 0; k < 20 * 250; ++k, t += fc::kBaseTickUs) {
    app.tick(t, cruising(t), on);
    ASSERT_EQ(app.status().config_fault, fw::ConfigFault::FailureTable) << "on every tick";
    ASSERT_EQ(app.status().failure_mask, 0) << "the refused chain is off, not the default one";
  }
}

TEST(FlightApp, UserFailureTableIsFlownAndOnlyItsStatesAreVisited) {
  // Ground <-> AIL_L (bit 0) only: the rules' table would also visit the other singles.
  const std::array<std::uint8_t, 2> masks{0x00, 0x01};
  fc::FailureWeights w{};
  w[0][0] = w[0][1] = w[1][0] = w[1][1] = 1ULL << 31;
  fc::FailureTable table;
  ASSERT_TRUE(table.build(masks, w).ok());
  App a;
  fw::AppConfig cfg = a.cfg.config;
  cfg.failure_table = &table;
  fw::FlightApp app{cfg};
  ASSERT_TRUE(app.config_check().ok());
  EXPECT_EQ(app.failure().table().size(), 2U);
  ASSERT_TRUE(app.load_mission(kMission).ok());
  const auto on = rc_with_switch(2000);
  bool failed = false;
  std::uint64_t t = 0;
  for (int k = 0; k < 30 * 250; ++k, t += fc::kBaseTickUs) {
    app.tick(t, cruising(t), on);
    const std::uint8_t m = app.status().failure_mask;
    ASSERT_TRUE(m == 0x00 || m == 0x01) << "mask " << int{m} << " is not a state of the table";
    failed = failed || m == 0x01;
  }
  EXPECT_TRUE(failed) << "the table's failure state was never visited";
}

TEST(FlightApp, UserFailureTableReplacesTheRules) {
  const std::array<std::uint8_t, 2> masks{0x00, 0x01};
  fc::FailureWeights w{};
  w[0][0] = w[0][1] = w[1][0] = w[1][1] = 1ULL << 31;
  fc::FailureTable table;
  ASSERT_TRUE(table.build(masks, w).ok());
  App a;
  fw::AppConfig cfg = a.cfg.config;
  cfg.failure.max_order = 0;  // a rule error that the rules' table would refuse (BadOrder)
  cfg.failure_table = &table;
  fw::FlightApp app{cfg};
  EXPECT_TRUE(app.config_check().ok()) << "the user table is flown, the rules are not built";
  EXPECT_EQ(app.status().config_fault, fw::ConfigFault::None);
}

TEST(FlightApp, RefusedRcacConfigurationIsReportedAndRcacStaysOff) {
  App a;
  fw::AppConfig bad = a.cfg.config;
  bad.rcac.enabled = true;
  bad.rcac.channel[static_cast<std::size_t>(fc::RcacAxis::RollRate)].rcac.p0 = -1.0F;
  fw::FlightApp app{bad};
  EXPECT_EQ(app.config_check().rcac, fc::RcacConfigError::P0);
  EXPECT_EQ(app.config_check().rcac_axis, fc::RcacAxis::RollRate);
  EXPECT_FALSE(app.config().rcac.enabled);
  ASSERT_TRUE(app.load_mission(kMission).ok());
  std::uint64_t t = 0;
  for (int k = 0; k < 250; ++k, t += fc::kBaseTickUs) {
    app.tick(t, cruising(t), rc_with_switch(1000));
    ASSERT_EQ(app.status().config_fault, fw::ConfigFault::Rcac);
    ASSERT_FALSE(app.status().rcac_active);
  }
}

TEST(FlightApp, RcacOffLeavesThePidPathUnchanged) {
  App a;  // FW_RCAC_EN defaults to 0
  ASSERT_FALSE(a.cfg.config.rcac.enabled);
  ASSERT_TRUE(a.app.load_mission(kMission).ok());
  const auto rc = rc_with_switch(1000);
  fc::VehicleState s = cruising(0);
  s.rates_b = {0.1F, -0.05F, 0.02F};
  a.app.tick(0, s, rc);
  const auto& st = a.app.status();
  EXPECT_FALSE(st.rcac_active);
  // Without trims or RCAC, the mixer input equals the PID output on every axis.
  EXPECT_FLOAT_EQ(st.demand.roll, st.pid.roll);
  EXPECT_FLOAT_EQ(st.demand.pitch, st.pid.pitch);
  EXPECT_FLOAT_EQ(st.demand.yaw, st.pid.yaw);
}

}  // namespace

namespace {

std::uint32_t g_fake_cost = 0;
/// A cost counter that advances by 10 on every read: each measured scope costs exactly 10 per
/// pair of reads, so the counters' arithmetic can be checked by hand.
std::uint32_t fake_reader() {
  return g_fake_cost += 10;
}

TEST(FlightApp, PerfCountersCountEveryTaskPerTick) {
  App a;
  ASSERT_TRUE(a.app.load_mission(kMission).ok());
  EXPECT_EQ(a.app.perf(fw::Task::Tick).count(), 0U);
  a.app.set_cost_reader(&fake_reader);
  const auto rc = rc_with_switch(1000);
  for (std::uint64_t k = 0; k < 10; ++k) a.app.tick(k * 4000, cruising(k * 4000), rc);
  EXPECT_EQ(a.app.perf(fw::Task::Tick).count(), 10U);
  EXPECT_EQ(a.app.perf(fw::Task::Attitude).count(), 10U);
  EXPECT_EQ(a.app.perf(fw::Task::Rcac).count(), 10U);
  EXPECT_EQ(a.app.perf(fw::Task::Mixer).count(), 10U);
  EXPECT_EQ(a.app.perf(fw::Task::FailureChain).count(), 10U);
  EXPECT_EQ(a.app.perf(fw::Task::Injector).count(), 10U);
  EXPECT_EQ(a.app.perf(fw::Task::Position).count(), 2U);  // ticks 0 and 5
  // RCAC: two timed stages of one read pair each = 2 x 10; attitude: two stages = 2 x 10.
  EXPECT_EQ(a.app.perf(fw::Task::Rcac).max(), 20U);
  EXPECT_EQ(a.app.perf(fw::Task::Attitude).min(), 20U);
  EXPECT_EQ(a.app.perf(fw::Task::Mixer).mean(), 10U);
  // The whole tick contains every other scope's reads: strictly more than their sum.
  EXPECT_GT(a.app.perf(fw::Task::Tick).min(), 20U + 20U + 10U + 10U);
}

TEST(FlightApp, PositionControlIsSpreadOverThreeTicksAndCountedPerUpdate) {
  App a;
  ASSERT_TRUE(a.app.load_mission(kMission).ok());
  a.app.set_cost_reader(&fake_reader);
  const auto rc = rc_with_switch(1000);
  for (std::uint64_t k = 0; k < 10; ++k) a.app.tick(k * 4000, cruising(k * 4000), rc);
  // All three parts at once on the first tick (the application starts with a whole setpoint);
  // then the navigator on tick 4, L1 and TECS's demand on tick 5, TECS on tick 6; the navigator
  // again on tick 9, opening the next update.
  const fw::PerfCounter& navigator = a.app.position_part(fw::PositionPart::Navigator);
  const fw::PerfCounter& lateral = a.app.position_part(fw::PositionPart::Lateral);
  const fw::PerfCounter& longitudinal = a.app.position_part(fw::PositionPart::Longitudinal);
  EXPECT_EQ(navigator.count(), 3U);
  EXPECT_EQ(lateral.count(), 2U);
  EXPECT_EQ(longitudinal.count(), 2U);
  // One read pair per part (10 each): Task::Position is the three together, once per update
  // (the one tick 9 opened is not complete).
  EXPECT_EQ(navigator.max(), 10U);
  EXPECT_EQ(lateral.max(), 10U);
  EXPECT_EQ(longitudinal.max(), 10U);
  EXPECT_EQ(a.app.perf(fw::Task::Position).count(), 2U);
  EXPECT_EQ(a.app.perf(fw::Task::Position).min(), 30U);
  EXPECT_EQ(a.app.perf(fw::Task::Position).max(), 30U);
}

}  // namespace

namespace {

TEST(FlightApp, TickAllocatesNothingWithRcacAndFailuresOn) {
  fc::ParamStore params{fw::kParamTable};
  ASSERT_EQ(params.set("FW_RCAC_EN", 1.0F), fc::ParamError::None);
  const fw::AppConfigResult cfg = fw::load_app_config(params);
  ASSERT_TRUE(cfg.ok()) << cfg.param << ": " << cfg.reason;
  fw::FlightApp app{cfg.config};
  ASSERT_TRUE(app.load_mission(kMission).ok());
  const auto on = rc_with_switch(2000);
  const fc::testing::NoAllocationScope scope;
  for (std::uint64_t k = 0; k < 10 * 250; ++k) {
    fc::VehicleState s = cruising(k * fc::kBaseTickUs);
    s.rates_b = {0.01F * static_cast<float>(k % 7), -0.02F, 0.005F};
    app.tick(k * fc::kBaseTickUs, s, on);
  }
  EXPECT_EQ(scope.allocations(), 0U);
  EXPECT_TRUE(app.status().rcac_active);
}

}  // namespace

namespace {

TEST(FlightApp, StabilizedFliesTheSticks) {
  App a;
  ASSERT_TRUE(a.app.load_mission(kMission).ok());
  a.app.set_mode(fc::FlightMode::Stabilized);
  hal::RcFrame rc = rc_with_switch(1000);
  rc.pulse_us[0] = 2000;  // roll stick full right
  rc.pulse_us[1] = 1250;  // pitch stick half back: nose up
  rc.pulse_us[2] = 1500;  // throttle half
  a.app.tick(0, cruising(0), rc);
  const auto& sp = a.app.status().attitude_sp;
  EXPECT_EQ(a.app.status().nav_state, fc::NavState::Stabilized);
  EXPECT_NEAR(sp.roll_sp_rad, 0.78539816F, 1e-6F);   // FW_MAN_R_MAX 45 deg
  EXPECT_NEAR(sp.pitch_sp_rad, 0.39269908F, 1e-6F);  // half of FW_MAN_P_MAX 45 deg
  EXPECT_FLOAT_EQ(sp.throttle_sp, 0.5F);
  EXPECT_FALSE(a.app.status().failsafe_event.has_value());  // selecting a mode is not a failsafe
}

TEST(FlightApp, DataLinkLossWithNavDllActReturnIsLoggedAndFlown) {
  fc::ParamStore params{fw::kParamTable};
  ASSERT_EQ(params.set("NAV_DLL_ACT", 2.0F), fc::ParamError::None);
  const fw::AppConfigResult cfg = fw::load_app_config(params);
  ASSERT_TRUE(cfg.ok());
  fw::FlightApp app{cfg.config};
  ASSERT_TRUE(app.load_mission(kMission).ok());
  app.on_gcs_heartbeat(0);
  std::uint64_t t = 0;
  std::optional<fc::FailsafeEvent> entry;
  for (; t <= 10'100'000; t += fc::kBaseTickUs) {
    hal::RcFrame rc = rc_with_switch(1000);
    rc.time_us = t;
    app.tick(t, cruising(t), rc);
    if (app.status().failsafe_event && !entry) entry = app.status().failsafe_event;
  }
  ASSERT_TRUE(entry.has_value());
  EXPECT_EQ(entry->time_us, 10'016'000U);  // first decision (50 Hz) more than COM_DL_LOSS_T after
  EXPECT_EQ(entry->to, fc::NavState::Return);
  EXPECT_EQ(entry->causes_after, fc::failsafe_cause::kDataLinkLoss);
  EXPECT_EQ(app.position_status().phase, fc::MissionPhase::RtlClimb);
}

TEST(FlightApp, StateLostLongerThanTheBoundGivesSafeOutputs) {
  App a;
  ASSERT_TRUE(a.app.load_mission(kMission).ok());
  const auto rc = rc_with_switch(1000);
  const fc::ActuatorCommands first = a.app.tick(0, cruising(0), rc);
  bool first_moves = false;
  for (float v : first.value) first_moves = first_moves || v != 0.0F;
  ASSERT_TRUE(first_moves);
  fc::VehicleState bad = cruising(0);
  bad.pos_ned.x() = std::numeric_limits<float>::infinity();
  // Lost after FW_FS_STATE_T (0.5 s), decided on the failsafe's 50 Hz ticks (index 4 mod 5).
  for (std::uint64_t t = 4000; t <= 512'000; t += 4000) {
    bad.time_us = t;
    const fc::ActuatorCommands c = a.app.tick(t, bad, rc);
    EXPECT_EQ(a.app.status().nav_state, fc::NavState::Mission) << t;
    EXPECT_EQ(c.value, first.value) << t;  // held
  }
  const fc::ActuatorCommands c = a.app.tick(516'000, bad, rc);
  EXPECT_EQ(a.app.status().nav_state, fc::NavState::NoState);
  for (float v : c.value) EXPECT_EQ(v, 0.0F);  // throttle off, surfaces centred
  for (std::uint64_t t = 520'000; t <= 536'000; t += 4000) a.app.tick(t, cruising(t), rc);
  EXPECT_EQ(a.app.status().nav_state, fc::NavState::Mission);
}

TEST(FlightApp, AutoRecoveryLoadsAndItsFarPointsAreRejectedAtStart) {
  // 4 (auto-recovery) is flown now (this test refused NAV_RCL_ACT 4 before it was).
  fc::ParamStore params{fw::kParamTable};
  ASSERT_EQ(params.set("NAV_RCL_ACT", 4.0F), fc::ParamError::None);
  EXPECT_TRUE(fw::load_app_config(params).ok());
  // NAV_DLL_ACT 4 flies to PX4's default comms hold, 16,000 km from the simulators' home.
  ASSERT_EQ(params.set("NAV_DLL_ACT", 4.0F), fc::ParamError::None);
  const fw::AppConfigResult cfg = fw::load_app_config(params);
  EXPECT_FALSE(cfg.ok());
  EXPECT_EQ(cfg.param, "NAV_DLL_CH_LAT");
  EXPECT_NE(cfg.reason.find("more than 50 km from home"), std::string_view::npos) << cfg.reason;
}

}  // namespace

namespace {

fw::FlightApp make_app(fc::ParamStore& params, fw::AppConfigResult& cfg) {
  cfg = fw::load_app_config(params);
  return fw::FlightApp{cfg.config};
}

TEST(FlightApp, StabilizedReadsNoChannelBeyondTheFramesCount) {
  App a;
  ASSERT_TRUE(a.app.load_mission(kMission).ok());
  a.app.set_mode(fc::FlightMode::Stabilized);
  hal::RcFrame rc = rc_with_switch(1000);
  rc.channel_count = 1;   // roll only
  rc.pulse_us[0] = 2000;  // full right
  rc.pulse_us[1] = 1000;  // not in the frame: must read as centred
  rc.pulse_us[2] = 2000;  // not in the frame: must read as throttle off
  a.app.tick(0, cruising(0), rc);
  const auto& sp = a.app.status().attitude_sp;
  EXPECT_NEAR(sp.roll_sp_rad, 0.78539816F, 1e-6F);
  EXPECT_FLOAT_EQ(sp.pitch_sp_rad, 0.0F);  // FW_PSP_OFF 0
  EXPECT_FLOAT_EQ(sp.throttle_sp, 0.0F);
}

TEST(FlightApp, LockdownHoldsTheRateIntegratorsAtZero) {
  // Data-link loss with NAV_DLL_ACT 6 (lockdown): outputs safe. With a constant roll-rate error
  // the rate PID must not drift while nothing moves the surfaces (it would wind up otherwise).
  fc::ParamStore params{fw::kParamTable};
  ASSERT_EQ(params.set("NAV_DLL_ACT", 6.0F), fc::ParamError::None);
  fw::AppConfigResult cfg;
  fw::FlightApp app = make_app(params, cfg);
  ASSERT_TRUE(cfg.ok());
  ASSERT_TRUE(app.load_mission(kMission).ok());
  app.on_gcs_heartbeat(0);
  std::optional<float> first_roll;
  int lockdown_ticks = 0;
  for (std::uint64_t t = 0; t <= 12'000'000; t += fc::kBaseTickUs) {
    hal::RcFrame rc = rc_with_switch(1000);
    rc.time_us = t;
    fc::VehicleState s = cruising(t);
    // From the lockdown on (not before: the integrator would already be at its limit), rolling
    // right at 0.3 rad/s: a steady rate error.
    if (app.status().nav_state == fc::NavState::Lockdown) s.rates_b = {0.3F, 0.0F, 0.0F};
    const fc::ActuatorCommands c = app.tick(t, s, rc);
    if (app.status().nav_state != fc::NavState::Lockdown) continue;
    for (float v : c.value) EXPECT_EQ(v, 0.0F) << t;
    if (++lockdown_ticks < 10) continue;  // past the position controller's first step
    if (!first_roll) first_roll = app.status().pid.roll;
    EXPECT_FLOAT_EQ(app.status().pid.roll, *first_roll) << "integrating at t=" << t;
  }
  EXPECT_GT(lockdown_ticks, 400);  // about 2 s
}

TEST(FlightApp, MissionAfterAFailsafeReturnFliesTheMissionAgain) {
  fc::ParamStore params{fw::kParamTable};
  ASSERT_EQ(params.set("NAV_DLL_ACT", 2.0F), fc::ParamError::None);
  fw::AppConfigResult cfg;
  fw::FlightApp app = make_app(params, cfg);
  ASSERT_TRUE(cfg.ok());
  ASSERT_TRUE(app.load_mission(kMission).ok());
  app.on_gcs_heartbeat(0);
  std::uint64_t t = 0;
  const auto fly_until = [&](std::uint64_t end_us) {
    for (; t <= end_us; t += fc::kBaseTickUs) {
      hal::RcFrame rc = rc_with_switch(1000);
      rc.time_us = t;
      app.tick(t, cruising(t), rc);
    }
  };
  fly_until(10'100'000);
  ASSERT_EQ(app.status().nav_state, fc::NavState::Return);
  ASSERT_EQ(app.mode(), fc::FlightMode::Return);  // PX4 switches the mode to RTL
  app.on_gcs_heartbeat(t);                        // the link is back
  app.set_mode(fc::FlightMode::Mission);          // the ground station selects Mission again
  fly_until(t + 100'000);
  EXPECT_EQ(app.status().nav_state, fc::NavState::Mission);
  EXPECT_EQ(app.position_status().phase, fc::MissionPhase::Items);  // not the return
}

}  // namespace

namespace {

TEST(FlightApp, LandModeFliesTheLandStraightAheadAndIgnoresLinkLoss) {
  // MAV_CMD_DO_SET_MODE AUTO/LAND: PX4's AUTO_LAND, the landing the Land failsafe flies; its
  // set_nav_state has no link-loss case for it, so a data-link loss (NAV_DLL_ACT 2) keeps it.
  fc::ParamStore params{fw::kParamTable};
  ASSERT_EQ(params.set("NAV_DLL_ACT", 2.0F), fc::ParamError::None);
  fw::AppConfigResult cfg;
  fw::FlightApp app = make_app(params, cfg);
  ASSERT_TRUE(cfg.ok());
  ASSERT_TRUE(app.load_mission(kMission).ok());
  app.on_gcs_heartbeat(0);
  std::uint64_t t = 0;
  const auto fly_until = [&](std::uint64_t end_us) {
    for (; t <= end_us; t += fc::kBaseTickUs) {
      hal::RcFrame rc = rc_with_switch(1000);
      rc.time_us = t;
      app.tick(t, cruising(t), rc);
    }
  };
  fly_until(1'000'000);
  ASSERT_EQ(app.status().nav_state, fc::NavState::Mission);
  app.set_mode(fc::FlightMode::Land);
  fly_until(t + 100'000);
  EXPECT_EQ(app.status().nav_state, fc::NavState::Land);
  EXPECT_EQ(app.position_status().phase, fc::MissionPhase::Land);
  EXPECT_FALSE(app.status().failsafe_event.has_value());  // a mode, not a failsafe
  fly_until(12'000'000);  // past COM_DL_LOSS_T without a GCS heartbeat
  EXPECT_TRUE(app.failsafe().data_link_lost());
  EXPECT_EQ(app.status().nav_state, fc::NavState::Land);
  EXPECT_EQ(app.mode(), fc::FlightMode::Land);
}

}  // namespace

namespace {

/// At rest on the ground, level, heading north, in a field with the simulator's earth field: IMU
/// every tick, magnetometer and barometer at 50 Hz, GPS at 5 Hz, no airspeed.
fw::SensorInput at_rest(std::uint64_t k) {
  fw::SensorInput in;
  const std::uint64_t t = k * fc::kBaseTickUs;
  in.imu.time_us = t;
  in.imu.dt_s = static_cast<float>(fc::kBaseTickUs) * 1e-6F;
  in.imu.accel_m_s2 = {0.0F, 0.0F, -9.81F};
  in.mag_fresh = in.baro_fresh = k % 5 == 0;
  in.mag = {t, {0.21F, 0.0F, 0.43F}};
  in.baro = {t, 10.0F};
  in.gps_fresh = k % 50 == 0;
  in.gps = {t, Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero()};
  in.landed = true;
  return in;
}

/// One sensor tick on a new drivers' buffer (the tick attacks it in place).
fc::ActuatorCommands sensor_tick(fw::FlightApp& app, std::uint64_t now_us, fw::SensorInput in,
                                 const hal::RcFrame& rc) {
  return app.tick(now_us, in, rc);
}

TEST(FlightApp, SensorTickIsDisarmedUntilTheEstimatorCheckPassesThenFliesTheEstimate) {
  App a;
  ASSERT_TRUE(a.app.load_mission(kMission).ok());
  a.app.set_cost_reader(&fake_reader);
  const auto rc = rc_with_switch(1000);
  // A throttle that the disarmed application must not command: the stick.
  a.app.set_mode(fc::FlightMode::Stabilized);
  hal::RcFrame sticks = rc;
  sticks.pulse_us[fc::kThrottleChannel - 1U] = 1800;
  sensor_tick(a.app, 0, at_rest(0), sticks);
  EXPECT_EQ(a.app.status().estimator_check, fw::EstimatorCheck::NotAligned);
  EXPECT_FALSE(a.app.status().estimator_armed);
  EXPECT_EQ(a.app.status().output[fc::Actuator::Thr], 0.0F);
  std::uint64_t k = 1;
  for (; k < 2 * 250 && !a.app.status().estimator_armed; ++k)
    sensor_tick(a.app, k * 4000, at_rest(k), sticks);
  ASSERT_TRUE(a.app.status().estimator_armed) << "not armed after 2 s at rest";
  EXPECT_EQ(a.app.status().estimator_check, fw::EstimatorCheck::Passed);
  EXPECT_TRUE(a.app.estimator().output().valid);
  // Aligned after the estimator's ground average (and its first magnetometer/baro samples).
  const std::uint64_t align_ticks = a.app.config().estimator.align_time_us / fc::kBaseTickUs;
  EXPECT_GE(k, align_ticks);
  EXPECT_LT(k, align_ticks + 15U);
  for (std::uint64_t i = 0; i < 10; ++i, ++k) sensor_tick(a.app, k * 4000, at_rest(k), sticks);
  EXPECT_GT(a.app.status().output[fc::Actuator::Thr], 0.5F);  // armed: the stick flies
  EXPECT_EQ(a.app.perf(fw::Task::Estimator).count(), k);
  EXPECT_EQ(a.app.perf(fw::Task::Tick).count(), k);
  EXPECT_EQ(a.app.status().estimator_filter_faults, 0U);
}

TEST(FlightApp, RefusedEstimatorConfigurationIsReportedAndNeverArms) {
  fc::ParamStore params{fw::kParamTable};
  fw::AppConfigResult cfg = fw::load_app_config(params);
  cfg.config.estimator.gps_delay_us = fc::kEkfMaxDelayUs + 1;
  fw::FlightApp app{cfg.config};
  EXPECT_EQ(app.config_check().estimator, fc::EkfConfigError::DelayTooLong);
  EXPECT_FALSE(app.config_check().ok());
  EXPECT_EQ(app.status().config_fault, fw::ConfigFault::Estimator);
  const auto rc = rc_with_switch(1000);
  for (std::uint64_t k = 0; k < 250; ++k) sensor_tick(app, k * 4000, at_rest(k), rc);
  EXPECT_EQ(app.status().estimator_check, fw::EstimatorCheck::NotAligned);
  EXPECT_FALSE(app.status().estimator_armed);
}

TEST(FlightApp, AFrozenPrimaryImuFailsOverToTheSecondAndTheBiasesResetOnce) {
  App a;
  ASSERT_TRUE(a.app.load_mission(kMission).ok());
  a.app.set_cost_reader(&fake_reader);
  const auto rc = rc_with_switch(1000);
  // IMU 0 at rest is the same sample every tick (stale on its 34th repeat); IMU 1 dithers.
  const auto two_imus = [](std::uint64_t k) {
    fw::SensorInput in = at_rest(k);
    in.imu1 = in.imu;
    const float d = k % 2 == 0 ? 1e-4F : -1e-4F;
    in.imu1.gyro_rad_s += Eigen::Vector3f::Constant(d);
    in.imu1.accel_m_s2 += Eigen::Vector3f::Constant(d);
    return in;
  };
  std::uint64_t k = 0;
  for (; k < 100; ++k) sensor_tick(a.app, k * 4000, two_imus(k), rc);
  const fw::ImuVote imu = a.app.imu_vote();
  EXPECT_EQ(imu.gyro, 1U);
  EXPECT_EQ(imu.accel, 1U);
  EXPECT_EQ(imu.failovers, 2U);  // the gyro and the accelerometer, on one tick
  // Tick 0 has time 0 (no sample); the first sample (tick 1) and 34 repeats: tick 35.
  EXPECT_EQ(imu.failover_us, 35U * 4000U);
  EXPECT_FALSE(imu.all_failed);
  EXPECT_EQ(a.app.imu_selection().gyro().faults(0), fc::voter_fault::kStale);
  EXPECT_EQ(imu.bias_resets, 0U) << "refused within the filter's first 10 s";
  for (; k < 3000; ++k) sensor_tick(a.app, k * 4000, two_imus(k), rc);
  EXPECT_EQ(a.app.imu_vote().bias_resets, 1U) << "taken once the filter had run 10 s";
  EXPECT_TRUE(a.app.status().estimator_armed) << "aligned on IMU 1";
  EXPECT_EQ(a.app.perf(fw::Task::ImuVote).count(), k);
}

TEST(FlightApp, OneImuFrozenHasNothingToFailOverTo) {
  App a;
  const auto rc = rc_with_switch(1000);
  for (std::uint64_t k = 0; k < 100; ++k) sensor_tick(a.app, k * 4000, at_rest(k), rc);
  EXPECT_EQ(a.app.imu_vote().gyro, 0U);
  EXPECT_EQ(a.app.imu_vote().failovers, 0U);
  EXPECT_TRUE(a.app.imu_vote().all_failed);
}

TEST(FlightApp, SensorTickAllocatesNothing) {
  App a;
  ASSERT_TRUE(a.app.load_mission(kMission).ok());
  const auto rc = rc_with_switch(1000);
  const fc::testing::NoAllocationScope scope;
  for (std::uint64_t k = 0; k < 2 * 250; ++k)
    sensor_tick(a.app, k * fc::kBaseTickUs, at_rest(k), rc);
  EXPECT_EQ(scope.allocations(), 0U);
  EXPECT_TRUE(a.app.status().estimator_armed);
}

}  // namespace

namespace {

/// Flies north at 15 m/s from home for `seconds` through a fence square (north -100..300 m,
/// east -100..100 m) with GF_ACTION = `action`; returns the app's last status.
fw::FlightStatus fly_through_fence(float action, float seconds, float max_hor_dist_m = 0.0F,
                                   bool with_fence = true) {
  fc::ParamStore params{fw::kParamTable};
  EXPECT_EQ(params.set("GF_ACTION", action), fc::ParamError::None);
  EXPECT_EQ(params.set("GF_MAX_HOR_DIST", max_hor_dist_m), fc::ParamError::None);
  const fw::AppConfigResult cfg = fw::load_app_config(params);
  EXPECT_TRUE(cfg.ok()) << cfg.reason;
  fw::FlightApp app{cfg.config};
  EXPECT_TRUE(app.load_mission(kMission).ok());
  fc::Geofence fence;
  const std::array<fc::FenceVertex, 4> square{{{-100, -100}, {300, -100}, {300, 100}, {-100, 100}}};
  EXPECT_EQ(fence.add_polygon(true, square), fc::FenceError::None);
  if (with_fence) app.load_geofence(fence);
  const auto end = static_cast<std::uint64_t>(seconds * 1e6F);
  for (std::uint64_t t = 0; t <= end; t += fc::kBaseTickUs) {
    fc::VehicleState s = cruising(t);
    s.pos_ned.x() = 15.0F * static_cast<float>(t) * 1e-6F;
    hal::RcFrame rc = rc_with_switch(1000);
    rc.time_us = t;  // a live receiver: no RC-loss failsafe
    app.tick(t, s, rc);
  }
  return app.status();
}

TEST(FlightAppGeofence, WarnCountsTheBreachAndKeepsFlyingTheMission) {
  const fw::FlightStatus inside = fly_through_fence(1.0F, 19.0F);  // 285 m north
  EXPECT_FALSE(inside.geofence_violated);
  EXPECT_EQ(inside.geofence_breaches, 0U);
  const fw::FlightStatus out = fly_through_fence(1.0F, 22.0F);  // 330 m
  EXPECT_TRUE(out.geofence_violated);
  EXPECT_EQ(out.geofence_breaches, 1U);
  // 300 m is passed at 20.0 s; the check runs every 200 ms on the position ticks.
  EXPECT_GE(out.geofence_breach_us, 20'000'000U);
  EXPECT_LE(out.geofence_breach_us, 20'200'000U);
  EXPECT_EQ(out.nav_state, fc::NavState::Mission);
}

TEST(FlightAppGeofence, HoldAndReturnActionsSwitchTheMode) {
  EXPECT_EQ(fly_through_fence(2.0F, 22.0F).nav_state, fc::NavState::Hold);
  EXPECT_EQ(fly_through_fence(3.0F, 22.0F).nav_state, fc::NavState::Return);
  EXPECT_EQ(fly_through_fence(2.0F, 19.0F).nav_state, fc::NavState::Mission);
}

TEST(FlightAppGeofence, ActionNoneChecksNothingAndTheDistanceLimitAppliesWithoutAFence) {
  const fw::FlightStatus none = fly_through_fence(0.0F, 22.0F);
  EXPECT_FALSE(none.geofence_violated);
  EXPECT_EQ(none.geofence_breaches, 0U);
  // No fence areas, GF_MAX_HOR_DIST 200 m: breached past 200 m.
  const fw::FlightStatus far = fly_through_fence(1.0F, 15.0F, 200.0F, /*with_fence=*/false);
  EXPECT_TRUE(far.geofence_violated);
  EXPECT_EQ(far.geofence_breaches, 1U);
}

TEST(FlightAppGeofence, TerminateIsRefusedAtParameterLoad) {
  fc::ParamStore params{fw::kParamTable};
  ASSERT_EQ(params.set("GF_ACTION", 4.0F), fc::ParamError::None);
  const fw::AppConfigResult cfg = fw::load_app_config(params);
  EXPECT_FALSE(cfg.ok());
  EXPECT_EQ(cfg.param, "GF_ACTION");
  EXPECT_NE(cfg.reason.find("CBRK_FLIGHTTERM"), std::string_view::npos);
}

TEST(FlightApp, JointChainAttacksTheSensorSamplesBeforeTheEstimator) {
  fc::ParamStore params{fw::kParamTable};
  ASSERT_EQ(params.set("FW_AF_SNS_EN", 1.0F), fc::ParamError::None);
  fw::AppConfigResult cfg;
  fw::FlightApp app = make_app(params, cfg);
  ASSERT_TRUE(cfg.ok()) << cfg.param << ": " << cfg.reason;
  ASSERT_TRUE(app.config_check().ok());
  ASSERT_TRUE(app.failure().joint());
  // A forced failure: GPS lost 2 s after switch-on (loss of fix, the default GPS effect).
  const auto gps = app.failure().joint_table().find(fc::bit_of_sensor(fc::Sensor::Gps));
  ASSERT_TRUE(gps.has_value());
  const std::array<fc::FailureTimelineEntry, 1> timeline{{{2'000'000, *gps}}};
  ASSERT_EQ(app.set_failure_replay(timeline), fc::TimelineError::None);
  const auto on = rc_with_switch(2000);
  std::uint64_t k = 0;
  for (; k < 2 * 250 && !app.status().estimator_armed; ++k)
    sensor_tick(app, k * 4000, at_rest(k), on);
  ASSERT_TRUE(app.status().estimator_armed);
  // The switch went on at tick 0: GPS fused at 5 Hz until 2 s (the last samples some delay
  // later), then never again.
  for (; k < 600; ++k) sensor_tick(app, k * 4000, at_rest(k), on);
  const std::uint32_t fused_at_2s = app.estimator().status().gps_pos.fused;
  EXPECT_GT(fused_at_2s, 0U);
  EXPECT_EQ(app.status().failure_components, fc::bit_of_sensor(fc::Sensor::Gps));
  EXPECT_EQ(app.status().failure_mask, 0U);
  for (; k < 2000; ++k) sensor_tick(app, k * 4000, at_rest(k), on);
  EXPECT_EQ(app.estimator().status().gps_pos.fused, fused_at_2s) << "lost samples never arrive";
  // Detected: the last sample at 1.8 s, dead reckoning 1 s later, the position lost 5 s more.
  EXPECT_EQ(app.status().sensor_faults.gps_dead_reckoning_us, 2'800'000U);
  EXPECT_EQ(app.status().sensor_faults.gps_lost_us, 7'800'000U);
  EXPECT_TRUE(app.sensor_monitors().gps_failed());
  EXPECT_EQ(app.status().sensor_faults.airspeed_us, 0U);
  EXPECT_EQ(app.status().sensor_faults.baro_stuck_us, 0U);
  // In place: after the tick the drivers' buffer of a GPS tick holds what the estimator saw.
  fw::SensorInput lost = at_rest(k);
  ASSERT_TRUE(lost.gps_fresh);
  app.tick(k * 4000, lost, on);
  ++k;
  EXPECT_FALSE(lost.gps_fresh) << "the lost sample, in the caller's buffer";
  // Switch off: ground at once, the next GPS samples reach the estimator again.
  const auto off = rc_with_switch(1000);
  for (; k < 2500; ++k) sensor_tick(app, k * 4000, at_rest(k), off);
  EXPECT_FALSE(app.sensor_monitors().gps_failed());
  EXPECT_EQ(app.status().failure_components, 0U);
  EXPECT_GT(app.estimator().status().gps_pos.fused, fused_at_2s);
}

TEST(FlightApp, SensorInjectorIsTimedApartFromTheEstimator) {
  fc::ParamStore params{fw::kParamTable};
  ASSERT_EQ(params.set("FW_AF_SNS_EN", 1.0F), fc::ParamError::None);
  fw::AppConfigResult cfg;
  fw::FlightApp app = make_app(params, cfg);
  ASSERT_TRUE(app.failure().joint());
  const auto gps = app.failure().joint_table().find(fc::bit_of_sensor(fc::Sensor::Gps));
  ASSERT_TRUE(gps.has_value());
  const std::array<fc::FailureTimelineEntry, 1> timeline{{{400'000, *gps}}};
  ASSERT_EQ(app.set_failure_replay(timeline), fc::TimelineError::None);
  app.set_cost_reader(&fake_reader);
  const auto on = rc_with_switch(2000);
  for (std::uint64_t k = 0; k < 200; ++k) sensor_tick(app, k * 4000, at_rest(k), on);
  EXPECT_EQ(app.status().failure_components, fc::bit_of_sensor(fc::Sensor::Gps));
  // Every sensor tick has its own sensor-injector reading (two reads: 10).
  EXPECT_EQ(app.perf(fw::Task::SensorInjector).count(), 200U);
  EXPECT_EQ(app.perf(fw::Task::SensorInjector).max(), 10U);
  EXPECT_EQ(app.perf(fw::Task::Estimator).count(), 200U);
  EXPECT_EQ(app.perf(fw::Task::Estimator).max(), 10U) << "the injection is not in the estimator";
  // With the actuator-only chain the point still runs (and passes the samples), still apart.
  fc::ParamStore plain{fw::kParamTable};
  fw::FlightApp actuators_only = make_app(plain, cfg);
  actuators_only.set_cost_reader(&fake_reader);
  for (std::uint64_t k = 0; k < 10; ++k) sensor_tick(actuators_only, k * 4000, at_rest(k), on);
  EXPECT_EQ(actuators_only.perf(fw::Task::SensorInjector).count(), 10U);
  EXPECT_EQ(actuators_only.perf(fw::Task::Estimator).count(), 10U);
}

}  // namespace
