// SPDX-License-Identifier: MIT
#include "sim/sitl/missions.hpp"

namespace sim::sitl {

// The climb-out covers about 200 m; the rectangle starts beyond it.
constexpr float kLeadIn = 250.0F;

std::vector<fc::MissionItem> rectangle_mission(float north_m, float east_m, float alt_m, int laps) {
  using fc::MissionCommand;
  auto wp = [alt_m](float n, float e) {
    return fc::MissionItem{MissionCommand::Waypoint, n, e, alt_m};
  };
  std::vector<fc::MissionItem> m{fc::MissionItem{MissionCommand::Takeoff, 0.0F, 0.0F, alt_m},
                                 wp(kLeadIn, 0.0F)};
  for (int lap = 0; lap < laps; ++lap) {
    m.push_back(wp(kLeadIn + north_m, 0.0F));
    m.push_back(wp(kLeadIn + north_m, east_m));
    m.push_back(wp(kLeadIn, east_m));
    m.push_back(wp(kLeadIn, 0.0F));
  }
  return m;
}

std::vector<fc::MissionItem> mission_by_name(std::string_view name) {
  if (name == "rect") return rectangle_mission();
  if (name == "rect10") return rectangle_mission(300.0F, 200.0F, 40.0F, 8);
  if (name == "square") return rectangle_mission(250.0F, 250.0F, 40.0F);
  if (name == "line") {
    return {fc::MissionItem{fc::MissionCommand::Takeoff, 0.0F, 0.0F, 40.0F},
            fc::MissionItem{fc::MissionCommand::Waypoint, kLeadIn, 0.0F, 40.0F},
            fc::MissionItem{fc::MissionCommand::Waypoint, 1000.0F, 0.0F, 40.0F}};
  }
  return {};
}

}  // namespace sim::sitl
