// SPDX-License-Identifier: MIT
// Closed loop: catapult launch, climb and a rectangular waypoint mission flown by the firmware's
// flight application.
#include <gtest/gtest.h>

#include "scenario_fixture.hpp"
#include "sim/sitl/missions.hpp"

namespace {

TEST(MissionFlight, CatapultLaunchClimbAndRectangleWithBoundedCrossTrack) {
  const auto mission = sim::sitl::rectangle_mission();  // 300 m x 200 m at 40 m
  auto app = scenario::flight_app(mission);
  sim::sitl::Scenario sc;
  sc.seed = 11;
  sc.duration_s = 200.0;
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), *app, mission);
  bool launched = false;
  double max_alt_after_climb = 0.0;
  while (run.step()) {
    launched = launched || run.truth().accel_frd.x() > 30.0;  // PX4's LAUN_CAT_A sees the catapult
    if (run.now_us() > 30'000'000)
      max_alt_after_climb = std::max(max_alt_after_climb, -run.truth().pos_ned.z());
  }
  const auto& s = run.summary();
  std::printf("mission: %s after %.1f s, %.0f m flown, max cross-track %.1f m\n",
              std::string(sim::sitl::to_string(s.end)).c_str(), s.duration_s, s.distance_m,
              s.max_cross_track_m);
  EXPECT_TRUE(launched);
  EXPECT_EQ(s.end, sim::sitl::FlightEnd::MissionFinished);
  EXPECT_FALSE(s.crashed);
  EXPECT_EQ(s.faults, 0U);
  EXPECT_GT(s.distance_m, 1000.0);  // the rectangle alone is 1000 m
  // Corners are cut inside the L1 switch distance (PX4: acceptance = max(NAV_ACC_RAD, L1)).
  EXPECT_LT(s.max_cross_track_m, 30.0);
  EXPECT_NEAR(max_alt_after_climb, 40.0, 5.0);
}

TEST(MissionFlight, HardImpactIsACrashNotANaN) {
  // Open loop, full down elevator from 30 m: the aircraft dives into the ground.
  fc::ActuatorCommands c{};
  c[fc::Actuator::Ele] = -1.0F;
  c[fc::Actuator::Thr] = 1.0F;
  scenario::FixedCommands dive(c);
  sim::sitl::Scenario sc = scenario::in_air(30.0, 15.0);
  sc.duration_s = 60.0;
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), dive, {});
  const auto s = run.run();
  EXPECT_EQ(s.end, sim::sitl::FlightEnd::Crash);
  EXPECT_TRUE(s.crashed);
  EXPECT_LT(s.duration_s, 20.0);
  EXPECT_TRUE(run.truth().pos_ned.allFinite());
}

}  // namespace
