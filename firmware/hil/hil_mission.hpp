// SPDX-License-Identifier: MIT
#pragma once
#include <array>

#include "shared/core/mission_item.hpp"

namespace fw {

/// The mission the HIL images fly unless a ground station uploads one before the flight: take-off
/// to 30 m, out 200 m north, 150 m east, back south 150 m; about 50 s at 15 m/s. `fwsim hil` and
/// the HIL tests fly the same items in SITL for comparison.
inline constexpr std::array<fc::MissionItem, 4> kHilMission{{
    {fc::MissionCommand::Takeoff, 0.0F, 0.0F, 30.0F},
    {fc::MissionCommand::Waypoint, 200.0F, 0.0F, 30.0F},
    {fc::MissionCommand::Waypoint, 200.0F, 150.0F, 30.0F},
    {fc::MissionCommand::Waypoint, 50.0F, 150.0F, 30.0F},
}};

}  // namespace fw
