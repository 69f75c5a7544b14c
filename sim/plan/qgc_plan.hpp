// SPDX-License-Identifier: MIT
#pragma once
#include <nlohmann/json.hpp>

#include <cstddef>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "shared/control/mission_controller.hpp"
#include "shared/core/mission_item.hpp"
#include "shared/plan/geofence.hpp"

namespace sim {

// QGroundControl .plan files (JSON, QGC's "Plan" file format version 1, mission format version 2).
//
// Read: every SimpleItem with a command fc::MissionCommand knows (MAV_CMD_NAV_WAYPOINT 16,
// LOITER_UNLIM 17, LOITER_TIME 19, RETURN_TO_LAUNCH 20, LAND 21, TAKEOFF 22 with params[0] its
// climbout pitch in degrees, DO_JUMP 177 with params[0] the target's doJumpId and params[1] the
// repeat count, DO_CHANGE_SPEED 178 with params[1] the airspeed); params[4..6] are latitude,
// longitude and altitude. QGC's older item formats are read as QGC converts them: params[4] plus
// coordinate [lat, lon, alt], and type "missionItem" with param1..param4 plus coordinate.
// Frames: 3 and 6 (GLOBAL_RELATIVE_ALT[_INT]: altitude above home, what QGC writes), 0 and 5
// (GLOBAL[_INT]: altitude above mean sea level, home's AMSL altitude is subtracted), 10 and 11
// (terrain: the simulated ground is flat at home's height, so as 3); DO items and
// RETURN_TO_LAUNCH ignore their frame and position (QGC writes them with frame 2). TAKEOFF with no
// position (null or 0, 0) takes off above home. globalPlanAltitudeMode (QGC's editor mode, 0..4)
// is checked and kept; the items' frames decide their heights. A plan is then checked with
// fc::check_mission (what the flight refuses is refused here, with the item's index), and
// NAV_LOITER_TURNS is refused as PX4 v1.10 refuses it at upload. ComplexItems (surveys, corridor
// scans) and other commands are rejected: convert them to waypoints in QGC. Positions are
// projected to metres around the planned home with PX4's azimuthal-equidistant projection
// (map_projection.hpp); items farther than kMaxPlanRadiusM from home are rejected.
// geoFence (version 2): polygons [{inclusion, polygon: [[lat, lon], ...]}] and circles
// [{inclusion, circle: {center: [lat, lon], radius}}], into an fc::Geofence (at least 3 vertices,
// a radius > 0, at most fc::kMaxFenceItems items as PX4 keeps); rallyPoints (version 2): points
// [[lat, lon, alt above home]], at most fc::kMaxRallyPoints. Both may be absent (empty).
//
// Write: fileType "Plan", version 1, groundStation "fwsim", mission version 2, firmwareType 12
// (PX4), vehicleType 1 (fixed wing), cruiseSpeed, hoverSpeed, plannedHomePosition [lat, lon, alt
// AMSL], globalPlanAltitudeMode, SimpleItems in frame 3 (RTL and DO items in frame 2) with
// doJumpId = index + 1, the geoFence (polygons, then circles) and the rallyPoints.

/// Home of a plan: QGC's plannedHomePosition.
struct PlanHome {
  double lat_deg = 42.359623;  ///< the paper's SITL home (MIT)
  double lon_deg = -71.089067;
  double alt_amsl_m = 50.0;
};

/// A mission in the local frame of its home, with the plan's speeds.
struct LocalPlan {
  PlanHome home;
  double cruise_speed_m_s = 15.0;
  double hover_speed_m_s = 5.0;
  /// QGC's globalPlanAltitudeMode (1: relative to home, what the writer's frame 3 items are)
  int altitude_mode = 1;
  std::vector<fc::MissionItem> items;
  fc::Geofence fence;     ///< geoFence, m from home
  fc::RallyPoints rally;  ///< rallyPoints, m from home (read and kept, not flown)
};

inline constexpr double kMaxPlanRadiusM = 100000.0;

/// A plan that cannot be flown: the message names the item (mission.items[k]) and the field.
class PlanFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Which flight check the reader runs on the items (fc::check_mission). A landing is checked
/// against the FW_LND_* values of the flight, so a caller that flies other values than PX4 v1.10's
/// defaults (a design condition, `fwsim fly --param`) checks the items itself with its own
/// settings, naming the items with mission_check_message().
enum class PlanCheck {
  Defaults,  ///< fc::check_mission with PX4 v1.10's defaults (`fwsim plan show`)
  Caller,    ///< only the file's own rules; the caller runs fc::check_mission with its settings
};

/// Validates and converts; throws PlanFileError.
LocalPlan plan_from_json(const nlohmann::json& doc, PlanCheck check = PlanCheck::Defaults);
/// Reads a .plan file; PlanFileError messages start with the file name.
LocalPlan read_plan_file(const std::filesystem::path& path, PlanCheck check = PlanCheck::Defaults);

/// The reader's message for a failed flight check: "mission.items[k] (NAV_LAND): reason" (one item
/// of the file is one mission item, so k names the file's item).
std::string mission_check_message(std::span<const fc::MissionItem> items,
                                  const fc::MissionCheck& check);

nlohmann::json plan_to_json(const LocalPlan& plan);
/// Writes atomically (temporary file, then rename), so a reader never sees half a plan.
void write_plan_file(const std::filesystem::path& path, const LocalPlan& plan);

/// MAV_CMD name of a mission command, e.g. "NAV_WAYPOINT".
const char* mission_command_name(fc::MissionCommand c);

}  // namespace sim
