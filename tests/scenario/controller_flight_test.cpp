// SPDX-License-Identifier: MIT
// Closed loop with each controller of the paper's design (PX4 PID, RCAC alpha = 1, RCAC alpha =
// 0.5), clean and under the Markov failure stream: the flight application on the ODE airframe.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include "scenario_fixture.hpp"
#include "shared/plan/hilbert_mission.hpp"
#include "sim/sitl/missions.hpp"

namespace {

struct Controller {
  const char* name;
  bool rcac;
  float alpha;
};
constexpr std::array<Controller, 3> kControllers{
    {{"PX4 PID", false, 1.0F}, {"RCAC alpha=1", true, 1.0F}, {"RCAC alpha=0.5", true, 0.5F}}};

fc::ParamStore params_for(const Controller& c, std::uint32_t failure_seed) {
  fc::ParamStore p{fw::kParamTable};
  EXPECT_EQ(p.set_all(sim::sitl::sitl_param_overrides()).error, fc::ParamError::None);
  EXPECT_EQ(p.set("FW_RCAC_EN", c.rcac ? 1.0F : 0.0F), fc::ParamError::None);
  for (const char* ch : {"PR", "RR", "YR"}) {  // alpha exists on the rate loops only
    EXPECT_EQ(p.set(std::string("FW_RCAC_") + ch + "_ALF", c.alpha), fc::ParamError::None);
  }
  EXPECT_EQ(p.set("FW_AF_SEED", static_cast<float>(failure_seed)), fc::ParamError::None);
  return p;
}

struct Flight {
  sim::sitl::FlightSummary summary;
  std::uint8_t failed_ever = 0;      ///< OR of every failure mask seen
  std::uint32_t transitions = 0;     ///< ticks on which the chain changed state
  std::vector<std::uint8_t> states;  ///< failure state at every chain step time (1 s)
};

Flight fly(const Controller& c, std::span<const fc::MissionItem> mission, std::uint64_t seed,
           double duration_s, bool failures) {
  const fc::ParamStore params = params_for(c, static_cast<std::uint32_t>(seed));
  sim::sitl::FlightAppAutopilot app(params, mission);
  sim::sitl::Scenario sc;
  sc.seed = seed;
  sc.duration_s = duration_s;
  if (failures) sc.failure_switch.push_back({60'000'000, ~0ULL});  // on after the climb
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), app, mission);
  Flight f;
  while (run.step()) {
    const fw::FlightStatus& s = app.app().status();
    f.failed_ever |= s.failure_mask;
    if (s.failure_event) ++f.transitions;
    if (s.time_us % 1'000'000 == 0) f.states.push_back(s.failure_state);
  }
  f.summary = run.summary();
  std::printf(
      "%-15s seed %llu %s: %s after %.0f s, %.0f m, max cross-track %.1f m, failed mask %02x\n",
      c.name, static_cast<unsigned long long>(seed), failures ? "failure" : "clean  ",
      std::string(sim::sitl::to_string(f.summary.end)).c_str(), f.summary.duration_s,
      f.summary.distance_m, f.summary.max_cross_track_m, f.failed_ever);
  return f;
}

TEST(ControllerFlight, EachControllerFliesTheRectangleCleanWithoutCrashing) {
  const auto mission = sim::sitl::rectangle_mission();
  for (const Controller& c : kControllers) {
    const Flight f = fly(c, mission, 11, 200.0, false);
    EXPECT_EQ(f.summary.end, sim::sitl::FlightEnd::MissionFinished) << c.name;
    EXPECT_FALSE(f.summary.crashed) << c.name;
    EXPECT_LT(f.summary.max_cross_track_m, 40.0) << c.name;
    EXPECT_EQ(f.failed_ever, 0) << c.name;
  }
}

TEST(ControllerFlight, SameFailureSequenceForEveryControllerAndEveryActuatorFails) {
  // Five minutes under the failure stream on the rectangle (flown in laps): the chain steps ~120
  // times (0.5 Hz), which visits every single-actuator state (each has stationary weight > 2%).
  const auto mission = sim::sitl::mission_by_name("rect10");
  std::vector<std::vector<std::uint8_t>> sequences;
  for (const Controller& c : kControllers) {
    const Flight f = fly(c, mission, 3, 300.0, true);
    EXPECT_FALSE(f.summary.crashed) << c.name << " crashed at " << f.summary.duration_s << " s";
    EXPECT_EQ(f.failed_ever, 0x1F) << c.name << ": not every actuator failed";
    EXPECT_GT(f.transitions, 50U) << c.name;
    sequences.push_back(f.states);
  }
  // The chain re-seeds at switch-on, so the sequence depends only on the seed and the time since
  // switch-on: identical for all controllers over the time they all flew.
  const std::size_t n = std::min({sequences[0].size(), sequences[1].size(), sequences[2].size()});
  ASSERT_GT(n, 200U);
  for (std::size_t k = 0; k < n; ++k) {
    EXPECT_EQ(sequences[0][k], sequences[1][k]) << "second " << k;
    EXPECT_EQ(sequences[0][k], sequences[2][k]) << "second " << k;
  }
}

TEST(ControllerFlight, EachControllerFliesTheDefaultHilbertMissionClean) {
  std::array<fc::MissionItem, fc::kHilbertMissionSize> items{};
  const auto built = fc::build_hilbert_mission(fc::HilbertPlanConfig{}, items);
  ASSERT_EQ(built.error, fc::HilbertPlanError::None);
  const std::span<const fc::MissionItem> mission(items.data(), built.count);
  for (const Controller& c : kControllers) {
    const Flight f = fly(c, mission, 1, 4000.0, false);
    EXPECT_EQ(f.summary.end, sim::sitl::FlightEnd::MissionFinished) << c.name;
    EXPECT_FALSE(f.summary.crashed) << c.name;
  }
}

}  // namespace
