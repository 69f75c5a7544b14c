// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace sim::sitl {

enum class FlightEnd : std::uint8_t {
  DurationElapsed,  ///< the scenario's duration ran out
  MissionFinished,  ///< the autopilot reports the mission done
  Touchdown,        ///< gentle ground contact after being airborne
  Crash,            ///< hard ground contact (speed or attitude) after being airborne
  Fault,            ///< the physics state became non-finite
};

constexpr std::string_view to_string(FlightEnd e) {
  switch (e) {
    case FlightEnd::DurationElapsed:
      return "duration elapsed";
    case FlightEnd::MissionFinished:
      return "mission finished";
    case FlightEnd::Touchdown:
      return "touchdown";
    case FlightEnd::Crash:
      return "crash";
    case FlightEnd::Fault:
      return "fault (non-finite state)";
  }
  return "?";
}

/// What `fwsim fly` prints after a flight.
struct FlightSummary {
  FlightEnd end = FlightEnd::DurationElapsed;
  double duration_s = 0.0;  ///< simulated
  double distance_m = 0.0;  ///< flown over the ground (3-D path length)
  double max_cross_track_m =
      0.0;  ///< from the planned path (launch point, waypoints), after take-off
  double max_alt_m = 0.0;
  std::size_t mission_index = 0;
  bool mission_finished = false;
  bool crashed = false;
  std::uint32_t faults = 0;  ///< non-finite physics states (the flight ends at the first)
  /// At the ground contact that ended the flight (touchdown or crash), else 0.
  double contact_ground_speed_m_s = 0.0;
  double contact_sink_m_s = 0.0;
  double contact_bank_deg = 0.0;
  std::uint64_t physics_steps = 0;
  std::uint64_t control_ticks = 0;
};

}  // namespace sim::sitl
