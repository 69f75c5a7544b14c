// SPDX-License-Identifier: MIT
// Closed loop: PX4 v1.10's fixed-wing landing (NAV_LAND) flown by the firmware's flight
// application to touchdown on the flat simulated ground: the approach at the last waypoint's
// height, the landing slope (FW_LND_ANG 5 deg), the flare (FW_LND_FLALT 3 m) and touchdown.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "scenario_fixture.hpp"

namespace {

TEST(LandingFlight, ApproachSlopeFlareAndTouchdownNearTheLandingPoint) {
  // In the air at 30 m heading north; a waypoint 200 m north at 30 m, then NAV_LAND 600 m north.
  // The waypoint is 400 m from the landing point, under the slope there (34.6 m), as PX4's
  // feasibility check wants.
  std::vector<fc::MissionItem> mission(2);
  mission[0].command = fc::MissionCommand::Waypoint;
  mission[0].north_m = 200.0F;
  mission[0].alt_m = 30.0F;
  mission[1].command = fc::MissionCommand::Land;
  mission[1].north_m = 600.0F;
  mission[1].alt_m = 0.0F;
  auto app = scenario::flight_app(mission, /*in_air=*/true);
  sim::sitl::Scenario sc = scenario::in_air(30.0, 15.0);
  sc.duration_s = 150.0;
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), *app, mission);
  bool on_slope = false;
  bool flared = false;
  double max_alt_after_wp = 0.0;
  while (run.step()) {
    const fc::PositionControlStatus p = app->app().position_status();
    on_slope = on_slope || p.land_on_slope;
    flared = flared || p.land_flaring;
    if (p.mission_index == 1)
      max_alt_after_wp = std::max(max_alt_after_wp, -run.truth().pos_ned.z());
  }
  const auto& s = run.summary();
  const auto& t = run.truth();
  const double sink = t.vel_ned.z();
  const double ground_speed = t.vel_ned.head<2>().norm();
  std::printf(
      "landing: %s after %.1f s at %.1f m north, %.1f m east (landing point 600, 0); sink %.2f "
      "m/s, ground speed %.1f m/s, airspeed %.1f m/s\n",
      std::string(sim::sitl::to_string(s.end)).c_str(), s.duration_s, t.pos_ned.x(), t.pos_ned.y(),
      sink, ground_speed, t.airspeed_ias);
  std::printf("landing: ground contact %.1f m/s over the ground, sinking %.2f m/s, bank %.1f deg\n",
              s.contact_ground_speed_m_s, s.contact_sink_m_s, s.contact_bank_deg);
  EXPECT_EQ(s.end, sim::sitl::FlightEnd::Touchdown);
  EXPECT_FALSE(s.crashed);
  EXPECT_EQ(s.faults, 0U);
  EXPECT_TRUE(on_slope);
  EXPECT_TRUE(flared);
  EXPECT_LT(max_alt_after_wp, 35.0);  // no climb on the approach
  // The flare curve meets the ground at the landing point; PX4 lands around it, not on it.
  EXPECT_NEAR(t.pos_ned.x(), 600.0, 60.0);
  EXPECT_NEAR(t.pos_ned.y(), 0.0, 10.0);
  // The flare's gradient at the ground is HVIRT / c = 0.067: ~0.9 m/s at 13 m/s.
  EXPECT_GT(sink, 0.0);
  EXPECT_LT(sink, 1.5);
  EXPECT_LT(t.airspeed_ias, 16.0);
}

}  // namespace
