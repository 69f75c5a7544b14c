// SPDX-License-Identifier: MIT
// The position controller on a kinematic point mass flown through a whole mission: catapult
// launch, climbout, waypoints with PX4's acceptance rules, RTL and the final loiter.
// Plant (stepped here): roll and pitch follow their setpoints with 0.3 s lags; heading rate
// g tan(roll) / V; flight-path angle = pitch; total energy rate (thr - cruise) * 5 g / (1 - cruise)
// above cruise and * 2 g / cruise below (TECS's own model with the v1.10 limits); no wind.
#include "shared/control/position_controller.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <span>
#include <vector>

#include "shared/core/sin_cos.hpp"

namespace {

constexpr float kG = 9.80665F;
constexpr float kDeg = std::numbers::pi_v<float> / 180.0F;
constexpr float kDt = 0.02F;  // 50 Hz

using fc::MissionCommand;
using fc::MissionItem;
using fc::MissionPhase;

MissionItem item(MissionCommand c, float n, float e, float alt) {
  MissionItem it;
  it.command = c;
  it.north_m = n;
  it.east_m = e;
  it.alt_m = alt;
  return it;
}

struct PointMass {
  Eigen::Vector3f pos = Eigen::Vector3f::Zero();  // NED, m
  float v = 0.0F;                                 // airspeed = ground speed, m/s
  float psi = 0.0F;                               // heading, rad
  float phi = 0.0F;                               // roll, rad
  float theta = 0.0F;                             // pitch = flight-path angle, rad
  float vdot = 0.0F;
  bool on_rail = true;

  fc::VehicleState state(std::uint64_t t_us) const {
    fc::VehicleState s;
    s.time_us = t_us;
    s.q_nb = Eigen::AngleAxisf(psi, Eigen::Vector3f::UnitZ()) *
             Eigen::AngleAxisf(theta, Eigen::Vector3f::UnitY()) *
             Eigen::AngleAxisf(phi, Eigen::Vector3f::UnitX());
    s.pos_ned = pos;
    s.vel_ned = Eigen::Vector3f(v * std::cos(theta) * std::cos(psi),
                                v * std::cos(theta) * std::sin(psi), -v * std::sin(theta));
    s.accel_b = Eigen::Vector3f(vdot + kG * std::sin(theta), 0.0F, -kG);
    s.airspeed_ias = v;
    s.airspeed_tas = v;
    s.airspeed_valid = v > 3.0F;
    s.landed = on_rail;
    return s;
  }

  void step(const fc::PositionControlOutput& o, float launch_accel) {
    if (on_rail) {
      // On the catapult: accelerated along the heading, attitude held.
      vdot = launch_accel;
      v += vdot * kDt;
      pos.x() += v * std::cos(psi) * kDt;
      pos.y() += v * std::sin(psi) * kDt;
      if (launch_accel == 0.0F && v > 0.0F) on_rail = false;
      return;
    }
    const float cruise = 0.6F;
    const float thr = o.throttle_sp;
    const float edot = thr >= cruise ? (thr - cruise) * 5.0F * kG / (1.0F - cruise)
                                     : (thr - cruise) * 2.0F * kG / cruise;
    const float hdot = v * std::sin(theta);
    vdot = (edot - kG * hdot) / v;
    phi += (o.roll_sp_rad - phi) * kDt / 0.3F;
    theta += (o.pitch_sp_rad - theta) * kDt / 0.3F;
    psi += kG * std::tan(phi) / v * kDt;
    pos += Eigen::Vector3f(v * std::cos(theta) * std::cos(psi), v * std::cos(theta) * std::sin(psi),
                           -hdot) *
           kDt;
    v = std::max(v + vdot * kDt, 1.0F);
  }
};

fc::PositionControllerConfig catapult_config() {
  fc::PositionControllerConfig c;
  c.launch.enabled = true;  // LAUN_ALL_ON 1
  return c;
}

TEST(PositionController, WaitsOnTheRailWingsLevelAtIdle) {
  fc::PositionController pc(catapult_config());
  PointMass pm;
  const auto& o = pc.update(pm.state(0), kDt);
  EXPECT_FLOAT_EQ(o.roll_sp_rad, 0.0F);
  EXPECT_FLOAT_EQ(o.pitch_sp_rad, 10.0F * kDeg);  // FW_TKO_PITCH_MIN
  EXPECT_FLOAT_EQ(o.throttle_sp, 0.15F);          // FW_THR_IDLE
  EXPECT_TRUE(o.reset_integrals);
  EXPECT_EQ(pc.status().launch, fc::LaunchState::Waiting);
  EXPECT_EQ(pc.status().phase, MissionPhase::Takeoff);
}

TEST(PositionController, NonFiniteInputIsCountedAndHoldsOutput) {
  fc::PositionController pc;
  PointMass pm;
  pm.v = 15.0F;
  pm.on_rail = false;
  pm.pos.z() = -30.0F;
  pc.update(pm.state(0), kDt);
  const fc::PositionControlOutput before = pc.output();
  auto s = pm.state(20000);
  s.pos_ned.x() = std::numeric_limits<float>::quiet_NaN();
  pc.update(s, kDt);
  pc.update(pm.state(40000), 0.0F);
  EXPECT_EQ(pc.status().invalid_input_count, 2U);
  EXPECT_EQ(pc.output().throttle_sp, before.throttle_sp);
  EXPECT_EQ(pc.output().roll_sp_rad, before.roll_sp_rad);
}

TEST(PositionController, HeadWindRaisesTheAirspeedDemand) {
  // v1.10: undershoot = max(FW_GND_SPD_MIN - ground speed along the nose, 0), FW_GND_SPD_MIN 5.
  // Nose north, 2 m/s ground speed (13 m/s head wind at 15 m/s airspeed): undershoot 3, demand
  // FW_AIRSPD_TRIM 15 + 3 = 18.
  const std::array<MissionItem, 1> m{item(MissionCommand::Waypoint, 2000, 0, 30)};
  fc::PositionController pc;  // launch detection off: flying at once
  ASSERT_TRUE(pc.load_mission(m).ok());
  fc::VehicleState s;
  s.pos_ned = Eigen::Vector3f(0, 0, -30);
  s.vel_ned = Eigen::Vector3f(2, 0, 0);
  s.airspeed_ias = s.airspeed_tas = 15.0F;
  s.airspeed_valid = true;
  pc.update(s, kDt);  // inserted take-off over home accepted at 30 m (>= 25 - 10)
  pc.update(s, kDt);  // now on the line
  ASSERT_EQ(pc.status().phase, MissionPhase::Items);
  EXPECT_NEAR(pc.status().groundspeed_undershoot_m_s, 3.0F, 1e-5F);
  EXPECT_NEAR(pc.status().airspeed_sp_m_s, 18.0F, 1e-5F);
  s.vel_ned = Eigen::Vector3f(-1, 0, 0);  // blown backwards: 15 + 6 -> FW_AIRSPD_MAX 20
  pc.update(s, kDt);
  EXPECT_NEAR(pc.status().groundspeed_undershoot_m_s, 6.0F, 1e-5F);
  EXPECT_FLOAT_EQ(pc.status().airspeed_sp_m_s, 20.0F);
  // 5 m/s (the v1.9 rule FW_AIRSPD_MIN cos(path) would still add 5): no undershoot.
  s.vel_ned = Eigen::Vector3f(5, 0, 0);
  pc.update(s, kDt);
  EXPECT_FLOAT_EQ(pc.status().groundspeed_undershoot_m_s, 0.0F);
  EXPECT_FLOAT_EQ(pc.status().airspeed_sp_m_s, 15.0F);
}

// The airspeed demand's stall floor, FW_AIRSPD_MIN / sqrt(cos(roll)) with airspeed: where it cannot
// bind the controller skips it (no cosine); the demand must be the whole rule's, bit for bit, both
// where the floor binds (a high FW_AIRSPD_MIN in a hard bank) and where it does not.
TEST(PositionController, AirspeedFloorInTurnsIsTheWholeRuleBitForBit) {
  const std::array<MissionItem, 1> m{item(MissionCommand::Waypoint, 0, 2000, 30)};
  for (const float airspeed_min : {10.0F, 14.0F}) {
    fc::PositionControllerConfig cfg;
    cfg.airspeed_min_m_s = airspeed_min;
    fc::PositionController pc(cfg);
    ASSERT_TRUE(pc.load_mission(m).ok());
    fc::VehicleState s;
    s.pos_ned = Eigen::Vector3f(0, 0, -30);
    s.airspeed_ias = s.airspeed_tas = 15.0F;
    s.airspeed_valid = true;
    bool floor_bound = false;
    // Flying north, then turning towards the waypoint east: the roll setpoint sweeps up to the
    // limit and back (the aircraft's own bank stays level: only the setpoint matters here).
    for (int k = 0; k < 60; ++k) {
      const float psi = static_cast<float>(k) * 1.5F * kDeg;
      s.vel_ned = Eigen::Vector3f(15.0F * std::cos(psi), 15.0F * std::sin(psi), 0.0F);
      s.q_nb = Eigen::AngleAxisf(psi, Eigen::Vector3f::UnitZ());
      pc.update(s, kDt);
      if (pc.status().phase != MissionPhase::Items) continue;
      const float roll = pc.output().roll_sp_rad;
      const float c = fc::sin_cos(roll).cos;
      const float v_min = std::clamp(airspeed_min / std::sqrt(c), airspeed_min, 20.0F);
      const float want = std::clamp(15.0F + pc.status().groundspeed_undershoot_m_s, v_min, 20.0F);
      EXPECT_EQ(pc.status().airspeed_sp_m_s, want) << "min " << airspeed_min << " step " << k;
      floor_bound = floor_bound || want > 15.0F;
    }
    // With 14 m/s the floor binds in the bank (14 / sqrt(cos 50 deg) = 17.5); with 10 it never
    // does.
    EXPECT_EQ(floor_bound, airspeed_min > 12.0F) << "min " << airspeed_min;
  }
}

TEST(PositionController, L1NavigatesOnAirspeedWhenWindExceedsIt) {
  // PX4: if the ground velocity is under 3 m/s or more than 90 deg off the airspeed-along-heading
  // vector, L1 uses that vector. Nose north at 15 m/s IAS, drifting backwards 2 m/s on a line to
  // a waypoint north: with the ground velocity L1 would see a 180 deg error and bank hard; with
  // (15, 0) it flies straight on (eta = 0, roll 0). The logged L1 distance is L1_ratio * 15.
  const std::array<MissionItem, 1> m{item(MissionCommand::Waypoint, 2000, 0, 30)};
  fc::PositionController pc;
  ASSERT_TRUE(pc.load_mission(m).ok());
  fc::VehicleState s;
  s.pos_ned = Eigen::Vector3f(0, 0, -30);
  s.vel_ned = Eigen::Vector3f(-2, 0, 0);
  s.airspeed_ias = s.airspeed_tas = 15.0F;
  s.airspeed_valid = true;
  pc.update(s, kDt);
  pc.update(s, kDt);
  ASSERT_EQ(pc.status().phase, MissionPhase::Items);
  EXPECT_NEAR(pc.status().lateral_accel_m_s2, 0.0F, 1e-5F);
  EXPECT_NEAR(pc.status().l1_distance_m, 0.75F * 20.0F / std::numbers::pi_v<float> * 15.0F, 1e-3F);
  // Without airspeed the ground velocity is all there is: |v| = 2, L1 = L1_ratio * 2.
  s.airspeed_valid = false;
  pc.update(s, kDt);
  EXPECT_NEAR(pc.status().l1_distance_m, 0.75F * 20.0F / std::numbers::pi_v<float> * 2.0F, 1e-3F);
}

TEST(PositionController, LeavingTheLoiterCircleResetsTheRollIntegrator) {
  // PX4 control_position: circle mode on the last step and not on this one -> roll_reset_integral.
  // Loiter item R 50 at the origin: on the circle flying clockwise = circle mode; then 300 m out
  // heading in = capture (not circle mode): the flag is set for that one update.
  std::array<MissionItem, 1> m{item(MissionCommand::LoiterUnlimited, 0, 0, 30)};
  m[0].loiter_radius_m = 50.0F;
  fc::PositionController pc;
  ASSERT_TRUE(pc.load_mission(m).ok());
  fc::VehicleState s;
  s.airspeed_ias = s.airspeed_tas = 15.0F;
  s.airspeed_valid = true;
  s.pos_ned = Eigen::Vector3f(50, 0, -30);
  s.vel_ned = Eigen::Vector3f(0, 15, 0);
  s.q_nb = Eigen::Quaternionf(
      Eigen::AngleAxisf(std::numbers::pi_v<float> / 2.0F, Eigen::Vector3f::UnitZ()));
  pc.update(s, kDt);  // take-off accepted
  pc.update(s, kDt);
  ASSERT_TRUE(pc.status().circle_mode);
  EXPECT_FALSE(pc.output().reset_roll_integral);
  s.pos_ned = Eigen::Vector3f(350, 0, -30);
  s.vel_ned = Eigen::Vector3f(-15, 0, 0);
  s.q_nb =
      Eigen::Quaternionf(Eigen::AngleAxisf(std::numbers::pi_v<float>, Eigen::Vector3f::UnitZ()));
  pc.update(s, kDt);
  EXPECT_FALSE(pc.status().circle_mode);
  EXPECT_TRUE(pc.output().reset_roll_integral);
  pc.update(s, kDt);
  EXPECT_FALSE(pc.output().reset_roll_integral);
}

TEST(PositionController, FliesAWholeMissionOnAPointMass) {
  const std::array<MissionItem, 5> mission{
      item(MissionCommand::Takeoff, 300, 300, 40), item(MissionCommand::Waypoint, 700, 0, 50),
      item(MissionCommand::Waypoint, 700, 600, 50), item(MissionCommand::Waypoint, 0, 600, 70),
      item(MissionCommand::ReturnToLaunch, 0, 0, 0)};
  fc::PositionControllerConfig cfg = catapult_config();
  cfg.mission.rtl_return_alt_m = 60.0F;  // this test's heights (the defaults are 100 / 100)
  cfg.mission.rtl_descend_alt_m = 30.0F;
  fc::PositionController pc(cfg);
  ASSERT_TRUE(pc.load_mission(mission).ok());
  PointMass pm;

  std::vector<MissionPhase> phases{MissionPhase::Takeoff};
  std::vector<std::size_t> indices{0};
  std::size_t last_index = 0;
  bool launched_seen = false;
  float min_alt_after_launch = 1e9F;
  float finish_time = -1.0F;
  int steps_after_finish = 0;
  float max_roll_climbout = 0.0F;
  float max_roll_low = 0.0F;
  int climbout_low_throttle_steps = 0;
  int climbout_steps = 0;
  for (int i = 0; i < 50 * 900 && steps_after_finish < 50 * 180; ++i) {
    const float t = static_cast<float>(i) * kDt;
    // 1 s on the rail, then 0.4 s of 40 m/s^2 (16 m/s at the end of the rail).
    const float launch_accel = (pm.on_rail && t >= 1.0F && t < 1.4F) ? 40.0F : 0.0F;
    const auto s = pm.state(static_cast<std::uint64_t>(i) * 20000U);
    const auto& o = pc.update(s, kDt);
    const auto& st = pc.status();
    if (t < 1.0F) {
      ASSERT_EQ(st.launch, fc::LaunchState::Waiting);
      ASSERT_FLOAT_EQ(o.throttle_sp, 0.15F);
    }
    if (st.launch != fc::LaunchState::Waiting && !launched_seen) {
      launched_seen = true;
      // Detected after a_x > 30 m/s^2 for more than 0.05 s: within 4 samples of the start.
      EXPECT_LT(t, 1.0F + 0.1F);
    }
    if (launched_seen) {
      min_alt_after_launch = std::min(min_alt_after_launch, -pm.pos.z());
      EXPECT_FALSE(o.reset_integrals);
      if (st.climbout) {
        // Full throttle in climbout (no motor delay), except on TECS's initialisation step, where
        // PX4 too applies the climbout limits only from the next step on.
        if (o.throttle_sp < 1.0F) ++climbout_low_throttle_steps;
        ++climbout_steps;
        max_roll_climbout = std::max(max_roll_climbout, std::fabs(o.roll_sp_rad));
      }
      if (-pm.pos.z() < 5.0F) max_roll_low = std::max(max_roll_low, std::fabs(o.roll_sp_rad));
    }
    if (st.phase != phases.back()) phases.push_back(st.phase);
    if (st.mission_index != last_index) {
      // The switch happened inside the acceptance radius of the waypoint just left.
      const MissionItem& reached = mission[last_index];
      if (reached.command == MissionCommand::Waypoint) {
        const float d =
            (s.pos_ned.head<2>() - Eigen::Vector2f(reached.north_m, reached.east_m)).norm();
        EXPECT_LE(d, std::max(10.0F, st.l1_switch_distance_m) + 1.0F) << "item " << last_index;
        EXPECT_NEAR(-s.pos_ned.z(), reached.alt_m, 10.0F + 0.5F);
      }
      last_index = st.mission_index;
      indices.push_back(last_index);
    }
    if (pc.mission_finished()) {
      if (finish_time < 0.0F) finish_time = t;
      ++steps_after_finish;
    }
    pm.step(o, launch_accel);
  }
  ASSERT_TRUE(launched_seen);
  EXPECT_LE(climbout_low_throttle_steps, 1);
  EXPECT_GT(climbout_steps, 50 * 3);  // 30 m at <= 5 m/s: several seconds
  // The take-off point is 45 deg right of the launch heading: L1 wants more than 15 deg of bank,
  // the climbout clamp allows exactly 15.
  EXPECT_NEAR(max_roll_climbout, 15.0F * kDeg, 1e-5F);
  EXPECT_LT(max_roll_low, 1e-6F);  // wings level below RWTO_NAV_ALT 5 m
  EXPECT_GT(min_alt_after_launch, -0.5F);
  EXPECT_EQ(indices, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  ASSERT_GT(finish_time, 0.0F) << "mission did not finish";
  // The waypoint at 70 m is above RTL_RETURN_ALT - NAV_FW_ALT_RAD, so no RTL climb.
  EXPECT_EQ(phases, (std::vector<MissionPhase>{MissionPhase::Takeoff, MissionPhase::Items,
                                               MissionPhase::RtlReturn, MissionPhase::RtlDescend,
                                               MissionPhase::Hold}));
  // After 3 minutes of hold: circling home at NAV_LOITER_RAD 50 m, RTL_DESCEND_ALT 30 m.
  const float r = pm.pos.head<2>().norm();
  EXPECT_NEAR(r, 50.0F, 5.0F);
  EXPECT_NEAR(-pm.pos.z(), 30.0F, 2.0F);
  EXPECT_NEAR(pm.v, 15.0F, 1.5F);
  std::printf(
      "mission finished at t = %.1f s; hold radius %.1f m, altitude %.1f m, speed %.1f m/s\n",
      static_cast<double>(finish_time), static_cast<double>(r), static_cast<double>(-pm.pos.z()),
      static_cast<double>(pm.v));
}

// Landing decisions on single states (no plant): the aircraft is put where the case needs it.
fc::VehicleState flying_at(float north_m, float east_m, float alt_m) {
  PointMass pm;
  pm.on_rail = false;
  pm.v = 15.0F;
  pm.pos = Eigen::Vector3f(north_m, east_m, -alt_m);
  return pm.state(0);
}

/// A controller on the landing item of WP (400, 0, 30 m) -> NAV_LAND (800, 0, 0 m).
void start_mission_landing(fc::PositionController& pc, std::span<const MissionItem> m) {
  ASSERT_TRUE(pc.load_mission(m).ok());
  pc.update(flying_at(0, 0, 30), kDt);    // the inserted take-off is reached at once
  pc.update(flying_at(399, 0, 30), kDt);  // the waypoint: the landing starts
  ASSERT_EQ(pc.status().phase, MissionPhase::Land);
}

TEST(PositionControllerLanding, ResumedLandingHoldsItsHeightUntilTheSlope) {
  const std::array<MissionItem, 2> m{item(MissionCommand::Waypoint, 400, 0, 30),
                                     item(MissionCommand::Land, 800, 0, 0)};
  fc::PositionController pc;
  start_mission_landing(pc, m);
  // A failsafe's hold 300 m before the landing point at 20 m, under the slope there (25.8 m).
  pc.command_hold(flying_at(500, 0, 20));
  pc.update(flying_at(500, 0, 20), kDt);
  ASSERT_EQ(pc.status().phase, MissionPhase::Hold);
  pc.resume_mission(flying_at(500, 0, 20));
  pc.update(flying_at(500, 0, 20), kDt);
  const fc::PositionControlStatus s = pc.status();
  ASSERT_EQ(s.setpoint_type, fc::SetpointType::Land);
  // The height is held until the slope comes down to it, not the landing point's 0 m.
  EXPECT_NEAR(s.alt_sp_m, 20.0F, 1e-3F);
  EXPECT_FALSE(s.land_on_slope);
  EXPECT_FALSE(s.land_flaring);
}

TEST(PositionControllerLanding, EachLandingStartsWithoutThePreviousOnesLatches) {
  const std::array<MissionItem, 2> m{item(MissionCommand::Waypoint, 400, 0, 30),
                                     item(MissionCommand::Land, 800, 0, 0)};
  fc::PositionController pc;
  start_mission_landing(pc, m);
  // A failsafe's Land, low: it flares and holds its heading.
  pc.command_land(flying_at(450, 0, 2));
  pc.update(flying_at(450, 0, 2), kDt);
  pc.update(flying_at(450, 0, 2), kDt);
  ASSERT_TRUE(pc.status().land_flaring);
  ASSERT_TRUE(pc.status().land_heading_hold);
  // Another Land, high: a landing of its own, neither flaring nor holding a heading.
  pc.command_land(flying_at(450, 0, 40));
  pc.update(flying_at(450, 100, 40), kDt);
  EXPECT_FALSE(pc.status().land_flaring);
  EXPECT_FALSE(pc.status().land_heading_hold);
  pc.command_land(flying_at(450, 0, 2));
  pc.update(flying_at(450, 0, 2), kDt);
  pc.update(flying_at(450, 0, 2), kDt);
  ASSERT_TRUE(pc.status().land_flaring);
  // The mission's landing resumed at 25 m, 350 m out: again nothing carried over.
  pc.resume_mission(flying_at(450, 0, 25));
  pc.update(flying_at(450, 0, 25), kDt);
  const fc::PositionControlStatus s = pc.status();
  ASSERT_EQ(s.setpoint_type, fc::SetpointType::Land);
  EXPECT_FALSE(s.land_flaring);
  EXPECT_FALSE(s.land_heading_hold);
  EXPECT_GT(s.alt_sp_m, 20.0F);
}

TEST(PositionControllerLanding, HeadingHoldLatchesWhenTheFlareStarts) {
  const std::array<MissionItem, 2> m{item(MissionCommand::Waypoint, 400, 0, 30),
                                     item(MissionCommand::Land, 800, 0, 0)};
  fc::PositionController pc;
  start_mission_landing(pc, m);
  // Below the flare height 100 m short of the landing point (FW_LND_HHDIST is 15 m).
  pc.update(flying_at(700, 0, 2), kDt);
  ASSERT_TRUE(pc.status().land_flaring);
  pc.update(flying_at(700, 0, 2), kDt);
  EXPECT_TRUE(pc.status().land_heading_hold);
  // Latched: no return to L1 once holding.
  pc.update(flying_at(700, 5, 2), kDt);
  EXPECT_TRUE(pc.status().land_heading_hold);
  EXPECT_LE(std::fabs(pc.output().roll_sp_rad), 10.0F * kDeg + 1e-6F);
}

TEST(PositionController, ChangeSpeedIsTheAirspeedDemandOfTheRestOfTheMission) {
  MissionItem speed = item(MissionCommand::ChangeSpeed, 0, 0, 0);
  speed.speed_m_s = 18.0F;
  const std::array<MissionItem, 3> m{item(MissionCommand::Waypoint, 400, 0, 30), speed,
                                     item(MissionCommand::Waypoint, 800, 0, 30)};
  fc::PositionController pc;
  ASSERT_TRUE(pc.load_mission(m).ok());
  pc.update(flying_at(0, 0, 30), kDt);    // the inserted take-off is reached at once
  pc.update(flying_at(100, 0, 30), kDt);  // towards waypoint 0 at FW_AIRSPD_TRIM
  EXPECT_NEAR(pc.status().airspeed_sp_m_s, 15.0F, 1e-3F);
  pc.update(flying_at(399, 0, 30), kDt);  // waypoint 0 reached, the speed change done
  pc.update(flying_at(420, 0, 30), kDt);
  EXPECT_EQ(pc.status().mission_index, 2U);
  EXPECT_NEAR(pc.status().airspeed_sp_m_s, 18.0F, 1e-3F);
}

// The application spreads one update over two ticks: update_lateral (navigator, L1, TECS's demand)
// then update_longitudinal (TECS on its own tick's state). On one state the two are update().
TEST(PositionControllerSplit, TecsRunsOnTheSecondPartsStateOncePerUpdate) {
  const std::array<MissionItem, 1> m{item(MissionCommand::Waypoint, 2000, 0, 30)};
  fc::PositionController whole;
  fc::PositionController split;
  ASSERT_TRUE(whole.load_mission(m).ok());
  ASSERT_TRUE(split.load_mission(m).ok());
  for (fc::PositionController* pc : {&whole, &split}) {
    pc->update(flying_at(0, 0, 30), kDt);  // the inserted take-off is reached at once
    pc->update(flying_at(100, 5, 30), kDt);
  }
  const fc::VehicleState s1 = flying_at(150, 5, 30);
  const fc::AttitudeSolution a1 = fc::attitude_solution(s1.q_nb);
  const fc::PositionControlOutput before = split.output();
  // Lateral part: roll as update() gives it, pitch and throttle not yet this update's.
  const fc::PositionControlOutput w = whole.update(s1, a1, kDt);
  split.update_lateral(s1, a1, kDt);
  EXPECT_EQ(split.output().roll_sp_rad, w.roll_sp_rad);
  EXPECT_EQ(split.output().pitch_sp_rad, before.pitch_sp_rad);
  EXPECT_EQ(split.output().throttle_sp, before.throttle_sp);
  EXPECT_EQ(split.status().alt_sp_m, whole.status().alt_sp_m);  // the demand is decided
  // Longitudinal part on a later state 10 m higher than the demand: TECS pitches less than
  // update() did on the first state (the same bits on the same state: see below).
  const fc::VehicleState s2 = flying_at(150, 5, 40);
  const fc::AttitudeSolution a2 = fc::attitude_solution(s2.q_nb);
  split.update_longitudinal(s2, a2);
  EXPECT_LT(split.output().pitch_sp_rad, w.pitch_sp_rad);
  EXPECT_EQ(split.output().roll_sp_rad, w.roll_sp_rad);
  // TECS runs once per update: a second longitudinal part without a lateral one does nothing.
  const fc::PositionControlOutput after = split.output();
  split.update_longitudinal(s1, a1);
  EXPECT_EQ(split.output().pitch_sp_rad, after.pitch_sp_rad);
  EXPECT_EQ(split.output().throttle_sp, after.throttle_sp);
  // Both parts on one state are update(), bit for bit.
  fc::PositionController again;
  fc::PositionController parts;
  ASSERT_TRUE(again.load_mission(m).ok());
  ASSERT_TRUE(parts.load_mission(m).ok());
  for (const fc::VehicleState& s : {flying_at(0, 0, 30), flying_at(100, 5, 30), s1, s2}) {
    const fc::AttitudeSolution a = fc::attitude_solution(s.q_nb);
    const fc::PositionControlOutput o = again.update(s, a, kDt);
    parts.update_lateral(s, a, kDt);
    parts.update_longitudinal(s, a);
    EXPECT_EQ(parts.output().roll_sp_rad, o.roll_sp_rad);
    EXPECT_EQ(parts.output().pitch_sp_rad, o.pitch_sp_rad);
    EXPECT_EQ(parts.output().throttle_sp, o.throttle_sp);
  }
}

// The application runs the navigator as its own task: update_navigator (the mission step) then,
// on a later tick, update_l1 on the setpoints it left. On one state the two are update_lateral().
TEST(PositionControllerSplit, TheNavigatorApartIsTheLateralPartOnOneState) {
  const std::array<MissionItem, 3> m{item(MissionCommand::Waypoint, 400, 0, 30),
                                     item(MissionCommand::Waypoint, 400, 400, 30),
                                     item(MissionCommand::Waypoint, 0, 400, 30)};
  fc::PositionController whole;
  fc::PositionController apart;
  ASSERT_TRUE(whole.load_mission(m).ok());
  ASSERT_TRUE(apart.load_mission(m).ok());
  // Launched by a whole update (the navigator steps only once launched: apart, it takes its first
  // step on the next call), then towards and past waypoint 0 (the item switch), bit for bit.
  whole.update(flying_at(0, 0, 30), kDt);
  apart.update(flying_at(0, 0, 30), kDt);
  for (const fc::VehicleState& s :
       {flying_at(100, 5, 30), flying_at(399, 0, 30), flying_at(420, 50, 30)}) {
    const fc::AttitudeSolution a = fc::attitude_solution(s.q_nb);
    whole.update_lateral(s, a, kDt);
    whole.update_longitudinal(s, a);
    apart.update_navigator(s, kDt);
    apart.update_l1(s, a, kDt);
    apart.update_longitudinal(s, a);
    EXPECT_EQ(apart.output().roll_sp_rad, whole.output().roll_sp_rad);
    EXPECT_EQ(apart.output().pitch_sp_rad, whole.output().pitch_sp_rad);
    EXPECT_EQ(apart.output().throttle_sp, whole.output().throttle_sp);
    EXPECT_EQ(apart.mission_index(), whole.mission_index());
  }
  EXPECT_EQ(apart.mission_index(), 1U);
  // Without a navigator step L1 flies the pair it left: waypoint 1 is not accepted by update_l1.
  const fc::VehicleState at_wp1 = flying_at(400, 399, 30);
  apart.update_l1(at_wp1, fc::attitude_solution(at_wp1.q_nb), kDt);
  EXPECT_EQ(apart.mission_index(), 1U);
  apart.update_navigator(at_wp1, kDt);
  EXPECT_EQ(apart.mission_index(), 2U);
  // A rejected dt skips the step.
  fc::PositionController skip;
  ASSERT_TRUE(skip.load_mission(m).ok());
  skip.update(flying_at(0, 0, 30), kDt);
  const std::size_t index = skip.mission_index();
  skip.update_navigator(flying_at(400, 0, 30), 0.0F);
  EXPECT_EQ(skip.mission_index(), index);
}

TEST(PositionControllerSplit, TheFlarePitchAndTheRailIdleAreKeptOverTecs) {
  // The flare sends its own pitch (0 when it starts), not TECS's, also when TECS runs apart.
  const std::array<MissionItem, 2> m{item(MissionCommand::Waypoint, 400, 0, 30),
                                     item(MissionCommand::Land, 800, 0, 0)};
  fc::PositionController pc;
  start_mission_landing(pc, m);
  const fc::VehicleState low = flying_at(700, 0, 2);
  const fc::AttitudeSolution a = fc::attitude_solution(low.q_nb);
  pc.update_lateral(low, a, kDt);
  ASSERT_TRUE(pc.status().land_flaring);
  pc.update_longitudinal(low, a);
  EXPECT_EQ(pc.output().pitch_sp_rad, 0.0F);
  // On the rail nothing of TECS runs: the longitudinal part leaves the rail's idle and pitch.
  fc::PositionController rail(catapult_config());
  PointMass pm;
  const fc::VehicleState s = pm.state(0);
  const fc::AttitudeSolution ar = fc::attitude_solution(s.q_nb);
  rail.update_lateral(s, ar, kDt);
  rail.update_longitudinal(s, ar);
  EXPECT_FLOAT_EQ(rail.output().pitch_sp_rad, 10.0F * kDeg);  // FW_TKO_PITCH_MIN
  EXPECT_FLOAT_EQ(rail.output().throttle_sp, 0.15F);          // FW_THR_IDLE
}

}  // namespace
