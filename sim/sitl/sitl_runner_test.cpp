// SPDX-License-Identifier: MIT
#include "sim/sitl/sitl_runner.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "sim/sitl/basic_autopilot.hpp"
#include "sim/sitl/missions.hpp"

namespace {

/// Records what the runner hands the flight application; commands neutral, motor off.
class Recorder final : public sim::sitl::Autopilot {
 public:
  fc::ActuatorCommands tick(std::uint64_t now_us, const fc::VehicleState& s,
                            const hal::RcFrame& rc) override {
    times.push_back(now_us);
    state_times.push_back(s.time_us);
    ch8.push_back(rc.pulse_us[7]);
    ch6.push_back(rc.pulse_us[5]);
    accel_x.push_back(s.accel_b.x());
    return {};
  }
  sim::sitl::AutopilotStatus status() const override { return {}; }
  std::vector<std::uint64_t> times, state_times;
  std::vector<std::uint16_t> ch8;
  std::vector<std::uint16_t> ch6;
  std::vector<float> accel_x;
};

TEST(SitlRunner, ControlTicksEveryFourPhysicsStepsOnTheSimClock) {
  Recorder r;
  sim::sitl::Scenario sc;
  sc.duration_s = 0.1;
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), r, {});
  const auto s = run.run();
  ASSERT_EQ(r.times.size(), 25U);  // 0.1 s at 250 Hz
  for (std::size_t i = 0; i < r.times.size(); ++i) {
    EXPECT_EQ(r.times[i], 4000U * i);
    EXPECT_EQ(r.state_times[i], r.times[i]) << "the state is valid at the tick time";
  }
  EXPECT_EQ(s.physics_steps, 100U);
  EXPECT_EQ(run.now_us(), 100'000U);
  EXPECT_EQ(s.end, sim::sitl::FlightEnd::DurationElapsed);
}

TEST(SitlRunner, PhysicsRateAndDividerAreConfigurable) {
  Recorder r;
  sim::sitl::Scenario sc;
  sc.duration_s = 0.1;
  sc.physics_rate_hz = 2000;
  sc.control_divider = 10;  // 200 Hz control
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), r, {});
  const auto s = run.run();
  EXPECT_EQ(s.physics_steps, 200U);
  EXPECT_EQ(r.times.size(), 20U);
  EXPECT_EQ(r.times[1], 5000U);
}

TEST(SitlRunner, FailureSwitchDrivesRcChannel8) {
  Recorder r;
  sim::sitl::Scenario sc;
  sc.duration_s = 0.2;
  sc.failure_switch = {{40'000, 80'000}};
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), r, {});
  run.run();
  for (std::size_t i = 0; i < r.times.size(); ++i) {
    const bool on = r.times[i] >= 40'000 && r.times[i] < 80'000;
    EXPECT_EQ(r.ch8[i], on ? 2000 : 1000) << r.times[i];
  }
}

TEST(SitlRunner, FailureSwitchOnTheScenarioChannel) {
  Recorder r;
  sim::sitl::Scenario sc;
  sc.duration_s = 0.1;
  sc.failure_switch = {{40'000, 80'000}};
  sc.failure_switch_channel = 6;  // FW_AF_RC_CHAN = 6
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), r, {});
  run.run();
  ASSERT_FALSE(r.ch6.empty());
  for (std::size_t i = 0; i < r.times.size(); ++i) {
    const bool on = r.times[i] >= 40'000 && r.times[i] < 80'000;
    EXPECT_EQ(r.ch6[i], on ? 2000 : 1000) << r.times[i];
    EXPECT_EQ(r.ch8[i], 1500) << "channel 8 is not the switch";
  }
}

TEST(SitlRunner, CatapultIsSeenOnTheBodyXAccelerometer) {
  Recorder r;
  sim::sitl::Scenario sc;
  sc.duration_s = 2.0;
  sc.launch_time_s = 1.0;
  sc.catapult_accel_m_s2 = 40.0;
  sc.catapult_duration_s = 0.3;
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), r, {});
  run.run();
  float before = 0.0F, during = 0.0F;
  for (std::size_t i = 0; i < r.times.size(); ++i) {
    if (r.times[i] > 100'000 && r.times[i] < 1'000'000) before = std::max(before, r.accel_x[i]);
    if (r.times[i] > 1'050'000 && r.times[i] < 1'250'000) during = std::max(during, r.accel_x[i]);
  }
  EXPECT_LT(before, 1.0F);
  // 40 m/s^2 of push, less ground friction (mu 0.1 * g) and a little drag.
  EXPECT_GT(during, 35.0F);
}

TEST(SitlRunner, BadScenarioIsRejectedByName) {
  Recorder r;
  sim::sitl::Scenario sc;
  sc.physics_rate_hz = 999;
  try {
    sim::sitl::SitlRunner run(sc, sim::default_airframe(), r, {});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("physics_rate_hz"), std::string::npos) << e.what();
  }
  sc = {};
  sc.turbulence_w20_m_s = -1.0;
  EXPECT_THROW(sim::sitl::SitlRunner(sc, sim::default_airframe(), r, {}), std::invalid_argument);
}

TEST(SitlRunner, ReferenceAutopilotFliesTheRectangle) {
  const auto mission = sim::sitl::rectangle_mission();
  sim::sitl::BasicAutopilot ap(mission);
  sim::sitl::Scenario sc;
  sc.duration_s = 200.0;
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), ap, mission);
  const auto s = run.run();
  EXPECT_EQ(s.end, sim::sitl::FlightEnd::MissionFinished);
  EXPECT_LT(s.max_cross_track_m, 60.0);
}

}  // namespace
