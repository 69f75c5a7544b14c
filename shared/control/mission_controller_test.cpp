// SPDX-License-Identifier: MIT
// Navigator rules (reference/px4-v1.10.md section 2, fixed-wing defaults): waypoint reached when
// horizontal distance <= max(item radius or NAV_ACC_RAD 10, L1 switch distance) and altitude error
// <= NAV_FW_ALT_RAD 10; loiter items reached within 1.2 R; MIS_TAKEOFF_ALT 25 m is the take-off
// floor; RTL climbs to RTL_RETURN_ALT 60, returns, loiters down to RTL_DESCEND_ALT 30.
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
  auto r = fc::check_mission(m);
  EXPECT_EQ(r.error, fc::MissionError::UnsupportedCommand);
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
  EXPECT_FLOAT_EQ(mc.setpoints().previous.ne.x(), 80.0F);  // line starts where the climb ended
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
  mc.update(V2(0, 0), 30.0F, 30.0F, 0.1F);
  EXPECT_EQ(mc.current_index(), 1U);  // the explicit take-off was item 0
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
  fc::MissionController mc;
  ASSERT_TRUE(mc.load(m).ok());
  mc.update(V2(0, 0), 40.0F, 30.0F, 0.1F);
  mc.update(V2(290, 0), 40.0F, 30.0F, 0.1F);
  // 40 m < RTL_RETURN_ALT 60 - 10: climb in circles where the RTL began.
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

TEST(MissionController, RtlAboveReturnAltitudeKeepsItsHeight) {
  fc::MissionController mc;
  mc.update(V2(0, 0), 30.0F, 30.0F, 0.1F);  // empty mission: take-off done
  mc.command_rtl(V2(500, 0), 90.0F);
  EXPECT_EQ(mc.phase(), MissionPhase::RtlReturn);
  EXPECT_FLOAT_EQ(mc.setpoints().current.alt_m, 90.0F);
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
