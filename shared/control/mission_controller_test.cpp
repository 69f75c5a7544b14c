// SPDX-License-Identifier: MIT
// Navigator rules (PX4 v1.10 navigator, mission_block.cpp, fixed-wing defaults): waypoint reached
// when horizontal distance <= max(item radius or NAV_ACC_RAD 10, L1 switch distance) and altitude
// error <= NAV_FW_ALT_RAD 10; take-off when the 3-D distance <= max(NAV_ACC_RAD, switch distance)
// and the altitude error <= NAV_FW_ALT_RAD; loiter items when the 3-D distance <= max(1.2 R,
// switch distance); MIS_TAKEOFF_ALT 25 m is the take-off floor; RTL climbs to RTL_RETURN_ALT,
// returns, loiters down to RTL_DESCEND_ALT (the RTL test sets 60 / 30 to see every phase).
#include "shared/control/mission_controller.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace {

using fc::MissionCommand;
using fc::MissionItem;
using fc::MissionPhase;
using V2 = Eigen::Vector2f;

MissionItem item(MissionCommand c, float n, float e, float alt) {
  MissionItem it;
  it.command = c;
  it.north_m = n;
  it.east_m = e;
  it.alt_m = alt;
  return it;
}

TEST(MissionCheck, RejectsBadItemsNamingTheFirst) {
  std::array<MissionItem, 3> m{item(MissionCommand::Takeoff, 0, 0, 30),
                               item(MissionCommand::Waypoint, 100, 0, 30),
                               item(MissionCommand::Land, 0, 0, 0)};
  // NAV_LAND is flown now (it was refused before the landing existed); this one is refused by
  // PX4's feasibility rule: 30 m up at 100 m out is far above the 5 deg slope (8.3 m there).
  auto r = fc::check_mission(m);
  EXPECT_EQ(r.error, fc::MissionError::LandApproach);
  EXPECT_EQ(r.index, 2U);

  m[2] = item(MissionCommand::Waypoint, 0, 0, 30);
  m[1].east_m = std::numeric_limits<float>::quiet_NaN();
  r = fc::check_mission(m);
  EXPECT_EQ(r.error, fc::MissionError::NotFinite);
  EXPECT_EQ(r.index, 1U);

  m[1].east_m = 0;
  m[1].loiter_radius_m = -10.0F;  // below the 25 m floor
  EXPECT_EQ(fc::check_mission(m).error, fc::MissionError::BadRadius);
  m[1].loiter_radius_m = 0;
  m[1].acceptance_radius_m = -1.0F;
  EXPECT_EQ(fc::check_mission(m).error, fc::MissionError::BadRadius);
  m[1].acceptance_radius_m = 0;
  m[1].loiter_time_s = -1.0F;
  EXPECT_EQ(fc::check_mission(m).error, fc::MissionError::BadTime);
  m[1].loiter_time_s = 0;
  m[1].alt_m = -5.0F;
  EXPECT_EQ(fc::check_mission(m).error, fc::MissionError::BadAltitude);
  m[1].alt_m = 30;
  m[1].command = static_cast<MissionCommand>(99);
  EXPECT_EQ(fc::check_mission(m).error, fc::MissionError::UnsupportedCommand);
  m[1].command = MissionCommand::Waypoint;
  EXPECT_TRUE(fc::check_mission(m).ok());

  std::vector<MissionItem> too_long(fc::MissionController::kMaxItems + 1,
                                    item(MissionCommand::Waypoint, 0, 0, 30));
  EXPECT_EQ(fc::check_mission(too_long).error, fc::MissionError::TooLong);
}

// PX4 v1.10's mission feasibility rule for a landing (FW_LND_ANG 5, FLALT 3, HVIRT 10: the slope
// reaches 0 at 4.7 m, the flare is 39.0 m long).
TEST(MissionCheck, LandingApproachAsPx4ChecksIt) {
  std::array<MissionItem, 3> m{item(MissionCommand::Takeoff, 0, 0, 30),
                               item(MissionCommand::Waypoint, 400, 0, 30),
                               item(MissionCommand::Land, 800, 0, 0)};
  EXPECT_TRUE(fc::check_mission(m).ok());  // slope at 400 m: 34.6 m
  m[1].alt_m = 36.0F;                      // above the slope + 1 m
  EXPECT_EQ(fc::check_mission(m).error, fc::MissionError::LandApproach);
  m[1].alt_m = 35.5F;  // within the 1 m margin
  EXPECT_TRUE(fc::check_mission(m).ok());
  m[1] = item(MissionCommand::Waypoint, 770, 0, 2);  // inside the flare length
  EXPECT_EQ(fc::check_mission(m).error, fc::MissionError::LandApproach);
  m[1] = item(MissionCommand::Waypoint, 400, 0, 0);  // not above the landing
  EXPECT_EQ(fc::check_mission(m).error, fc::MissionError::LandApproach);
  // A steeper FW_LND_ANG accepts a higher approach.
  m[1] = item(MissionCommand::Waypoint, 400, 0, 50);
  fc::MissionConfig steep;
  steep.landing.slope_rad = 8.0F * 3.14159265F / 180.0F;
  EXPECT_EQ(fc::check_mission(m).error, fc::MissionError::LandApproach);
  EXPECT_TRUE(fc::check_mission(m, steep).ok());

  std::array<MissionItem, 2> first{item(MissionCommand::Land, 800, 0, 0),
                                   item(MissionCommand::Waypoint, 0, 0, 30)};
  auto r = fc::check_mission(first);
  EXPECT_EQ(r.error, fc::MissionError::LandNoApproach);
  EXPECT_EQ(r.index, 0U);
  std::array<MissionItem, 3> after{item(MissionCommand::Waypoint, 400, 0, 30),
                                   item(MissionCommand::Land, 800, 0, 0),
                                   item(MissionCommand::Waypoint, 0, 0, 30)};
  r = fc::check_mission(after);
  EXPECT_EQ(r.error, fc::MissionError::AfterLand);
  EXPECT_EQ(r.index, 2U);
  std::array<MissionItem, 3> rtl{item(MissionCommand::Waypoint, 400, 0, 30),
                                 item(MissionCommand::ReturnToLaunch, 0, 0, 0),
                                 item(MissionCommand::Land, 800, 0, 0)};
  EXPECT_EQ(fc::check_mission(rtl).error, fc::MissionError::LandNoApproach);
}

// The landing point's altitude is the ground there (PX4 v1.10, FW_LND_USETER 0): a NAV_LAND above
// the flat simulated ground would level off in the air, so it is refused with the altitude error.
TEST(MissionCheck, LandingAboveTheGroundIsRefused) {
  std::array<MissionItem, 2> m{item(MissionCommand::Waypoint, 400, 0, 30),
                               item(MissionCommand::Land, 800, 0, 10)};
  const fc::MissionCheck r = fc::check_mission(m);
  EXPECT_EQ(r.error, fc::MissionError::BadAltitude);
  EXPECT_EQ(r.index, 1U);
  m[1].alt_m = 0.05F;  // an AMSL plan's rounding
  EXPECT_TRUE(fc::check_mission(m).ok());
  m[1].alt_m = 0.2F;
  EXPECT_EQ(fc::check_mission(m).error, fc::MissionError::BadAltitude);
}

TEST(MissionController, LandItemGivesALandSetpointOnTheApproachLine) {
  std::array<MissionItem, 2> m{item(MissionCommand::Waypoint, 400, 0, 30),
                               item(MissionCommand::Land, 800, 0, 0)};
  fc::MissionController mc;
  ASSERT_TRUE(mc.load(m).ok());
  // Take-off over home (inserted), then the waypoint; at 400 m the land item starts.
  mc.update({0, 0}, 30.0F, 50.0F, 0.02F);
  ASSERT_EQ(mc.phase(), MissionPhase::Items);
  // 4 m too high: NAV_FW_ALTL_RAD (5 m) applies before a landing, not NAV_FW_ALT_RAD (10 m).
  mc.update({399, 0}, 36.0F, 50.0F, 0.02F);
  EXPECT_EQ(mc.phase(), MissionPhase::Items);
  mc.update({399, 0}, 34.0F, 50.0F, 0.02F);
  EXPECT_EQ(mc.phase(), MissionPhase::Land);
  EXPECT_EQ(mc.setpoints().current.type, fc::SetpointType::Land);
  EXPECT_EQ(mc.setpoints().current.ne, Eigen::Vector2f(800, 0));
  EXPECT_EQ(mc.setpoints().previous.ne, Eigen::Vector2f(400, 0));
  EXPECT_EQ(mc.setpoints().previous.alt_m, 30.0F);
  // Never reached in the air, not even over the landing point.
  mc.update({800, 0}, 0.5F, 50.0F, 0.02F);
  EXPECT_EQ(mc.phase(), MissionPhase::Land);
  EXPECT_FALSE(mc.finished());
}

TEST(MissionController, RejectedMissionChangesNothing) {
  const std::array<MissionItem, 1> good{item(MissionCommand::Waypoint, 300, 0, 50)};
  const std::array<MissionItem, 1> bad{item(MissionCommand::Land, 0, 0, 0)};
  fc::MissionController mc;
  ASSERT_TRUE(mc.load(good).ok());
  mc.update(V2(0, 0), 20.0F, 30.0F, 0.1F);
  mc.update(V2(0, 0), 20.0F, 30.0F, 0.1F);
  ASSERT_EQ(mc.phase(), MissionPhase::Items);
  EXPECT_FALSE(mc.load(bad).ok());
  EXPECT_EQ(mc.phase(), MissionPhase::Items);
  EXPECT_FLOAT_EQ(mc.setpoints().current.ne.x(), 300.0F);
}

TEST(MissionController, InsertedTakeoffToMisTakeoffAlt) {
  const std::array<MissionItem, 1> m{item(MissionCommand::Waypoint, 300, 0, 50)};
  fc::MissionController mc;
  ASSERT_TRUE(mc.load(m).ok());
  EXPECT_EQ(mc.phase(), MissionPhase::Takeoff);
  EXPECT_EQ(mc.setpoints().current.type, fc::SetpointType::Takeoff);
  EXPECT_FLOAT_EQ(mc.setpoints().current.alt_m, 25.0F);
  mc.update(V2(80, 0), 14.9F, 30.0F, 0.1F);  // 25 - 10 = 15 not yet
  EXPECT_EQ(mc.phase(), MissionPhase::Takeoff);
  mc.update(V2(80, 0), 15.0F, 30.0F, 0.1F);
  EXPECT_EQ(mc.phase(), MissionPhase::Items);
  EXPECT_EQ(mc.current_index(), 0U);
  EXPECT_EQ(mc.setpoints().current.type, fc::SetpointType::Position);
  // PX4: the next leg starts at the take-off point (here home), not at the aircraft.
  EXPECT_FLOAT_EQ(mc.setpoints().previous.ne.x(), 0.0F);
}

TEST(MissionController, TakeoffItemNeedsThreeDimensionalDistance) {
  // Take-off at (200, 0), 40 m; switch distance 30 > NAV_ACC_RAD 10: radius 30.
  // Accepted when sqrt(d_xy^2 + dz^2) <= 30 and |dz| <= 10.
  const std::array<MissionItem, 2> m{item(MissionCommand::Takeoff, 200, 0, 40),
                                     item(MissionCommand::Waypoint, 400, 0, 50)};
  fc::MissionController mc;
  ASSERT_TRUE(mc.load(m).ok());
  mc.update(V2(0, 0), 40.0F, 30.0F, 0.1F);  // height reached, 200 m short: not yet
  EXPECT_EQ(mc.phase(), MissionPhase::Takeoff);
  EXPECT_FLOAT_EQ(mc.acceptance_radius(), 30.0F);
  mc.update(V2(171, 0), 31.0F, 30.0F, 0.1F);  // sqrt(29^2 + 9^2) = 30.36 > 30
  EXPECT_EQ(mc.phase(), MissionPhase::Takeoff);
  mc.update(V2(172, 0), 31.0F, 30.0F, 0.1F);  // sqrt(28^2 + 9^2) = 29.41 <= 30
  EXPECT_EQ(mc.phase(), MissionPhase::Items);
  EXPECT_EQ(mc.current_index(), 1U);
  EXPECT_FLOAT_EQ(mc.setpoints().previous.ne.x(), 200.0F);  // leg starts at the take-off point
}

TEST(MissionController, ExplicitTakeoffAltitudeHasAFloor) {
  const std::array<MissionItem, 2> low{item(MissionCommand::Takeoff, 200, 0, 10),
                                       item(MissionCommand::Waypoint, 400, 0, 50)};
  fc::MissionController mc;
  ASSERT_TRUE(mc.load(low).ok());
  EXPECT_FLOAT_EQ(mc.setpoints().current.alt_m, 25.0F);
  EXPECT_FLOAT_EQ(mc.setpoints().current.ne.x(), 200.0F);
  const std::array<MissionItem, 2> high{item(MissionCommand::Takeoff, 200, 0, 40),
                                        item(MissionCommand::Waypoint, 400, 0, 50)};
  ASSERT_TRUE(mc.load(high).ok());
  EXPECT_FLOAT_EQ(mc.setpoints().current.alt_m, 40.0F);
  mc.update(V2(190, 0), 35.0F, 30.0F, 0.1F);  // 3-D distance sqrt(10^2 + 5^2) = 11.2 <= 30
  EXPECT_EQ(mc.current_index(), 1U);          // the explicit take-off was item 0
}

TEST(MissionController, WaypointAcceptanceRadiusAndAltitude) {
  std::array<MissionItem, 3> m{item(MissionCommand::Takeoff, 0, 0, 50),
                               item(MissionCommand::Waypoint, 300, 0, 50),
                               item(MissionCommand::Waypoint, 300, 300, 50)};
  fc::MissionController mc;
  ASSERT_TRUE(mc.load(m).ok());
  mc.update(V2(0, 0), 50.0F, 30.0F, 0.1F);
  ASSERT_EQ(mc.current_index(), 1U);
  // L1 switch distance 30 > NAV_ACC_RAD 10: radius 30.
  mc.update(V2(269, 0), 50.0F, 30.0F, 0.1F);
  EXPECT_FLOAT_EQ(mc.acceptance_radius(), 30.0F);
  EXPECT_EQ(mc.current_index(), 1U);          // 31 m away
  mc.update(V2(271, 0), 39.0F, 30.0F, 0.1F);  // 29 m away but 11 m low
  EXPECT_EQ(mc.current_index(), 1U);
  mc.update(V2(271, 0), 40.0F, 30.0F, 0.1F);  // 10 m low: inside NAV_FW_ALT_RAD
  EXPECT_EQ(mc.current_index(), 2U);
  EXPECT_FLOAT_EQ(mc.setpoints().previous.ne.x(), 300.0F);  // next line starts at the waypoint
  // Small switch distance: NAV_ACC_RAD 10 rules; the item's own radius overrides NAV_ACC_RAD.
  mc.update(V2(300, 289), 50.0F, 5.0F, 0.1F);
  EXPECT_FLOAT_EQ(mc.acceptance_radius(), 10.0F);
  EXPECT_EQ(mc.current_index(), 2U);
  m[2].acceptance_radius_m = 12.0F;
  mc.update(V2(300, 289), 50.0F, 5.0F, 0.1F);
  EXPECT_FLOAT_EQ(mc.acceptance_radius(), 12.0F);
  EXPECT_TRUE(mc.finished());  // last item reached without RTL: hold there
  EXPECT_EQ(mc.setpoints().current.type, fc::SetpointType::Loiter);
  EXPECT_FLOAT_EQ(mc.setpoints().current.ne.y(), 300.0F);
  EXPECT_FLOAT_EQ(mc.setpoints().current.loiter_radius_m, 50.0F);  // NAV_LOITER_RAD
  EXPECT_EQ(mc.current_index(), 2U);
}

TEST(MissionController, LoiterTimeStartsInsideOnePointTwoRadius) {
  MissionItem lt = item(MissionCommand::LoiterTime, 500, 0, 30);
  lt.loiter_radius_m = -100.0F;  // counter-clockwise
  lt.loiter_time_s = 10.0F;
  const std::array<MissionItem, 3> m{item(MissionCommand::Takeoff, 0, 0, 30), lt,
                                     item(MissionCommand::Waypoint, 0, 0, 30)};
  fc::MissionController mc;
  ASSERT_TRUE(mc.load(m).ok());
  mc.update(V2(0, 0), 30.0F, 30.0F, 0.5F);
  ASSERT_EQ(mc.current_index(), 1U);
  EXPECT_EQ(mc.setpoints().current.type, fc::SetpointType::Loiter);
  EXPECT_EQ(mc.setpoints().current.loiter_direction, -1);
  EXPECT_FLOAT_EQ(mc.setpoints().current.loiter_radius_m, 100.0F);
  mc.update(V2(379, 0), 30.0F, 30.0F, 0.5F);  // 121 m > 1.2 * 100
  EXPECT_FLOAT_EQ(mc.acceptance_radius(), 120.0F);
  EXPECT_FLOAT_EQ(mc.loiter_time_left(), 10.0F);
  mc.update(V2(381, 0), 30.0F, 30.0F, 0.5F);  // 119 m: on station, the clock starts next step
  for (int i = 0; i < 19; ++i) mc.update(V2(400, 0), 30.0F, 30.0F, 0.5F);  // 9.5 s
  EXPECT_EQ(mc.current_index(), 1U);
  EXPECT_FLOAT_EQ(mc.loiter_time_left(), 0.5F);
  mc.update(V2(400, 0), 30.0F, 30.0F, 0.5F);  // 10 s
  EXPECT_EQ(mc.current_index(), 2U);
  EXPECT_FLOAT_EQ(mc.setpoints().previous.ne.x(), 500.0F);
}

TEST(MissionController, LoiterUnlimitedNeverEnds) {
  const std::array<MissionItem, 3> m{item(MissionCommand::Takeoff, 0, 0, 30),
                                     item(MissionCommand::LoiterUnlimited, 500, 0, 30),
                                     item(MissionCommand::Waypoint, 0, 0, 30)};
  fc::MissionController mc;
  ASSERT_TRUE(mc.load(m).ok());
  for (int i = 0; i < 10000; ++i) mc.update(V2(450, 0), 30.0F, 30.0F, 0.5F);
  EXPECT_EQ(mc.current_index(), 1U);
  EXPECT_FALSE(mc.finished());
}

TEST(MissionController, ReturnToLaunchSequence) {
  const std::array<MissionItem, 3> m{item(MissionCommand::Takeoff, 0, 0, 40),
                                     item(MissionCommand::Waypoint, 300, 0, 40),
                                     item(MissionCommand::ReturnToLaunch, 0, 0, 0)};
  fc::MissionConfig cfg;
  cfg.rtl_return_alt_m = 60.0F;
  cfg.rtl_descend_alt_m = 30.0F;
  fc::MissionController mc(cfg);
  ASSERT_TRUE(mc.load(m).ok());
  mc.update(V2(0, 0), 40.0F, 30.0F, 0.1F);
  mc.update(V2(290, 0), 40.0F, 30.0F, 0.1F);
  // 40 m < RTL_RETURN_ALT 60 - 10 (set above): climb in circles where the RTL began.
  EXPECT_EQ(mc.phase(), MissionPhase::RtlClimb);
  EXPECT_EQ(mc.current_index(), 2U);
  EXPECT_EQ(mc.setpoints().current.type, fc::SetpointType::Loiter);
  EXPECT_FLOAT_EQ(mc.setpoints().current.ne.x(), 290.0F);
  EXPECT_FLOAT_EQ(mc.setpoints().current.alt_m, 60.0F);
  mc.update(V2(290, 0), 49.0F, 30.0F, 0.1F);
  EXPECT_EQ(mc.phase(), MissionPhase::RtlClimb);
  mc.update(V2(290, 0), 50.0F, 30.0F, 0.1F);
  EXPECT_EQ(mc.phase(), MissionPhase::RtlReturn);
  EXPECT_EQ(mc.setpoints().current.type, fc::SetpointType::Position);
  EXPECT_FLOAT_EQ(mc.setpoints().current.ne.norm(), 0.0F);
  mc.update(V2(31, 0), 60.0F, 30.0F, 0.1F);
  EXPECT_EQ(mc.phase(), MissionPhase::RtlReturn);
  mc.update(V2(29, 0), 60.0F, 30.0F, 0.1F);
  EXPECT_EQ(mc.phase(), MissionPhase::RtlDescend);
  EXPECT_FLOAT_EQ(mc.setpoints().current.alt_m, 30.0F);
  mc.update(V2(0, 50), 41.0F, 30.0F, 0.1F);
  EXPECT_FALSE(mc.finished());
  mc.update(V2(0, 50), 40.0F, 30.0F, 0.1F);
  EXPECT_TRUE(mc.finished());
  EXPECT_EQ(mc.phase(), MissionPhase::Hold);
  EXPECT_FLOAT_EQ(mc.setpoints().current.alt_m, 30.0F);
}

TEST(MissionController, RtlDefaultsAreRcFwDefaults) {
  // rc.fw_defaults: RTL_RETURN_ALT 100, RTL_DESCEND_ALT 100.
  const fc::MissionConfig cfg;
  EXPECT_FLOAT_EQ(cfg.rtl_return_alt_m, 100.0F);
  EXPECT_FLOAT_EQ(cfg.rtl_descend_alt_m, 100.0F);
}

TEST(MissionController, LoiterAcceptanceIsMaxOfOnePointTwoRadiusAndSwitchDistance) {
  // Loiter item R 50 at (300, 0), 50 m: max(1.2 * 50, 72) = 72 with a 72 m switch distance;
  // 3-D distance: at (228, 0) 5 m low, sqrt(72^2 + 5^2) = 72.17 > 72; at (229, 0) 71.18 <= 72.
  std::array<MissionItem, 3> m{item(MissionCommand::Takeoff, 0, 0, 50),
                               item(MissionCommand::LoiterTime, 300, 0, 50),
                               item(MissionCommand::Waypoint, 0, 0, 50)};
  m[1].loiter_radius_m = 50.0F;
  m[1].loiter_time_s = 1.0F;
  fc::MissionController mc;
  ASSERT_TRUE(mc.load(m).ok());
  mc.update(V2(0, 0), 50.0F, 72.0F, 0.1F);
  ASSERT_EQ(mc.current_index(), 1U);
  mc.update(V2(228, 0), 45.0F, 72.0F, 0.1F);
  EXPECT_FLOAT_EQ(mc.acceptance_radius(), 72.0F);
  mc.update(V2(228, 0), 45.0F, 72.0F, 1.0F);
  EXPECT_FLOAT_EQ(mc.loiter_time_left(), 1.0F);  // not inside: the clock does not run
  mc.update(V2(229, 0), 45.0F, 72.0F, 0.1F);     // inside now
  mc.update(V2(229, 0), 45.0F, 72.0F, 0.5F);
  EXPECT_FLOAT_EQ(mc.loiter_time_left(), 0.5F);
  // With a short switch distance 1.2 R = 60 rules.
  mc.update(V2(229, 0), 45.0F, 10.0F, 0.1F);
  EXPECT_FLOAT_EQ(mc.acceptance_radius(), 60.0F);
}

TEST(MissionController, FarBelowAWaypointClimbsInALoiter) {
  // PX4 fixed-wing rule: within 100 m of a waypoint with more than 20 m height error the
  // waypoint is flown as a NAV_LOITER_RAD (50 m) clockwise loiter; it is still accepted by the
  // waypoint rule (here the 72 m switch distance and NAV_FW_ALT_RAD 10).
  const std::array<MissionItem, 3> m{item(MissionCommand::Takeoff, 0, 0, 30),
                                     item(MissionCommand::Waypoint, 300, 0, 80),
                                     item(MissionCommand::Waypoint, 300, 300, 80)};
  fc::MissionController mc;
  ASSERT_TRUE(mc.load(m).ok());
  mc.update(V2(0, 0), 30.0F, 72.0F, 0.1F);
  ASSERT_EQ(mc.current_index(), 1U);
  mc.update(V2(199, 0), 40.0F, 72.0F, 0.1F);  // 101 m away: still a line
  EXPECT_EQ(mc.setpoints().current.type, fc::SetpointType::Position);
  mc.update(V2(201, 0), 60.0F, 72.0F, 0.1F);  // 99 m away but only 20 m low: still a line
  EXPECT_EQ(mc.setpoints().current.type, fc::SetpointType::Position);
  mc.update(V2(201, 0), 59.0F, 72.0F, 0.1F);  // 21 m low: loiter
  EXPECT_EQ(mc.setpoints().current.type, fc::SetpointType::Loiter);
  EXPECT_FLOAT_EQ(mc.setpoints().current.loiter_radius_m, 50.0F);
  EXPECT_EQ(mc.setpoints().current.loiter_direction, 1);
  EXPECT_FLOAT_EQ(mc.setpoints().current.ne.x(), 300.0F);
  mc.update(V2(300, 50), 69.0F, 72.0F, 0.1F);  // on the circle, 11 m low: not reached
  EXPECT_EQ(mc.current_index(), 1U);
  EXPECT_EQ(mc.setpoints().current.type, fc::SetpointType::Loiter);
  mc.update(V2(300, 50), 70.0F, 72.0F, 0.1F);  // 50 m <= 72 and 10 m: reached
  EXPECT_EQ(mc.current_index(), 2U);
  EXPECT_EQ(mc.setpoints().current.type, fc::SetpointType::Position);
}

TEST(MissionController, RtlAboveReturnAltitudeKeepsItsHeight) {
  fc::MissionController mc;
  mc.update(V2(0, 0), 30.0F, 30.0F, 0.1F);  // empty mission: take-off done
  mc.command_rtl(V2(500, 0), 120.0F);
  EXPECT_EQ(mc.phase(), MissionPhase::RtlReturn);
  EXPECT_FLOAT_EQ(mc.setpoints().current.alt_m, 120.0F);
  EXPECT_FLOAT_EQ(mc.setpoints().previous.ne.x(), 500.0F);
}

TEST(MissionController, EmptyMissionHoldsOverHome) {
  fc::MissionController mc;
  ASSERT_TRUE(mc.load({}).ok());
  mc.update(V2(50, 0), 20.0F, 30.0F, 0.1F);
  EXPECT_TRUE(mc.finished());
  EXPECT_FLOAT_EQ(mc.setpoints().current.ne.norm(), 0.0F);
  EXPECT_FLOAT_EQ(mc.setpoints().current.alt_m, 25.0F);
}

}  // namespace

namespace {

TEST(MissionController, CommandedHoldLoitersWhereItIsAndResumesTheItem) {
  std::array<MissionItem, 3> m{item(MissionCommand::Takeoff, 0, 0, 50),
                               item(MissionCommand::Waypoint, 300, 0, 50),
                               item(MissionCommand::Waypoint, 300, 300, 50)};
  fc::MissionController mc;
  ASSERT_TRUE(mc.load(m).ok());
  mc.update(V2(0, 0), 50.0F, 30.0F, 0.1F);
  ASSERT_EQ(mc.current_index(), 1U);
  mc.command_hold(V2(120, 5), 48.0F);
  EXPECT_EQ(mc.phase(), MissionPhase::Hold);
  EXPECT_FALSE(mc.finished()) << "a commanded hold is not the mission's end";
  EXPECT_EQ(mc.setpoints().current.type, fc::SetpointType::Loiter);
  EXPECT_FLOAT_EQ(mc.setpoints().current.ne.x(), 120.0F);
  EXPECT_FLOAT_EQ(mc.setpoints().current.alt_m, 48.0F);
  EXPECT_FLOAT_EQ(mc.setpoints().current.loiter_radius_m, 50.0F);  // NAV_LOITER_RAD
  mc.command_hold(V2(200, 0), 40.0F);  // a second hold: still resumes the mission's item
  mc.update(V2(150, 40), 48.0F, 30.0F, 0.1F);
  EXPECT_EQ(mc.current_index(), 1U);
  mc.resume_mission(V2(150, 40), 48.0F);
  EXPECT_EQ(mc.phase(), MissionPhase::Items);
  EXPECT_EQ(mc.current_index(), 1U);
  EXPECT_FLOAT_EQ(mc.setpoints().current.ne.x(), 300.0F);
  EXPECT_FLOAT_EQ(mc.setpoints().previous.ne.y(), 40.0F);  // the line starts where it is
  mc.resume_mission(V2(150, 40), 48.0F);                   // no hold: nothing changes
  EXPECT_EQ(mc.current_index(), 1U);
}

TEST(MissionController, AHoldAfterTheMissionsEndKeepsItFinished) {
  std::array<MissionItem, 1> m{item(MissionCommand::Takeoff, 0, 0, 50)};
  fc::MissionController mc;
  ASSERT_TRUE(mc.load(m).ok());
  mc.update(V2(0, 0), 50.0F, 30.0F, 0.1F);  // take-off reached, the last item: the mission's hold
  ASSERT_EQ(mc.phase(), MissionPhase::Hold);
  ASSERT_TRUE(mc.finished());
  mc.command_hold(V2(100, 0), 50.0F);
  EXPECT_TRUE(mc.finished());
  mc.resume_mission(V2(100, 0), 50.0F);
  EXPECT_TRUE(mc.finished());
}

TEST(MissionController, HoldDuringTakeoffResumesTheTakeoffAndRtlEndsAHold) {
  std::array<MissionItem, 1> m{item(MissionCommand::Waypoint, 300, 0, 50)};
  fc::MissionController mc;
  ASSERT_TRUE(mc.load(m).ok());
  mc.command_hold(V2(0, 0), 10.0F);
  mc.resume_mission(V2(0, 0), 12.0F);
  EXPECT_EQ(mc.phase(), MissionPhase::Takeoff);
  EXPECT_EQ(mc.setpoints().current.type, fc::SetpointType::Takeoff);
  mc.command_hold(V2(0, 0), 12.0F);
  mc.command_rtl(V2(0, 0), 12.0F);
  EXPECT_EQ(mc.phase(), MissionPhase::RtlClimb);
  // Back to Mission after a commanded return (PX4: the mode goes from RTL to Mission): the
  // take-off the hold interrupted goes on, not the return.
  mc.resume_mission(V2(0, 0), 12.0F);
  EXPECT_EQ(mc.phase(), MissionPhase::Takeoff);
}

TEST(MissionController, ResumeAfterACommandedReturnFliesTheInterruptedItem) {
  std::array<MissionItem, 3> m{item(MissionCommand::Takeoff, 0, 0, 50),
                               item(MissionCommand::Waypoint, 300, 0, 50),
                               item(MissionCommand::Waypoint, 300, 300, 50)};
  fc::MissionController mc;
  ASSERT_TRUE(mc.load(m).ok());
  mc.update(V2(0, 0), 50.0F, 30.0F, 0.1F);
  ASSERT_EQ(mc.current_index(), 1U);
  mc.command_rtl(V2(150, 10), 50.0F);
  ASSERT_EQ(mc.phase(), MissionPhase::RtlClimb);  // below RTL_RETURN_ALT: climbs first
  EXPECT_FALSE(mc.finished());
  mc.resume_mission(V2(100, 10), 60.0F);
  EXPECT_EQ(mc.phase(), MissionPhase::Items);
  EXPECT_EQ(mc.current_index(), 1U);
  EXPECT_FLOAT_EQ(mc.setpoints().current.ne.x(), 300.0F);
  EXPECT_FLOAT_EQ(mc.setpoints().previous.ne.y(), 10.0F);  // the line starts where it is
  mc.resume_mission(V2(100, 10), 60.0F);                   // nothing interrupted: no change
  EXPECT_EQ(mc.phase(), MissionPhase::Items);
}

TEST(MissionController, TheMissionsOwnReturnIsNotInterruptedByACommandedOne) {
  std::array<MissionItem, 2> m{item(MissionCommand::Takeoff, 0, 0, 50),
                               item(MissionCommand::ReturnToLaunch, 0, 0, 0)};
  fc::MissionController mc;
  ASSERT_TRUE(mc.load(m).ok());
  mc.update(V2(0, 0), 50.0F, 30.0F, 0.1F);
  ASSERT_EQ(mc.phase(), MissionPhase::RtlClimb);
  mc.command_rtl(V2(0, 0), 50.0F);
  mc.resume_mission(V2(0, 0), 50.0F);
  EXPECT_EQ(mc.phase(), MissionPhase::RtlClimb);  // its own return goes on
}

}  // namespace

namespace {

// DO_CHANGE_SPEED (PX4 v1.10): done when reached, its airspeed flown for the rest of the mission's
// items; -1 changes nothing; a new mission starts without it.
TEST(MissionController, ChangeSpeedSetsTheMissionsAirspeed) {
  MissionItem fast = item(MissionCommand::ChangeSpeed, 0, 0, 0);
  fast.speed_m_s = 18.0F;
  MissionItem keep = item(MissionCommand::ChangeSpeed, 0, 0, 0);
  keep.speed_m_s = -1.0F;
  std::array<MissionItem, 4> m{item(MissionCommand::Waypoint, 400, 0, 30), fast, keep,
                               item(MissionCommand::Waypoint, 400, 400, 30)};
  ASSERT_TRUE(fc::check_mission(m).ok());
  fc::MissionController mc;
  ASSERT_TRUE(mc.load(m).ok());
  mc.update({0, 0}, 30.0F, 50.0F, 0.02F);  // take-off reached
  ASSERT_EQ(mc.current_index(), 0U);
  EXPECT_EQ(mc.cruise_airspeed(), 0.0F);
  mc.update({399, 0}, 30.0F, 50.0F, 0.02F);  // waypoint 0 reached: both DO items done at once
  EXPECT_EQ(mc.current_index(), 3U);
  EXPECT_EQ(mc.setpoints().current.ne, Eigen::Vector2f(400, 400));
  EXPECT_EQ(mc.setpoints().previous.ne, Eigen::Vector2f(400, 0));
  EXPECT_EQ(mc.cruise_airspeed(), 18.0F);
  ASSERT_TRUE(mc.load(m).ok());
  EXPECT_EQ(mc.cruise_airspeed(), 0.0F);
  // A landing needs a waypoint, not a DO item, before it.
  std::array<MissionItem, 3> land{item(MissionCommand::Waypoint, 400, 0, 30), fast,
                                  item(MissionCommand::Land, 800, 0, 0)};
  EXPECT_EQ(fc::check_mission(land).error, fc::MissionError::LandNoApproach);
  fast.speed_m_s = std::numeric_limits<float>::infinity();
  m[1] = fast;
  EXPECT_EQ(fc::check_mission(m).error, fc::MissionError::NotFinite);
}

MissionItem jump(std::uint16_t target, std::uint16_t repeat) {
  MissionItem it = item(MissionCommand::DoJump, 0, 0, 0);
  it.jump_target = target;
  it.jump_repeat = repeat;
  return it;
}

/// Flies the mission on its waypoints (each reached at once) and returns the item indices flown.
std::vector<std::size_t> flown_order(fc::MissionController& mc, std::span<const MissionItem> m,
                                     std::size_t max_steps) {
  std::vector<std::size_t> order;
  mc.update({0, 0}, 30.0F, 50.0F, 0.02F);  // take-off over home reached
  for (std::size_t step = 0; step < max_steps && !mc.finished(); ++step) {
    const std::size_t i = mc.current_index();
    order.push_back(i);
    mc.update({m[i].north_m, m[i].east_m}, m[i].alt_m, 50.0F, 0.02F);
  }
  return order;
}

// DO_JUMP (PX4 v1.10 Mission::read_mission_item): the jump is taken param2 times, so the loop is
// flown repeat + 1 times, then the mission goes on after the jump; each DO_JUMP counts its own
// jumps; a new mission starts with no jumps made.
TEST(MissionController, DoJumpRepeatsTheLoopThenGoesOn) {
  const std::array<MissionItem, 5> m{item(MissionCommand::Waypoint, 400, 0, 30),
                                     item(MissionCommand::Waypoint, 400, 400, 30), jump(0, 2),
                                     item(MissionCommand::Waypoint, 0, 400, 30),
                                     item(MissionCommand::Waypoint, 0, 0, 30)};
  ASSERT_TRUE(fc::check_mission(m).ok());
  fc::MissionController mc;
  ASSERT_TRUE(mc.load(m).ok());
  EXPECT_EQ(flown_order(mc, m, 20), (std::vector<std::size_t>{0, 1, 0, 1, 0, 1, 3, 4}));
  EXPECT_EQ(mc.jump_count(2), 2U);
  EXPECT_EQ(mc.jump_count(1), 0U);  // not a DO_JUMP
  EXPECT_FALSE(mc.jumps_gave_up());
  // The leg after a jump starts at the item flown last (1), not at the item before the target.
  ASSERT_TRUE(mc.load(m).ok());
  EXPECT_EQ(mc.jump_count(2), 0U);
  mc.update({0, 0}, 30.0F, 50.0F, 0.02F);
  mc.update({400, 0}, 30.0F, 50.0F, 0.02F);
  mc.update({400, 400}, 30.0F, 50.0F, 0.02F);
  EXPECT_EQ(mc.current_index(), 0U);
  EXPECT_EQ(mc.setpoints().previous.ne, Eigen::Vector2f(400, 400));
  EXPECT_EQ(mc.setpoints().current.ne, Eigen::Vector2f(400, 0));
  // Repeat 0: never jumps.
  std::array<MissionItem, 5> none = m;
  none[2] = jump(0, 0);
  ASSERT_TRUE(mc.load(none).ok());
  EXPECT_EQ(flown_order(mc, none, 20), (std::vector<std::size_t>{0, 1, 3, 4}));
}

// Nested loops: the inner DO_JUMP's count is not reset by the outer loop (PX4 keeps it in the
// item until the mission is uploaded again), so the inner loop repeats on the first pass only.
TEST(MissionController, NestedJumpsKeepTheirCounts) {
  const std::array<MissionItem, 5> m{item(MissionCommand::Waypoint, 400, 0, 30),
                                     item(MissionCommand::Waypoint, 400, 400, 30), jump(1, 1),
                                     jump(0, 1), item(MissionCommand::Waypoint, 0, 0, 30)};
  ASSERT_TRUE(fc::check_mission(m).ok());
  fc::MissionController mc;
  ASSERT_TRUE(mc.load(m).ok());
  EXPECT_EQ(flown_order(mc, m, 20), (std::vector<std::size_t>{0, 1, 1, 0, 1, 4}));
}

// A forward jump skips items; jumps that bounce between themselves with nothing flown between them
// end the mission after 10 jumps, as PX4 v1.10 gives up ("DO JUMP is cycling"), with a hold.
TEST(MissionController, ForwardJumpsAndJumpCyclesAsPx4) {
  const std::array<MissionItem, 4> skip{item(MissionCommand::Waypoint, 400, 0, 30), jump(3, 1),
                                        item(MissionCommand::Waypoint, 400, 400, 30),
                                        item(MissionCommand::Waypoint, 0, 0, 30)};
  fc::MissionController mc;
  ASSERT_TRUE(mc.load(skip).ok());
  EXPECT_EQ(flown_order(mc, skip, 20), (std::vector<std::size_t>{0, 3}));

  // 1 -> 3 -> 1 -> ... with repeats 20: item 2 lies between them but is never reached.
  const std::array<MissionItem, 5> cycle{item(MissionCommand::Waypoint, 400, 0, 30), jump(3, 20),
                                         item(MissionCommand::Waypoint, 400, 400, 30), jump(1, 20),
                                         item(MissionCommand::Waypoint, 0, 0, 30)};
  ASSERT_TRUE(fc::check_mission(cycle).ok());  // PX4 v1.10 accepts it too
  ASSERT_TRUE(mc.load(cycle).ok());
  EXPECT_EQ(flown_order(mc, cycle, 20), (std::vector<std::size_t>{0}));
  EXPECT_TRUE(mc.finished());
  EXPECT_TRUE(mc.jumps_gave_up());
  EXPECT_EQ(mc.phase(), MissionPhase::Hold);
  EXPECT_EQ(mc.setpoints().current.ne, Eigen::Vector2f(400, 0));  // the last setpoint
  EXPECT_EQ(mc.jump_count(1) + mc.jump_count(3), 10);             // the 11th jump gives up
}

// What the check refuses about DO_JUMP (PX4 v1.10 takes them all at upload and ends the mission in
// flight on a target out of range): a target out of the list, a jump to itself, a loop back over
// nothing that is flown, a jump onto NAV_LAND, a DO_JUMP right before NAV_LAND (no approach
// start), more than 32 DO_JUMPs.
TEST(MissionCheck, DoJumpRefusals) {
  std::array<MissionItem, 4> m{item(MissionCommand::Waypoint, 400, 0, 30),
                               item(MissionCommand::Waypoint, 400, 400, 30), jump(0, 1),
                               item(MissionCommand::Waypoint, 0, 0, 30)};
  EXPECT_TRUE(fc::check_mission(m).ok());
  m[2] = jump(4, 1);
  auto r = fc::check_mission(m);
  EXPECT_EQ(r.error, fc::MissionError::JumpTarget);
  EXPECT_EQ(r.index, 2U);
  m[2] = jump(2, 1);
  EXPECT_EQ(fc::check_mission(m).error, fc::MissionError::JumpLoop);
  MissionItem speed = item(MissionCommand::ChangeSpeed, 0, 0, 0);
  speed.speed_m_s = 16.0F;
  m[1] = speed;
  m[2] = jump(1, 1);  // back over a speed change only
  EXPECT_EQ(fc::check_mission(m).error, fc::MissionError::JumpLoop);
  m[2] = jump(0, 1);  // the loop holds waypoint 0
  EXPECT_TRUE(fc::check_mission(m).ok());

  std::array<MissionItem, 4> land{item(MissionCommand::Waypoint, 400, 0, 30), jump(3, 1),
                                  item(MissionCommand::Waypoint, 800, 0, 30),
                                  item(MissionCommand::Land, 1200, 0, 0)};
  land[2].alt_m = 30.0F;
  r = fc::check_mission(land);
  EXPECT_EQ(r.error, fc::MissionError::JumpToLand);
  EXPECT_EQ(r.index, 1U);
  std::array<MissionItem, 3> before_land{item(MissionCommand::Waypoint, 400, 0, 30), jump(0, 1),
                                         item(MissionCommand::Land, 800, 0, 0)};
  EXPECT_EQ(fc::check_mission(before_land).error, fc::MissionError::LandNoApproach);

  std::vector<MissionItem> many{item(MissionCommand::Waypoint, 400, 0, 30)};
  for (int k = 0; k < 33; ++k) many.push_back(jump(0, 1));
  r = fc::check_mission(many);
  EXPECT_EQ(r.error, fc::MissionError::TooManyJumps);
  EXPECT_EQ(r.index, 33U);
}

// NAV_TAKEOFF's param 1 (QGC writes 15 deg): the take-off's climbout pitch floor, checked within
// [0, FW_P_LIM_MAX]; an inserted take-off has none.
TEST(MissionController, TakeoffPitchFromTheItem) {
  std::array<MissionItem, 2> m{item(MissionCommand::Takeoff, 0, 0, 40),
                               item(MissionCommand::Waypoint, 400, 0, 30)};
  m[0].takeoff_pitch_rad = 15.0F * 0.017453292F;
  fc::MissionController mc;
  ASSERT_TRUE(mc.load(m).ok());
  EXPECT_FLOAT_EQ(mc.takeoff_pitch_min(), 15.0F * 0.017453292F);
  ASSERT_TRUE(mc.load(std::span<const MissionItem>(m).subspan(1)).ok());
  EXPECT_EQ(mc.takeoff_pitch_min(), 0.0F);
  m[0].takeoff_pitch_rad = 50.0F * 0.017453292F;  // above FW_P_LIM_MAX 45 deg
  EXPECT_EQ(fc::check_mission(m).error, fc::MissionError::BadPitch);
  m[0].takeoff_pitch_rad = -0.1F;
  EXPECT_EQ(fc::check_mission(m).error, fc::MissionError::BadPitch);
}

}  // namespace
