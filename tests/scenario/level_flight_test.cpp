// SPDX-License-Identifier: MIT
// Closed loop, the firmware's flight application on the ODE airframe: trimmed level flight and a
// coordinated 30-degree bank turn.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "scenario_fixture.hpp"
#include "sim/sitl/basic_autopilot.hpp"

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(LevelFlight, TrimHoldsAltitudeWithin2mAndAirspeedWithin1mps) {
  // A waypoint 5 km ahead at the start altitude: straight and level at FW_AIRSPD_TRIM (15 m/s).
  const std::array<fc::MissionItem, 1> mission{
      {{fc::MissionCommand::Waypoint, 5000.0F, 0.0F, 50.0F}}};
  auto app = scenario::flight_app(mission, true);
  sim::sitl::Scenario sc = scenario::in_air(50.0, 15.0);
  sc.duration_s = 90.0;
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), *app, mission);
  double alt_err = 0.0, speed_err = 0.0;
  while (run.step()) {
    if (run.now_us() < 30'000'000) continue;  // 30 s to settle from the initial condition
    alt_err = std::max(alt_err, std::abs(-run.truth().pos_ned.z() - 50.0));
    speed_err = std::max(speed_err, std::abs(run.truth().airspeed_tas - 15.0));
  }
  EXPECT_EQ(run.summary().end, sim::sitl::FlightEnd::DurationElapsed);
  EXPECT_LE(alt_err, 2.0);
  EXPECT_LE(speed_err, 1.0);
  std::printf("level flight over 60 s: max |alt error| %.3f m, max |airspeed error| %.3f m/s\n",
              alt_err, speed_err);
}

TEST(LevelFlight, CoordinatedThirtyDegreeTurnHoldsAltitudeWithin5m) {
  // A loiter of radius R = V^2 / (g tan 30 deg) = 15^2 / (9.81 * 0.5774) = 39.7 m needs a
  // 30-degree bank at 15 m/s.
  std::array<fc::MissionItem, 1> mission{
      {{fc::MissionCommand::LoiterUnlimited, 0.0F, 100.0F, 50.0F}}};
  mission[0].loiter_radius_m = 40.0F;
  auto app = scenario::flight_app(mission, true);
  sim::sitl::Scenario sc = scenario::in_air(50.0, 15.0);
  sc.duration_s = 120.0;
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), *app, mission);
  double alt_err = 0.0, roll_sum = 0.0, beta_max = 0.0;
  int n = 0;
  while (run.step()) {
    if (run.now_us() < 60'000'000) continue;  // on the circle
    alt_err = std::max(alt_err, std::abs(-run.truth().pos_ned.z() - 50.0));
    roll_sum += scenario::roll_of(run.truth().q_nb);
    beta_max = std::max(beta_max, std::abs(run.truth().beta_rad));
    ++n;
  }
  const double mean_roll = roll_sum / n;
  std::printf("loiter: mean bank %.2f deg, max |alt error| %.3f m, max |sideslip| %.2f deg\n",
              mean_roll / kDeg, alt_err, beta_max / kDeg);
  EXPECT_NEAR(std::abs(mean_roll) / kDeg, 30.0, 5.0);
  EXPECT_LE(alt_err, 5.0);
  EXPECT_LE(beta_max, 5.0 * kDeg) << "coordinated: little sideslip";
}

TEST(LevelFlight, HeldThirtyDegreeBankWithTheReferenceAutopilot) {
  // Physics-level check of a coordinated turn at exactly 30 degrees: bank held by the sim's small
  // reference autopilot, altitude held by pitch.
  const std::array<fc::MissionItem, 1> mission{
      {{fc::MissionCommand::Waypoint, 5000.0F, 0.0F, 50.0F}}};
  sim::sitl::BasicAutopilot ap(mission);
  ap.start_airborne();
  ap.set_bank_override(static_cast<float>(30.0 * kDeg));
  ap.set_altitude_override(50.0F);
  sim::sitl::Scenario sc = scenario::in_air(50.0, 15.0);
  sc.duration_s = 80.0;
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), ap, mission);
  double alt_err = 0.0, roll_err = 0.0;
  while (run.step()) {
    if (run.now_us() < 20'000'000) continue;
    alt_err = std::max(alt_err, std::abs(-run.truth().pos_ned.z() - 50.0));
    roll_err = std::max(roll_err, std::abs(scenario::roll_of(run.truth().q_nb) - 30.0 * kDeg));
  }
  EXPECT_LE(alt_err, 5.0);
  EXPECT_LE(roll_err, 3.0 * kDeg);
}

}  // namespace
