// SPDX-License-Identifier: MIT
#include "sim/plan/qgc_plan.hpp"

#include <fmt/core.h>

#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "shared/core/angle_units.hpp"
#include "sim/io/json_input.hpp"
#include "sim/io/output_file.hpp"
#include "sim/plan/map_projection.hpp"

namespace sim {
namespace {

using nlohmann::json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw PlanFileError(where + ": " + what);
}

/// Never the value's content when it is an object or array (it may be nested arbitrarily deep).
std::string describe(const json& v) {
  return io::describe_value(v);
}

/// An integer-valued JSON number (QGC writes integers, users sometimes 16.0).
std::optional<long long> as_integer(const json& v) {
  if (v.is_number_integer()) return v.get<long long>();
  if (v.is_number_float()) {
    const double d = v.get<double>();
    if (std::isfinite(d) && d == std::floor(d) && std::fabs(d) < 1e15)
      return static_cast<long long>(d);
  }
  return std::nullopt;
}

const json& member(const json& obj, const char* key, const std::string& where) {
  const auto it = obj.find(key);
  if (it == obj.end()) fail(where, std::string("missing field '") + key + "'");
  return *it;
}

double number_or(const json& obj, const char* key, double fallback, const std::string& where) {
  const auto it = obj.find(key);
  if (it == obj.end() || it->is_null()) return fallback;
  if (!it->is_number() || !std::isfinite(it->get<double>())) {
    fail(where, std::string("field '") + key + "' must be a finite number, got " + describe(*it));
  }
  return it->get<double>();
}

enum class AltRef { AboveHome, AboveSeaLevel, None };

AltRef frame_altitude(long long frame, fc::MissionCommand cmd, const std::string& where) {
  if (cmd == fc::MissionCommand::ReturnToLaunch || cmd == fc::MissionCommand::ChangeSpeed ||
      cmd == fc::MissionCommand::DoJump)
    return AltRef::None;
  switch (frame) {
    case 3:   // MAV_FRAME_GLOBAL_RELATIVE_ALT
    case 6:   // MAV_FRAME_GLOBAL_RELATIVE_ALT_INT
    case 10:  // MAV_FRAME_GLOBAL_TERRAIN_ALT: the simulated ground is flat, at home's height
    case 11:  // MAV_FRAME_GLOBAL_TERRAIN_ALT_INT
      return AltRef::AboveHome;
    case 0:  // MAV_FRAME_GLOBAL
    case 5:  // MAV_FRAME_GLOBAL_INT
      return AltRef::AboveSeaLevel;
    default:
      fail(where, fmt::format(
                      "field 'frame' = {} is not supported; use 3 (MAV_FRAME_GLOBAL_RELATIVE_ALT), "
                      "6, 0, 5, 10 or 11",
                      frame));
  }
}

std::optional<fc::MissionCommand> known_command(long long c) {
  switch (c) {
    case 16:
      return fc::MissionCommand::Waypoint;
    case 17:
      return fc::MissionCommand::LoiterUnlimited;
    case 19:
      return fc::MissionCommand::LoiterTime;
    case 20:
      return fc::MissionCommand::ReturnToLaunch;
    case 21:
      return fc::MissionCommand::Land;
    case 22:
      return fc::MissionCommand::Takeoff;
    case 177:
      return fc::MissionCommand::DoJump;
    case 178:
      return fc::MissionCommand::ChangeSpeed;
    default:
      return std::nullopt;
  }
}

/// Commands PX4 v1.10 refuses at upload (mavlink_mission.cpp answers MAV_MISSION_UNSUPPORTED), and
/// those it accepts that this simulator does not fly: refused here with the reason, so a plan that
/// loads is a plan that flies.
const char* refused_command_reason(long long c) {
  switch (c) {
    case 18:
      return "NAV_LOITER_TURNS is refused by PX4 v1.10 at upload (MAV_MISSION_UNSUPPORTED); use "
             "NAV_LOITER_TIME";
    case 84:
    case 85:
      return "VTOL take-off and landing are not flown by a fixed-wing";
    case 93:
      return "NAV_DELAY is not simulated";
    case 183:
      return "DO_SET_SERVO is not simulated";
    case 189:
      return "DO_LAND_START is not simulated";
    case 201:
    case 195:
    case 197:
      return "region-of-interest items are not simulated";
    case 200:
    case 202:
    case 203:
    case 206:
    case 214:
    case 530:
    case 2000:
    case 2001:
    case 2500:
    case 2501:
    case 205:
      return "camera and gimbal items are not simulated";
    default:
      return nullptr;
  }
}

fc::MissionItem parse_item(const json& it, std::size_t index, const PlanHome& home,
                           const MapProjection& proj) {
  std::string where = fmt::format("mission.items[{}]", index);
  if (!it.is_object()) fail(where, "must be an object, got " + describe(it));
  const json& type = member(it, "type", where);
  if (!type.is_string()) fail(where, "field 'type' must be a string");
  // QGC's older item formats, which it still converts when it opens a plan: "missionItem" with
  // param1..param4 keys (V1) and "SimpleItem" with params[4] (V2), both with the position in
  // coordinate: [latitude, longitude, altitude].
  const bool v1 = type.get<std::string>() == "missionItem";
  if (type.get<std::string>() != "SimpleItem" && !v1) {
    fail(where,
         "field 'type' = \"" + type.get<std::string>() +
             "\" is not supported (surveys, corridor and structure scans must be converted to "
             "waypoints in QGroundControl)");
  }
  const auto code = as_integer(member(it, "command", where));
  if (!code) fail(where, "field 'command' must be an integer, got " + describe(it["command"]));
  const auto cmd = known_command(*code);
  if (!cmd) {
    const char* reason = refused_command_reason(*code);
    fail(where,
         fmt::format(
             "field 'command' = {} is not supported{}{}; supported: 16 NAV_WAYPOINT, 17 "
             "NAV_LOITER_UNLIM, 19 NAV_LOITER_TIME, 20 NAV_RETURN_TO_LAUNCH, 21 NAV_LAND, 22 "
             "NAV_TAKEOFF, 177 DO_JUMP, 178 DO_CHANGE_SPEED",
             *code, reason != nullptr ? ": " : "", reason != nullptr ? reason : ""));
  }
  where += fmt::format(" ({})", mission_command_name(*cmd));
  const auto frame = as_integer(member(it, "frame", where));
  if (!frame) fail(where, "field 'frame' must be an integer, got " + describe(it["frame"]));
  const AltRef alt_ref = frame_altitude(*frame, *cmd, where);

  if (const auto ac = it.find("autoContinue"); ac != it.end() && !ac->is_boolean()) {
    fail(where, "field 'autoContinue' must be true or false, got " + describe(*ac));
  }
  std::array<double, 7> p{};
  const auto read_param = [&](const json& v, std::size_t k, const std::string& field) {
    if (v.is_null()) {
      p[k] = kNaN;  // QGC writes NaN ("unset") as null
    } else if (v.is_number()) {
      p[k] = v.get<double>();
    } else {
      fail(where, fmt::format("field '{}' must be a number or null, got {}", field, describe(v)));
    }
  };
  const auto params_it = it.find("params");
  const std::size_t n_params =
      params_it != it.end() && params_it->is_array() ? params_it->size() : 0;
  if (v1 || (n_params == 4 && it.contains("coordinate"))) {
    for (std::size_t k = 0; k < 4; ++k) {
      if (v1) {
        const std::string key = fmt::format("param{}", k + 1);
        read_param(member(it, key.c_str(), where), k, key);
      } else {
        read_param((*params_it)[k], k, fmt::format("params[{}]", k));
      }
    }
    const json& c = member(it, "coordinate", where);
    if (!c.is_array() || c.size() != 3)
      fail(where, "field 'coordinate' must be [latitude, longitude, altitude], got " + describe(c));
    for (std::size_t k = 0; k < 3; ++k) read_param(c[k], 4 + k, fmt::format("coordinate[{}]", k));
  } else {
    const json& params = member(it, "params", where);
    if (!params.is_array() || params.size() != 7) {
      fail(where,
           "field 'params' must be an array of 7 numbers or nulls (or 4 with a "
           "'coordinate'), got " +
               describe(params));
    }
    for (std::size_t k = 0; k < 7; ++k) read_param(params[k], k, fmt::format("params[{}]", k));
  }

  fc::MissionItem out;
  out.command = *cmd;
  if (*cmd == fc::MissionCommand::ChangeSpeed) {
    // PX4 v1.10 (fixed wing): params[1] is the new airspeed setpoint, <= 0 (QGC's -1) no change;
    // params[0]'s speed type is not used (a ground speed is flown as an airspeed, as v1.10 does).
    if (!std::isnan(p[0]) && p[0] != 0.0 && p[0] != 1.0)
      fail(where, fmt::format("field 'params[0]' (speed type) = {} must be 0 (airspeed) or 1 "
                              "(ground speed)",
                              p[0]));
    if (!std::isfinite(p[1]) || p[1] > 1000.0)
      fail(where, fmt::format("field 'params[1]' (speed) = {} must be a speed in m/s, or -1 (no "
                              "change)",
                              p[1]));
    if (p[1] <= 0.0 && std::isfinite(p[2]) && p[2] > 0.0)
      fail(where, fmt::format("field 'params[2]' (throttle) = {}: a throttle change without a "
                              "speed is not simulated; give params[1] a speed",
                              p[2]));
    out.speed_m_s = p[1] > 0.0 ? static_cast<float>(p[1]) : -1.0F;
    return out;
  }
  if (*cmd == fc::MissionCommand::DoJump) {
    // QGC writes params[0] as the target's doJumpId (resolved to an index once all items are
    // read) and params[1] as the repeat count; PX4 v1.10 keeps both as unsigned 16-bit numbers.
    for (std::size_t k = 0; k < 2; ++k) {
      if (!std::isfinite(p[k]) || p[k] < 0.0 || p[k] > 65535.0 || p[k] != std::floor(p[k]))
        fail(where, fmt::format("field 'params[{}]' ({}) = {} must be a whole number in [0, 65535]",
                                k, k == 0 ? "target doJumpId" : "repeat count", p[k]));
    }
    out.jump_target = static_cast<std::uint16_t>(p[0]);  // a doJumpId until resolved
    out.jump_repeat = static_cast<std::uint16_t>(p[1]);
    return out;
  }
  if (alt_ref == AltRef::None) return out;  // RTL: position and altitude of the item are not used

  const bool takeoff = *cmd == fc::MissionCommand::Takeoff;
  const bool no_position = (std::isnan(p[4]) && std::isnan(p[5])) || (p[4] == 0.0 && p[5] == 0.0);
  if (!(takeoff && no_position)) {
    if (!std::isfinite(p[4]) || p[4] < -90.0 || p[4] > 90.0) {
      fail(where, fmt::format("field 'params[4]' (latitude) = {} must be a number in [-90, 90] deg",
                              p[4]));
    }
    if (!std::isfinite(p[5]) || p[5] < -180.0 || p[5] > 180.0) {
      fail(where,
           fmt::format("field 'params[5]' (longitude) = {} must be a number in [-180, 180] deg",
                       p[5]));
    }
    const LocalNorthEast ne = proj.project(p[4], p[5]);
    const double r = std::hypot(ne.north_m, ne.east_m);
    if (r > kMaxPlanRadiusM) {
      fail(where, fmt::format(
                      "params[4], params[5] (position) is {:.1f} km from the planned home; at most "
                      "{:.0f} km is supported",
                      r / 1000.0, kMaxPlanRadiusM / 1000.0));
    }
    out.north_m = static_cast<float>(ne.north_m);
    out.east_m = static_cast<float>(ne.east_m);
  }
  if (!std::isfinite(p[6]))
    fail(where, fmt::format("field 'params[6]' (altitude) = {} must be a number", p[6]));
  const double alt = alt_ref == AltRef::AboveSeaLevel ? p[6] - home.alt_amsl_m : p[6];
  if (alt < -1000.0 || alt > 10000.0) {
    fail(where,
         fmt::format(
             "field 'params[6]' (altitude) = {} gives {} m above home, outside [-1000, 10000]",
             p[6], alt));
  }
  out.alt_m = static_cast<float>(alt);

  auto non_negative = [&](std::size_t k, const char* what) -> float {
    if (std::isnan(p[k])) return 0.0F;
    if (!std::isfinite(p[k]) || p[k] < 0.0) {
      fail(where, fmt::format("field 'params[{}]' ({}) = {} must be >= 0", k, what, p[k]));
    }
    return static_cast<float>(p[k]);
  };
  auto finite_or_zero = [&](std::size_t k, const char* what) -> float {
    if (std::isnan(p[k])) return 0.0F;
    if (!std::isfinite(p[k]))
      fail(where, fmt::format("field 'params[{}]' ({}) = {} must be finite", k, what, p[k]));
    return static_cast<float>(p[k]);
  };
  switch (*cmd) {
    case fc::MissionCommand::Waypoint:
      out.acceptance_radius_m = non_negative(1, "acceptance radius");
      break;
    case fc::MissionCommand::LoiterUnlimited:
      out.loiter_radius_m = finite_or_zero(2, "loiter radius");
      break;
    case fc::MissionCommand::LoiterTime:
      out.loiter_time_s = non_negative(0, "loiter time");
      out.loiter_radius_m = finite_or_zero(2, "loiter radius");
      break;
    case fc::MissionCommand::Takeoff:
      // params[0]: the climbout's minimum pitch in degrees (QGC writes 15); PX4 v1.10 flies at
      // least max(it, 10 deg) while more than FW_CLMBOUT_DIFF below the take-off height.
      out.takeoff_pitch_rad = finite_or_zero(0, "take-off pitch") * fc::kDegToRad<float>;
      break;
    default:
      break;
  }
  return out;
}

/// [lat, lon] (or [lat, lon, alt] with `with_alt`) of a fence vertex or rally point, checked and
/// projected to metres from home.
struct ReadPoint {
  LocalNorthEast ne;
  double alt_m = 0.0;
};
ReadPoint read_point(const json& v, bool with_alt, const MapProjection& proj,
                     const std::string& where) {
  const std::size_t n = with_alt ? 3 : 2;
  if (!v.is_array() || v.size() != n)
    fail(where, fmt::format("must be [latitude, longitude{}], got {}", with_alt ? ", altitude" : "",
                            describe(v)));
  std::array<double, 3> x{};
  for (std::size_t k = 0; k < n; ++k) {
    if (!v[k].is_number() || !std::isfinite(v[k].get<double>()))
      fail(where, fmt::format("[{}] must be a finite number, got {}", k, describe(v[k])));
    x[k] = v[k].get<double>();
  }
  if (std::fabs(x[0]) > 90.0)
    fail(where, fmt::format("[0] (latitude) = {} must be in [-90, 90] deg", x[0]));
  if (std::fabs(x[1]) > 180.0)
    fail(where, fmt::format("[1] (longitude) = {} must be in [-180, 180] deg", x[1]));
  ReadPoint p;
  p.ne = proj.project(x[0], x[1]);
  const double r = std::hypot(p.ne.north_m, p.ne.east_m);
  if (r > kMaxPlanRadiusM)
    fail(where, fmt::format("is {:.1f} km from the planned home; at most {:.0f} km is supported",
                            r / 1000.0, kMaxPlanRadiusM / 1000.0));
  if (with_alt) {
    if (x[2] < -1000.0 || x[2] > 10000.0)
      fail(where, fmt::format("[2] (altitude above home) = {} must be in [-1000, 10000] m", x[2]));
    p.alt_m = x[2];
  }
  return p;
}

void check_version(const json& section, const char* name) {
  const auto v = section.find("version");
  if (v == section.end()) fail(name, "missing field 'version'");
  const auto n = as_integer(*v);
  if (!n || *n != 2) fail(name, "field 'version' = " + describe(*v) + " is not supported (2 is)");
}

bool read_inclusion(const json& area, const std::string& where) {
  const json& inc = member(area, "inclusion", where);
  if (!inc.is_boolean())
    fail(where, "field 'inclusion' must be true or false, got " + describe(inc));
  return inc.get<bool>();
}

[[noreturn]] void fence_full(const std::string& where, std::size_t items) {
  fail(where, fmt::format("with this area the fence has {} items (polygon vertices and circles); "
                          "the board keeps at most {} (PX4 v1.10's fence list)",
                          items, fc::kMaxFenceItems));
}

/// QGC's geoFence section (version 2): polygons first, then circles, as QGC uploads them.
fc::Geofence read_geofence(const json& doc, const MapProjection& proj) {
  fc::Geofence fence;
  const auto it = doc.find("geoFence");
  if (it == doc.end() || it->is_null()) return fence;
  const json& gf = *it;
  if (!gf.is_object()) fail("geoFence", "must be an object, got " + describe(gf));
  check_version(gf, "geoFence");
  std::size_t items = 0;  // counted on, past the board's limit, for the message
  if (const auto polys = gf.find("polygons"); polys != gf.end()) {
    if (!polys->is_array()) fail("geoFence", "field 'polygons' must be an array");
    for (std::size_t k = 0; k < polys->size(); ++k) {
      const std::string where = fmt::format("geoFence.polygons[{}]", k);
      const json& area = (*polys)[k];
      if (!area.is_object()) fail(where, "must be an object, got " + describe(area));
      const bool inclusion = read_inclusion(area, where);
      const json& poly = member(area, "polygon", where);
      if (!poly.is_array())
        fail(where, "field 'polygon' must be an array of [latitude, longitude]");
      if (poly.size() < 3)
        fail(where, fmt::format("field 'polygon' has {} vertices; a polygon needs at least 3",
                                poly.size()));
      std::array<fc::FenceVertex, fc::kMaxFenceItems> v{};
      for (std::size_t j = 0; j < poly.size(); ++j) {
        const ReadPoint p =
            read_point(poly[j], false, proj, fmt::format("{}.polygon[{}]", where, j));
        if (j < v.size())  // a longer polygon is refused below, by its count
          v[j] = {static_cast<float>(p.ne.north_m), static_cast<float>(p.ne.east_m)};
      }
      items += poly.size();
      if (items > fc::kMaxFenceItems) fence_full(where, items);
      const fc::FenceError e = fence.add_polygon(inclusion, std::span(v.data(), poly.size()));
      if (e != fc::FenceError::None) fail(where, std::string(fc::to_string(e)));
    }
  }
  if (const auto circles = gf.find("circles"); circles != gf.end()) {
    if (!circles->is_array()) fail("geoFence", "field 'circles' must be an array");
    for (std::size_t k = 0; k < circles->size(); ++k) {
      const std::string where = fmt::format("geoFence.circles[{}]", k);
      const json& area = (*circles)[k];
      if (!area.is_object()) fail(where, "must be an object, got " + describe(area));
      const bool inclusion = read_inclusion(area, where);
      const json& c = member(area, "circle", where);
      if (!c.is_object()) fail(where, "field 'circle' must be {center: [lat, lon], radius}");
      const ReadPoint p =
          read_point(member(c, "center", where), false, proj, where + ".circle.center");
      const json& r = member(c, "radius", where + ".circle");
      if (!r.is_number() || !std::isfinite(r.get<double>()) || r.get<double>() <= 0.0)
        fail(where, "field 'circle.radius' = " + describe(r) + " must be a number > 0 (m)");
      if (r.get<double>() > kMaxPlanRadiusM)
        fail(where, fmt::format("field 'circle.radius' = {} m is above {:.0f} km", r.get<double>(),
                                kMaxPlanRadiusM / 1000.0));
      ++items;
      if (items > fc::kMaxFenceItems) fence_full(where, items);
      const fc::FenceError e = fence.add_circle(
          inclusion, {static_cast<float>(p.ne.north_m), static_cast<float>(p.ne.east_m)},
          static_cast<float>(r.get<double>()));
      if (e != fc::FenceError::None) fail(where, std::string(fc::to_string(e)));
    }
  }
  return fence;
}

/// QGC's rallyPoints section (version 2): [latitude, longitude, altitude above home].
fc::RallyPoints read_rally(const json& doc, const MapProjection& proj) {
  fc::RallyPoints rally;
  const auto it = doc.find("rallyPoints");
  if (it == doc.end() || it->is_null()) return rally;
  const json& rp = *it;
  if (!rp.is_object()) fail("rallyPoints", "must be an object, got " + describe(rp));
  check_version(rp, "rallyPoints");
  const auto points = rp.find("points");
  if (points == rp.end()) return rally;
  if (!points->is_array()) fail("rallyPoints", "field 'points' must be an array");
  if (points->size() > fc::kMaxRallyPoints)
    fail("rallyPoints",
         fmt::format("field 'points' has {} rally points; the board keeps at most {} "
                     "(PX4 v1.10's rally list)",
                     points->size(), fc::kMaxRallyPoints));
  for (std::size_t k = 0; k < points->size(); ++k) {
    const std::string where = fmt::format("rallyPoints.points[{}]", k);
    const ReadPoint p = read_point((*points)[k], true, proj, where);
    const fc::FenceError e =
        rally.add({static_cast<float>(p.ne.north_m), static_cast<float>(p.ne.east_m),
                   static_cast<float>(p.alt_m)});
    if (e != fc::FenceError::None) fail(where, std::string(fc::to_string(e)));
  }
  return rally;
}

}  // namespace

const char* mission_command_name(fc::MissionCommand c) {
  switch (c) {
    case fc::MissionCommand::Waypoint:
      return "NAV_WAYPOINT";
    case fc::MissionCommand::LoiterUnlimited:
      return "NAV_LOITER_UNLIM";
    case fc::MissionCommand::LoiterTime:
      return "NAV_LOITER_TIME";
    case fc::MissionCommand::ReturnToLaunch:
      return "NAV_RETURN_TO_LAUNCH";
    case fc::MissionCommand::Land:
      return "NAV_LAND";
    case fc::MissionCommand::Takeoff:
      return "NAV_TAKEOFF";
    case fc::MissionCommand::ChangeSpeed:
      return "DO_CHANGE_SPEED";
    case fc::MissionCommand::DoJump:
      return "DO_JUMP";
  }
  return "unknown";
}

LocalPlan plan_from_json(const json& doc, PlanCheck check) {
  if (!doc.is_object()) fail("plan", "the document must be a JSON object");
  const json& file_type = member(doc, "fileType", "plan");
  if (!file_type.is_string() || file_type.get<std::string>() != "Plan") {
    fail("plan", "field 'fileType' must be \"Plan\", got " + describe(file_type));
  }
  const auto version = as_integer(member(doc, "version", "plan"));
  if (!version || *version != 1)
    fail("plan", "field 'version' = " + describe(doc["version"]) + " is not supported (1 is)");
  const json& mission = member(doc, "mission", "plan");
  if (!mission.is_object()) fail("mission", "must be an object");
  if (const auto mv = mission.find("version"); mv != mission.end()) {
    const auto v = as_integer(*mv);
    if (!v || *v != 2)
      fail("mission", "field 'version' = " + describe(*mv) + " is not supported (2 is)");
  }

  LocalPlan plan;
  const json& home = member(mission, "plannedHomePosition", "mission");
  if (!home.is_array() || home.size() != 3 || !home[0].is_number() || !home[1].is_number() ||
      !home[2].is_number()) {
    fail("mission",
         "field 'plannedHomePosition' must be [latitude, longitude, altitude AMSL], got " +
             describe(home));
  }
  plan.home.lat_deg = home[0].get<double>();
  plan.home.lon_deg = home[1].get<double>();
  plan.home.alt_amsl_m = home[2].get<double>();
  if (!std::isfinite(plan.home.lat_deg) || std::fabs(plan.home.lat_deg) > 89.0) {
    fail("mission",
         fmt::format("field 'plannedHomePosition[0]' (latitude) = {} must be in [-89, 89] deg",
                     plan.home.lat_deg));
  }
  if (!std::isfinite(plan.home.lon_deg) || std::fabs(plan.home.lon_deg) > 180.0) {
    fail("mission",
         fmt::format("field 'plannedHomePosition[1]' (longitude) = {} must be in [-180, 180] deg",
                     plan.home.lon_deg));
  }
  if (!std::isfinite(plan.home.alt_amsl_m))
    fail("mission", "field 'plannedHomePosition[2]' (altitude) must be finite");
  plan.cruise_speed_m_s = number_or(mission, "cruiseSpeed", plan.cruise_speed_m_s, "mission");
  plan.hover_speed_m_s = number_or(mission, "hoverSpeed", plan.hover_speed_m_s, "mission");
  if (plan.cruise_speed_m_s <= 0.0)
    fail("mission", fmt::format("field 'cruiseSpeed' = {} must be > 0", plan.cruise_speed_m_s));

  // QGC's planning mode (0 mixed, 1 relative, 2 AMSL, 3 AMSL from terrain data, 4 terrain
  // frame): how its editor set each item's frame. The items' own frames decide their heights,
  // as QGC sends them to the vehicle.
  if (const auto m = mission.find("globalPlanAltitudeMode"); m != mission.end()) {
    const auto v = as_integer(*m);
    if (!v || *v < 0 || *v > 4)
      fail("mission", "field 'globalPlanAltitudeMode' = " + describe(*m) +
                          " must be 0 (mixed), 1 (relative), 2 (AMSL), 3 (calculated above "
                          "terrain) or 4 (terrain frame)");
    plan.altitude_mode = static_cast<int>(*v);
  }
  const json& items = member(mission, "items", "mission");
  if (!items.is_array()) fail("mission", "field 'items' must be an array");
  if (items.empty()) fail("mission", "field 'items' is empty: nothing to fly");
  const MapProjection proj(plan.home.lat_deg, plan.home.lon_deg);
  plan.items.reserve(items.size());
  std::vector<std::optional<long long>> jump_ids;  // each item's doJumpId, if it has one
  jump_ids.reserve(items.size());
  for (std::size_t k = 0; k < items.size(); ++k) {
    plan.items.push_back(parse_item(items[k], k, plan.home, proj));
    const auto id = items[k].find("doJumpId");
    std::optional<long long> v;
    if (id != items[k].end() && !id->is_null()) {
      v = as_integer(*id);
      if (!v)
        fail(fmt::format("mission.items[{}]", k),
             "field 'doJumpId' must be an integer, got " + describe(*id));
    }
    jump_ids.push_back(v);
  }
  plan.fence = read_geofence(doc, proj);
  plan.rally = read_rally(doc, proj);
  // DO_JUMP: QGC resolves params[0] (a doJumpId) to the item that has it, as here.
  for (std::size_t k = 0; k < plan.items.size(); ++k) {
    fc::MissionItem& m = plan.items[k];
    if (m.command != fc::MissionCommand::DoJump) continue;
    const long long id = m.jump_target;
    std::size_t t = 0;
    while (t < jump_ids.size() && jump_ids[t] != id) ++t;
    if (t == jump_ids.size())
      fail(
          fmt::format("mission.items[{}] (DO_JUMP)", k),
          fmt::format("field 'params[0]' (target doJumpId) = {}: no item has doJumpId {}", id, id));
    m.jump_target = static_cast<std::uint16_t>(t);
  }
  // The flight's own check (the navigator refuses the same mission at start).
  if (check == PlanCheck::Defaults) {
    const fc::MissionCheck c = fc::check_mission(plan.items);
    if (!c.ok()) throw PlanFileError(mission_check_message(plan.items, c));
  }
  return plan;
}

std::string mission_check_message(std::span<const fc::MissionItem> items,
                                  const fc::MissionCheck& check) {
  if (check.error == fc::MissionError::TooLong) {
    return fmt::format("mission: field 'items' has {} items; at most {} are flown", items.size(),
                       fc::MissionController::kMaxItems);
  }
  const char* name =
      check.index < items.size() ? mission_command_name(items[check.index].command) : "?";
  return fmt::format("mission.items[{}] ({}): {}", check.index, name,
                     fc::mission_check_reason(items, check));
}

LocalPlan read_plan_file(const std::filesystem::path& path, PlanCheck check) {
  json doc;
  try {
    doc = io::load_json_file(path);
  } catch (const io::InputError& e) {
    throw PlanFileError(e.what());
  }
  try {
    return plan_from_json(doc, check);
  } catch (const PlanFileError& e) {
    throw PlanFileError(path.string() + ": " + e.what());
  }
}

json plan_to_json(const LocalPlan& plan) {
  const MapProjection proj(plan.home.lat_deg, plan.home.lon_deg);
  json items = json::array();
  for (std::size_t k = 0; k < plan.items.size(); ++k) {
    const fc::MissionItem& m = plan.items[k];
    json it;
    it["type"] = "SimpleItem";
    it["command"] = static_cast<int>(m.command);
    it["autoContinue"] = true;
    it["doJumpId"] = static_cast<int>(k + 1);
    if (m.command == fc::MissionCommand::ReturnToLaunch) {
      it["frame"] = 2;  // MAV_FRAME_MISSION, as QGC writes RTL
      it["params"] = json::array({0, 0, 0, 0, 0, 0, 0});
    } else if (m.command == fc::MissionCommand::DoJump) {
      it["frame"] = 2;  // MAV_FRAME_MISSION; params[0] is the target's doJumpId (index + 1)
      it["params"] = json::array({m.jump_target + 1, m.jump_repeat, 0, 0, 0, 0, 0});
    } else if (m.command == fc::MissionCommand::ChangeSpeed) {
      it["frame"] = 2;  // as QGC writes it: airspeed type, the speed, throttle unchanged
      it["params"] = json::array({0, m.speed_m_s > 0.0F ? m.speed_m_s : -1.0F, -1, 0, 0, 0, 0});
    } else {
      const LatLon ll =
          proj.reproject(static_cast<double>(m.north_m), static_cast<double>(m.east_m));
      json p1 = 0.0;
      json p3 = 0.0;
      json p4 = nullptr;  // yaw: unset
      json p0 = 0.0;
      switch (m.command) {
        case fc::MissionCommand::Waypoint:
          p1 = m.acceptance_radius_m;
          break;
        case fc::MissionCommand::LoiterUnlimited:
          p3 = m.loiter_radius_m;
          break;
        case fc::MissionCommand::LoiterTime:
          p0 = m.loiter_time_s;
          p3 = m.loiter_radius_m;
          p4 = 0.0;  // xtrack location
          break;
        case fc::MissionCommand::Takeoff:
          p0 = static_cast<double>(m.takeoff_pitch_rad) / fc::kDegToRad<double>;  // deg
          break;
        default:
          break;
      }
      it["frame"] = 3;  // MAV_FRAME_GLOBAL_RELATIVE_ALT
      it["params"] =
          json::array({p0, p1, p3, p4, ll.lat_deg, ll.lon_deg, static_cast<double>(m.alt_m)});
      it["Altitude"] = m.alt_m;
      it["AltitudeMode"] = 1;  // QGC: relative to home
      it["AMSLAltAboveTerrain"] = nullptr;
    }
    items.push_back(std::move(it));
  }
  json doc;
  doc["fileType"] = "Plan";
  doc["version"] = 1;
  doc["groundStation"] = "fwsim";
  doc["mission"] = {
      {"version", 2},
      {"firmwareType", 12},  // MAV_AUTOPILOT_PX4
      {"vehicleType", 1},    // MAV_TYPE_FIXED_WING
      {"cruiseSpeed", plan.cruise_speed_m_s},
      {"globalPlanAltitudeMode", plan.altitude_mode},
      {"hoverSpeed", plan.hover_speed_m_s},
      {"plannedHomePosition", {plan.home.lat_deg, plan.home.lon_deg, plan.home.alt_amsl_m}},
      {"items", items}};
  json polygons = json::array();
  json circles = json::array();
  for (std::size_t k = 0; k < plan.fence.area_count(); ++k) {
    const fc::FenceArea& a = plan.fence.area(k);
    const auto ll = [&](std::size_t i) {
      const fc::FenceVertex& v = plan.fence.vertex(i);
      const LatLon p =
          proj.reproject(static_cast<double>(v.north_m), static_cast<double>(v.east_m));
      return json::array({p.lat_deg, p.lon_deg});
    };
    if (a.shape == fc::FenceShape::Circle) {
      circles.push_back({{"version", 1},
                         {"inclusion", a.inclusion},
                         {"circle", {{"center", ll(a.first)}, {"radius", a.radius_m}}}});
    } else {
      json poly = json::array();
      for (std::size_t i = 0; i < a.count; ++i) poly.push_back(ll(a.first + i));
      polygons.push_back({{"version", 1}, {"inclusion", a.inclusion}, {"polygon", poly}});
    }
  }
  json points = json::array();
  for (std::size_t k = 0; k < plan.rally.count(); ++k) {
    const fc::RallyPoint& r = plan.rally.point(k);
    const LatLon p = proj.reproject(static_cast<double>(r.north_m), static_cast<double>(r.east_m));
    points.push_back(json::array({p.lat_deg, p.lon_deg, static_cast<double>(r.alt_m)}));
  }
  doc["geoFence"] = {{"version", 2}, {"circles", circles}, {"polygons", polygons}};
  doc["rallyPoints"] = {{"version", 2}, {"points", points}};
  return doc;
}

void write_plan_file(const std::filesystem::path& path, const LocalPlan& plan) {
  const std::string text = plan_to_json(plan).dump(4) + "\n";
  try {
    io::write_file_atomically(path, text);
  } catch (const io::OutputError& e) {
    throw PlanFileError(e.what());
  }
}

}  // namespace sim
