// SPDX-License-Identifier: MIT
#pragma once
#include <string_view>
#include <vector>

#include "shared/core/mission_item.hpp"

namespace sim::sitl {

/// Take-off to `alt_m`, then a clockwise rectangle of `north_m` x `east_m` whose south-west corner
/// is 250 m north of home (past the climb-out), flown back to that corner.
std::vector<fc::MissionItem> rectangle_mission(float north_m = 300.0F, float east_m = 200.0F,
                                               float alt_m = 40.0F, int laps = 1);

/// Missions by name for the command line: "rect", "square", "line", "rect10" (eight laps of
/// "rect", about ten minutes: the benchmark). Empty = unknown name.
std::vector<fc::MissionItem> mission_by_name(std::string_view name);

}  // namespace sim::sitl
