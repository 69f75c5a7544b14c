// SPDX-License-Identifier: MIT
#pragma once
#include <filesystem>
#include <span>

#include "shared/core/mission_item.hpp"
#include "sim/dtw/point2.hpp"
#include "sim/experiment/experiment_design.hpp"
#include "sim/experiment/flight_result.hpp"
#include "sim/plan/qgc_plan.hpp"

namespace sim::experiment {

/// The mission every flight of the design flies, and its horizontal polyline (for DTW).
struct ExperimentPlan {
  std::vector<fc::MissionItem> mission;
  std::vector<Point2> polyline;  ///< home, then every item (sim::mission_polyline)
  PlanHome home;       ///< the plan's home on the globe (the default home for a built-in mission)
  fc::Geofence fence;  ///< a .plan's geoFence (checked in flight as GF_ACTION says)
  fc::RallyPoints
      rally;  ///< a .plan's rallyPoints (kept and reported; RTL_TYPE 1 does not fly them)
};

/// Flies one flight of the ensemble in this process and writes, in `flights_dir`:
///   <id>.ulg   PX4 ULog with PX4 v1.10's topics (attitude, rates, setpoints, local, global and
///              GPS position around plan.home, status, airspeed, IMU, PWM outputs) and the
///              testbed's (normalised actuator commands, failure state, RCAC channels)
///   <id>.csv   the track: t_s, north_m, east_m, alt_m, failure_mask at design.track_rate_hz
///   <id>.json  the FlightResult, last, so its presence means the flight is complete.
/// Every file is written through a temporary name and renamed. Throws std::runtime_error naming
/// the problem (a parameter the controller sets is rejected, a file cannot be written).
FlightResult fly_flight(const ExperimentDesign& design, const FlightSpec& flight,
                        const ExperimentPlan& plan, const std::filesystem::path& flights_dir);

}  // namespace sim::experiment
