// SPDX-License-Identifier: MIT
#include "sim/report/timeline_figure.hpp"

#include <gtest/gtest.h>

#include <cstddef>
#include <string>
#include <vector>

#include "shared/failure/failure_component.hpp"
#include "sim/report/svg_plot.hpp"

namespace r = sim::report;

namespace {

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

std::vector<std::string> names(const std::vector<r::TimelineLane>& lanes) {
  std::vector<std::string> out;
  for (const r::TimelineLane& l : lanes) out.push_back(l.name);
  return out;
}

}  // namespace

TEST(ComponentLanes, EveryActuatorThenTheSensorsThatFailed) {
  const std::vector<std::string> actuators{"AIL_L", "AIL_R", "ELE", "THR", "RUD"};
  ASSERT_EQ(fc::kActuatorCount, actuators.size());
  for (std::size_t i = 0; i < actuators.size(); ++i) ASSERT_EQ(fc::component_name(i), actuators[i]);
  // Actuator-only runs: the same five lanes whichever actuators failed (the figure as before).
  EXPECT_EQ(names(r::component_lanes(0)), actuators);
  EXPECT_EQ(names(r::component_lanes(fc::kActuatorComponents)), actuators);
  const auto lanes = r::component_lanes(static_cast<std::uint16_t>(
      fc::bit_of_sensor(fc::Sensor::Gps) | fc::bit_of_sensor(fc::Sensor::Accel) | 0x01U));
  std::vector<std::string> joint = actuators;
  joint.insert(joint.end(), {"GPS", "ACC"});
  EXPECT_EQ(names(lanes), joint);
  EXPECT_EQ(lanes[5].bit, 5U);
  EXPECT_EQ(lanes[6].bit, 10U);
}

TEST(TimelineFigure, DrawsASensorLaneWhileTheSensorIsFailed) {
  const std::uint16_t gps = fc::bit_of_sensor(fc::Sensor::Gps);
  const auto lanes = r::component_lanes(gps);
  ASSERT_EQ(lanes.size(), 6U);
  const std::string colour = "fill=\"" + std::string(r::palette(5)) + "\"";
  // Seed 1: GPS lost from 50 to 80 s with the left aileron failed from 60 s.
  const std::vector<r::TimelineRow> rows{
      {"seed 1",
       40.0,
       120.0,
       {{50.0, 60.0, gps}, {60.0, 80.0, static_cast<std::uint16_t>(gps | 0x01U)}}}};
  const std::string svg = r::timeline_figure(rows, lanes, 120.0);
  EXPECT_EQ(count(svg, ">GPS</text>"), 1U) << "the sensor lane is labelled";
  EXPECT_EQ(count(svg, ">GPS failed</text>"), 1U) << "and in the legend";
  EXPECT_EQ(count(svg, colour), 3U) << "two spans of the GPS lane and its legend swatch";
  // The same seed with only the aileron failed: the GPS lane stays empty.
  const std::vector<r::TimelineRow> actuator_only{{"seed 1", 40.0, 120.0, {{60.0, 80.0, 0x01U}}}};
  EXPECT_EQ(count(r::timeline_figure(actuator_only, lanes, 120.0), colour), 1U);
}
