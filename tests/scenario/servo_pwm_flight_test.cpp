// SPDX-License-Identifier: MIT
// The board's PWM stage in closed loop: the rectangle flown with the servos on the AUX pulses
// (Scenario::servo_pwm, SITL's default, here the flight application's own PWM_AUX_*
// configuration) and flown with the commands directly (the opt-out) stay together: the 1 us
// quantisation of the pulses (2/1000 of a surface's travel) does not change the flight.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "scenario_fixture.hpp"
#include "sim/sitl/missions.hpp"

namespace {

struct Flown {
  std::vector<Eigen::Vector3d> track;  ///< one point per control tick
  sim::sitl::FlightSummary summary;
};

Flown fly(bool through_pwm) {
  const auto mission = sim::sitl::rectangle_mission();
  auto app = scenario::flight_app(mission);
  sim::sitl::Scenario sc;
  sc.sensor_noise = false;
  sc.duration_s = 40.0;
  if (through_pwm) {
    sc.servo_pwm = app->app().config().pwm;
  } else {
    sc.servo_pwm.reset();  // the direct path: what the PWM stage is compared with
  }
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), *app, mission);
  Flown f;
  while (run.step()) f.track.push_back(run.truth().pos_ned);
  f.summary = run.summary();
  return f;
}

TEST(ServoPwmFlight, PwmPathFliesTheDirectPathsTrack) {
  const Flown direct = fly(false);
  const Flown pwm = fly(true);
  ASSERT_EQ(direct.track.size(), pwm.track.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < direct.track.size(); ++i)
    worst = std::max(worst, (direct.track[i] - pwm.track[i]).norm());
  RecordProperty("max_track_difference_m", std::to_string(worst));
  std::printf("servo PWM path vs direct: max track difference %.3f m over %zu ticks\n", worst,
              direct.track.size());
  EXPECT_NE(worst, 0.0) << "the PWM path must really be flown (quantised servos)";
  EXPECT_LT(worst, 0.5);  // measured 0.040 m
  EXPECT_EQ(pwm.summary.end, direct.summary.end);
  EXPECT_EQ(pwm.summary.mission_index, direct.summary.mission_index);
  EXPECT_GT(pwm.summary.max_alt_m, 20.0) << "it really flew";
}

}  // namespace
