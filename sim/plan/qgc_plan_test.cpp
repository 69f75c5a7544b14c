// SPDX-License-Identifier: MIT
#include "sim/plan/qgc_plan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "shared/control/mission_controller.hpp"
#include "shared/plan/hilbert_mission.hpp"

namespace {

using nlohmann::json;

std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("qgc_plan_test_" + std::to_string(::getpid()) + "_" + name);
}

sim::LocalPlan hilbert_plan() {
  sim::LocalPlan plan;
  plan.items.resize(fc::kHilbertMissionSize);
  const auto r = fc::build_hilbert_mission(fc::HilbertPlanConfig{}, plan.items);
  EXPECT_EQ(r.error, fc::HilbertPlanError::None);
  return plan;
}

/// A plan as a user would draw it in QGroundControl (PX4 SITL home, one item per frame style).
json user_plan() {
  return json::parse(R"({
    "fileType": "Plan", "version": 1, "groundStation": "QGroundControl",
    "geoFence": {"circles": [], "polygons": [], "version": 2},
    "rallyPoints": {"points": [], "version": 2},
    "mission": {
      "version": 2, "firmwareType": 12, "vehicleType": 1, "cruiseSpeed": 17, "hoverSpeed": 5,
      "plannedHomePosition": [47.3977419, 8.5455938, 488],
      "items": [
        {"type": "SimpleItem", "command": 22, "frame": 3, "autoContinue": true, "doJumpId": 1,
         "params": [15, 0, 0, null, 47.3986419, 8.5455938, 40], "Altitude": 40, "AltitudeMode": 1},
        {"type": "SimpleItem", "command": 16.0, "frame": 0, "autoContinue": true, "doJumpId": 2,
         "params": [0, 12, 0, null, 47.3986419, 8.5469230, 538]},
        {"type": "SimpleItem", "command": 19, "frame": 6, "doJumpId": 3,
         "params": [30, 0, -60, 0, 47.3977419, 8.5469230, 45]},
        {"type": "SimpleItem", "command": 20, "frame": 2, "doJumpId": 4, "params": [0, 0, 0, 0, 0, 0, 0]}
      ]
    }
  })");
}

std::string error_of(const json& doc) {
  try {
    sim::plan_from_json(doc);
  } catch (const sim::PlanFileError& e) {
    return e.what();
  }
  return "no error";
}

TEST(QgcPlan, WritesQgcFields) {
  const json doc = sim::plan_to_json(hilbert_plan());
  EXPECT_EQ(doc["fileType"], "Plan");
  EXPECT_EQ(doc["version"], 1);
  EXPECT_EQ(doc["mission"]["version"], 2);
  EXPECT_EQ(doc["mission"]["firmwareType"], 12);
  EXPECT_EQ(doc["mission"]["vehicleType"], 1);
  EXPECT_EQ(doc["mission"]["cruiseSpeed"], 15.0);
  EXPECT_EQ(doc["mission"]["plannedHomePosition"][0], 42.359623);
  EXPECT_TRUE(doc["geoFence"]["polygons"].empty());
  EXPECT_TRUE(doc["rallyPoints"]["points"].empty());
  const json& items = doc["mission"]["items"];
  ASSERT_EQ(items.size(), 342U);
  EXPECT_EQ(items[0]["command"], 22);
  EXPECT_EQ(items[0]["frame"], 3);
  EXPECT_EQ(items[0]["params"].size(), 7U);
  EXPECT_EQ(items[0]["params"][6], 50.0);
  EXPECT_EQ(items[0]["doJumpId"], 1);
  EXPECT_EQ(items[5]["command"], 16);
  EXPECT_EQ(items[341]["command"], 20);
  EXPECT_EQ(items[341]["frame"], 2);
  // Takeoff 100 m north of home: 100 / (R pi / 180) = 8.993e-4 deg of latitude.
  EXPECT_NEAR(items[0]["params"][4].get<double>() - 42.359623, 100.0 / 111194.9266, 1e-10);
}

TEST(QgcPlan, RoundTripThroughAFile) {
  const sim::LocalPlan plan = hilbert_plan();
  const auto path = temp_path("roundtrip.plan");
  sim::write_plan_file(path, plan);
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".tmp"));
  const sim::LocalPlan back = sim::read_plan_file(path);
  std::filesystem::remove(path);
  ASSERT_EQ(back.items.size(), plan.items.size());
  EXPECT_EQ(back.home.lat_deg, plan.home.lat_deg);
  EXPECT_EQ(back.home.alt_amsl_m, plan.home.alt_amsl_m);
  EXPECT_EQ(back.cruise_speed_m_s, plan.cruise_speed_m_s);
  for (std::size_t k = 0; k < plan.items.size(); ++k) {
    EXPECT_EQ(back.items[k].command, plan.items[k].command) << k;
    EXPECT_NEAR(back.items[k].north_m, plan.items[k].north_m, 1e-3) << k;
    EXPECT_NEAR(back.items[k].east_m, plan.items[k].east_m, 1e-3) << k;
    EXPECT_EQ(back.items[k].alt_m, plan.items[k].alt_m) << k;
  }
}

TEST(QgcPlan, ReadsAUserAuthoredPlan) {
  const sim::LocalPlan p = sim::plan_from_json(user_plan());
  EXPECT_EQ(p.cruise_speed_m_s, 17.0);
  EXPECT_EQ(p.home.alt_amsl_m, 488.0);
  ASSERT_EQ(p.items.size(), 4U);
  // 0.0009 deg north = 100.08 m.
  EXPECT_EQ(p.items[0].command, fc::MissionCommand::Takeoff);
  EXPECT_NEAR(p.items[0].north_m, 0.0009 * 111194.9266, 1e-3);
  EXPECT_NEAR(p.items[0].east_m, 0.0, 1e-6);
  EXPECT_EQ(p.items[0].alt_m, 40.0F);
  // Frame 0: 538 m AMSL is 50 m above the 488 m home; 0.0013292 deg east at 47.4 deg is ~100 m.
  EXPECT_EQ(p.items[1].command, fc::MissionCommand::Waypoint);
  EXPECT_EQ(p.items[1].alt_m, 50.0F);
  EXPECT_EQ(p.items[1].acceptance_radius_m, 12.0F);
  EXPECT_NEAR(p.items[1].east_m,
              0.0013292 * 111194.9266 * std::cos(47.3986419 * 3.14159265358979 / 180), 0.01);
  EXPECT_EQ(p.items[2].command, fc::MissionCommand::LoiterTime);
  EXPECT_EQ(p.items[2].loiter_time_s, 30.0F);
  EXPECT_EQ(p.items[2].loiter_radius_m, -60.0F);
  EXPECT_EQ(p.items[3].command, fc::MissionCommand::ReturnToLaunch);
}

TEST(QgcPlan, ErrorsNameTheItemAndField) {
  json d = user_plan();
  d["mission"]["items"][1]["command"] = 183;  // DO_SET_SERVO (DO_CHANGE_SPEED is flown now)
  EXPECT_EQ(error_of(d).rfind("mission.items[1]: field 'command' = 183 is not supported", 0), 0U)
      << error_of(d);

  d = user_plan();
  d["mission"]["items"][2]["params"][4] = 95.0;
  EXPECT_EQ(
      error_of(d),
      "mission.items[2] (NAV_LOITER_TIME): field 'params[4]' (latitude) = 95 must be a number in "
      "[-90, 90] deg");

  d = user_plan();
  d["mission"]["items"][1]["params"].erase(6);
  EXPECT_NE(
      error_of(d).find("mission.items[1] (NAV_WAYPOINT): field 'params' must be an array of 7"),
      std::string::npos)
      << error_of(d);

  d = user_plan();
  d["mission"]["items"][1]["params"][5] = "east";
  EXPECT_NE(error_of(d).find(
                "mission.items[1] (NAV_WAYPOINT): field 'params[5]' must be a number or null"),
            std::string::npos)
      << error_of(d);

  d = user_plan();
  d["mission"]["items"][0].erase("frame");
  EXPECT_EQ(error_of(d), "mission.items[0] (NAV_TAKEOFF): missing field 'frame'");

  // Terrain frames fly as heights above home: the simulated ground is flat, at home's height.
  d = user_plan();
  d["mission"]["items"][1]["frame"] = 3;
  const float relative_alt = sim::plan_from_json(d).items.at(1).alt_m;
  for (const int frame : {10, 11}) {
    d["mission"]["items"][1]["frame"] = frame;
    EXPECT_EQ(sim::plan_from_json(d).items.at(1).alt_m, relative_alt) << frame;
  }
  d["mission"]["items"][1]["frame"] = 7;
  EXPECT_NE(error_of(d).find("mission.items[1] (NAV_WAYPOINT): field 'frame' = 7 is not supported"),
            std::string::npos)
      << error_of(d);

  d = user_plan();
  d["mission"]["items"][0] = json{{"type", "ComplexItem"}, {"complexItemType", "survey"}};
  EXPECT_NE(error_of(d).find("mission.items[0]: field 'type' = \"ComplexItem\" is not supported"),
            std::string::npos);

  d = user_plan();
  d["mission"]["items"][1]["params"][4] = 48.5;  // ~123 km north of home
  EXPECT_NE(
      error_of(d).find("mission.items[1] (NAV_WAYPOINT): params[4], params[5] (position) is 122"),
      std::string::npos)
      << error_of(d);

  d = user_plan();
  d["mission"]["items"][1]["autoContinue"] = "yes";
  EXPECT_NE(error_of(d).find("mission.items[1] (NAV_WAYPOINT): field 'autoContinue'"),
            std::string::npos);

  d = user_plan();
  d["fileType"] = "Mission";
  EXPECT_EQ(error_of(d), "plan: field 'fileType' must be \"Plan\", got \"Mission\"");

  d = user_plan();
  d["mission"].erase("plannedHomePosition");
  EXPECT_EQ(error_of(d), "mission: missing field 'plannedHomePosition'");

  d = user_plan();
  d["mission"]["items"] = json::array();
  EXPECT_EQ(error_of(d), "mission: field 'items' is empty: nothing to fly");
}

// One rule at load: an item the flight would refuse is refused when the plan is read, with its
// index and the reason, so no plan passes `fwsim plan show` and then faults every flight.
TEST(QgcPlan, RefusesAtLoadWhatTheFlightRefuses) {
  json d = user_plan();
  d["mission"]["items"][2]["command"] = 18;  // NAV_LOITER_TURNS
  EXPECT_NE(error_of(d).find("mission.items[2]: field 'command' = 18 is not supported: "
                             "NAV_LOITER_TURNS is refused by PX4 v1.10 at upload"),
            std::string::npos)
      << error_of(d);

  d = user_plan();
  d["mission"]["items"][2]["params"][2] = 10.0;  // loiter radius below NAV_LOITER_RAD's bounds
  EXPECT_EQ(error_of(d),
            "mission.items[2] (NAV_LOITER_TIME): acceptance radius < 0 or loiter radius not 0 nor "
            "in [25, 1000] m");

  d = user_plan();
  d["mission"]["items"][1]["frame"] = 3;  // 538 m above home: fine; below home is not
  d["mission"]["items"][1]["params"][6] = -5.0;
  EXPECT_EQ(error_of(d), "mission.items[1] (NAV_WAYPOINT): altitude below home");

  d = user_plan();
  json many = json::array();
  for (std::size_t k = 0; k <= fc::MissionController::kMaxItems; ++k)
    many.push_back(d["mission"]["items"][1]);
  d["mission"]["items"] = many;
  EXPECT_EQ(error_of(d), "mission: field 'items' has 1025 items; at most 1024 are flown");
}

// NAV_LAND as QGC writes it (frame 3, params[3] yaw NaN, altitude 0 above home), after a waypoint
// on PX4's landing slope: flown; the same landing after a waypoint far above the slope: refused as
// PX4's feasibility checker refuses it.
TEST(QgcPlan, LandingLoadsWhenPx4WouldFlyIt) {
  json d = user_plan();
  json& items = d["mission"]["items"];
  // 0.0036 deg north of home at 30 m, then the landing 0.0072 deg north (400 m further).
  items[1] = json::parse(R"({"type": "SimpleItem", "command": 16, "frame": 3, "doJumpId": 2,
      "autoContinue": true, "params": [0, 0, 0, null, 47.4013419, 8.5455938, 30]})");
  items[2] = json::parse(R"({"type": "SimpleItem", "command": 21, "frame": 3, "doJumpId": 3,
      "autoContinue": true, "params": [0, 0, 0, null, 47.4049419, 8.5455938, 0]})");
  items.erase(3);
  const sim::LocalPlan p = sim::plan_from_json(d);
  ASSERT_EQ(p.items.size(), 3U);
  EXPECT_EQ(p.items[2].command, fc::MissionCommand::Land);
  EXPECT_NEAR(p.items[2].north_m - p.items[1].north_m, 400.3, 0.1);
  EXPECT_EQ(p.items[2].alt_m, 0.0F);

  items[1]["params"][6] = 50;  // 50 m up at 400 m: the 5 deg slope is at 34.6 m there
  EXPECT_EQ(error_of(d),
            "mission.items[2] (NAV_LAND): the item before NAV_LAND must be farther than the flare "
            "length, higher than the landing and no higher than the landing slope + 1 m (adjust "
            "landing approach)");
  items[1]["params"][6] = 30;
  items[2]["params"][6] = 10;  // the landing point is the ground: 10 m up it is never reached
  EXPECT_EQ(error_of(d),
            "mission.items[2] (NAV_LAND): NAV_LAND above the ground: its altitude is the ground's "
            "at the landing point, 0 m above home over the flat simulated ground (a landing higher "
            "up would level off in the air)");
  items[2]["params"][6] = 0;
  // A condition's FW_LND_ANG may accept what the defaults refuse: the experiment checks it with
  // each condition's settings (PlanCheck::Caller), `fwsim plan show` with the defaults.
  items[1]["params"][6] = 45;
  EXPECT_NE(error_of(d).find("adjust landing approach"), std::string::npos);
  EXPECT_EQ(sim::plan_from_json(d, sim::PlanCheck::Caller).items.size(), 3U);
  items[1]["params"][6] = 30;
  items.push_back(items[1]);  // nothing is flown after a landing
  EXPECT_EQ(error_of(d),
            "mission.items[3] (NAV_WAYPOINT): items after NAV_LAND are not flown (the flight ends "
            "at touchdown)");
}

// DO_CHANGE_SPEED as QGC writes it (frame 2, params [type, speed, throttle -1, 0...]).
TEST(QgcPlan, ReadsChangeSpeed) {
  json d = user_plan();
  json& items = d["mission"]["items"];
  items.insert(items.begin() + 2, json::parse(R"({"type": "SimpleItem", "command": 178,
      "frame": 2, "doJumpId": 3, "autoContinue": true, "params": [1, 18, -1, 0, 0, 0, 0]})"));
  const sim::LocalPlan p = sim::plan_from_json(d);
  ASSERT_EQ(p.items.size(), 5U);
  EXPECT_EQ(p.items[2].command, fc::MissionCommand::ChangeSpeed);
  EXPECT_EQ(p.items[2].speed_m_s, 18.0F);
  const sim::LocalPlan back = sim::plan_from_json(sim::plan_to_json(p));
  EXPECT_EQ(back.items[2].speed_m_s, 18.0F);
  items[2]["params"] = json::array({0, -1, 50, 0, 0, 0, 0});
  EXPECT_NE(error_of(d).find("mission.items[2] (DO_CHANGE_SPEED): field 'params[2]' (throttle)"),
            std::string::npos)
      << error_of(d);
  items[2]["params"] = json::array({2, 18, -1, 0, 0, 0, 0});
  EXPECT_NE(error_of(d).find("(speed type) = 2"), std::string::npos) << error_of(d);
}

// DO_JUMP as QGC writes it: params[0] the target's doJumpId (not its index), params[1] the repeat
// count, frame 2. The reader resolves the id to the item's index (as QGC does before uploading)
// and refuses what PX4 v1.10 would fault on in flight.
TEST(QgcPlan, ReadsDoJumpByDoJumpId) {
  json d = user_plan();
  json& items = d["mission"]["items"];
  // Ids need not be indices + 1: QGC keeps an item's id when items are moved.
  items[1]["doJumpId"] = 7;
  items.insert(items.begin() + 3, json::parse(R"({"type": "SimpleItem", "command": 177,
      "frame": 2, "doJumpId": 8, "autoContinue": true, "params": [7, 3, 0, 0, 0, 0, 0]})"));
  const sim::LocalPlan p = sim::plan_from_json(d);
  ASSERT_EQ(p.items.size(), 5U);
  EXPECT_EQ(p.items[3].command, fc::MissionCommand::DoJump);
  EXPECT_EQ(p.items[3].jump_target, 1U);
  EXPECT_EQ(p.items[3].jump_repeat, 3U);
  // Written back with the writer's ids (index + 1) and read to the same item.
  const json written = sim::plan_to_json(p);
  EXPECT_EQ(written["mission"]["items"][3]["params"][0], 2);
  EXPECT_EQ(written["mission"]["items"][3]["frame"], 2);
  const sim::LocalPlan back = sim::plan_from_json(written);
  EXPECT_EQ(back.items[3].jump_target, 1U);
  EXPECT_EQ(back.items[3].jump_repeat, 3U);

  items[3]["params"][0] = 9;
  EXPECT_NE(error_of(d).find("mission.items[3] (DO_JUMP): field 'params[0]' (target doJumpId) = "
                             "9: no item has doJumpId 9"),
            std::string::npos)
      << error_of(d);
  items[3]["params"][0] = 8;  // itself
  EXPECT_NE(error_of(d).find("mission.items[3] (DO_JUMP): DO_JUMP back to itself"),
            std::string::npos)
      << error_of(d);
  items[3]["params"][0] = 7;
  items[3]["params"][1] = -1;  // ArduPilot's "forever"; PX4 v1.10 keeps an unsigned count
  EXPECT_NE(error_of(d).find("field 'params[1]' (repeat count) = -1 must be a whole number"),
            std::string::npos)
      << error_of(d);
  items[3]["params"][1] = 1.5;
  EXPECT_NE(error_of(d).find("(repeat count) = 1.5"), std::string::npos) << error_of(d);
}

// QGC's older item formats, converted as QGC converts them (MissionItem::load): V2 "SimpleItem"
// with params[4] and coordinate [lat, lon, alt]; V1 "missionItem" with param1..param4 keys.
TEST(QgcPlan, ReadsTheOlderItemFormats) {
  const json current = user_plan();
  json d = current;
  json& items = d["mission"]["items"];
  items[1] = json::parse(R"({"type": "SimpleItem", "command": 16, "frame": 0, "autoContinue": true,
      "doJumpId": 2, "params": [0, 12, 0, null], "coordinate": [47.3986419, 8.5469230, 538]})");
  items[2] = json::parse(R"({"type": "missionItem", "command": 19, "frame": 6, "doJumpId": 3,
      "autoContinue": true, "param1": 30, "param2": 0, "param3": -60, "param4": 0,
      "coordinate": [47.3977419, 8.5469230, 45]})");
  const sim::LocalPlan now = sim::plan_from_json(current);
  const sim::LocalPlan old = sim::plan_from_json(d);
  ASSERT_EQ(old.items.size(), now.items.size());
  for (std::size_t k = 0; k < now.items.size(); ++k) {
    EXPECT_EQ(old.items[k].command, now.items[k].command) << k;
    EXPECT_EQ(old.items[k].north_m, now.items[k].north_m) << k;
    EXPECT_EQ(old.items[k].east_m, now.items[k].east_m) << k;
    EXPECT_EQ(old.items[k].alt_m, now.items[k].alt_m) << k;
    EXPECT_EQ(old.items[k].acceptance_radius_m, now.items[k].acceptance_radius_m) << k;
    EXPECT_EQ(old.items[k].loiter_radius_m, now.items[k].loiter_radius_m) << k;
    EXPECT_EQ(old.items[k].loiter_time_s, now.items[k].loiter_time_s) << k;
  }
  items[1]["coordinate"] = json::array({47.39, 8.54});
  EXPECT_NE(error_of(d).find("mission.items[1] (NAV_WAYPOINT): field 'coordinate' must be "
                             "[latitude, longitude, altitude]"),
            std::string::npos)
      << error_of(d);
  items[1]["coordinate"] = json::array({47.3986419, 8.5469230, 538});
  items[2].erase("param3");
  EXPECT_NE(error_of(d).find("mission.items[2] (NAV_LOITER_TIME): missing field 'param3'"),
            std::string::npos)
      << error_of(d);
}

// NAV_TAKEOFF params[0] as QGC writes it (15 deg): the climbout's pitch floor; and
// globalPlanAltitudeMode, QGC's editor mode, checked and written.
TEST(QgcPlan, TakeoffPitchAndGlobalPlanAltitudeMode) {
  json d = user_plan();
  d["mission"]["globalPlanAltitudeMode"] = 2;
  const sim::LocalPlan p = sim::plan_from_json(d);
  EXPECT_FLOAT_EQ(p.items[0].takeoff_pitch_rad, 15.0F * 0.017453292F);
  EXPECT_EQ(p.altitude_mode, 2);
  const json w = sim::plan_to_json(p);
  EXPECT_EQ(w["mission"]["globalPlanAltitudeMode"], 2);
  EXPECT_NEAR(w["mission"]["items"][0]["params"][0].get<double>(), 15.0, 1e-4);
  d["mission"]["items"][0]["params"][0] = nullptr;  // unset: PX4's 10 deg floor alone
  EXPECT_EQ(sim::plan_from_json(d).items[0].takeoff_pitch_rad, 0.0F);
  d["mission"]["items"][0]["params"][0] = 60;  // above FW_P_LIM_MAX 45 deg
  EXPECT_NE(error_of(d).find("mission.items[0] (NAV_TAKEOFF): take-off pitch"), std::string::npos)
      << error_of(d);
  d["mission"]["items"][0]["params"][0] = 15;
  d["mission"]["globalPlanAltitudeMode"] = 7;
  EXPECT_NE(error_of(d).find("mission: field 'globalPlanAltitudeMode' = 7 must be 0 (mixed)"),
            std::string::npos)
      << error_of(d);
}

TEST(QgcPlan, FileErrorsNameTheFile) {
  const auto path = temp_path("broken.plan");
  {
    std::ofstream out(path);
    out << "{\"fileType\": \"Plan\", ";
  }
  try {
    sim::read_plan_file(path);
    FAIL() << "no error";
  } catch (const sim::PlanFileError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path.string() + ": not valid JSON", 0), 0U) << e.what();
  }
  std::filesystem::remove(path);
  EXPECT_THROW(sim::read_plan_file(temp_path("missing.plan")), sim::PlanFileError);
}

}  // namespace

namespace {

/// user_plan() with a fence (an inclusion square around the mission, an exclusion circle) and
/// two rally points.
json fenced_plan() {
  json doc = user_plan();
  doc["geoFence"] = json::parse(R"({"version": 2,
    "polygons": [{"version": 1, "inclusion": true, "polygon": [[47.3960, 8.5430], [47.4000, 8.5430],
                  [47.4000, 8.5490], [47.3960, 8.5490]]}],
    "circles": [{"version": 1, "inclusion": false,
                 "circle": {"center": [47.3995, 8.5440], "radius": 50}}]})");
  doc["rallyPoints"] = json::parse(R"({"version": 2,
    "points": [[47.3980, 8.5460, 60], [47.3970, 8.5450, 80]]})");
  return doc;
}

std::string fence_error(const std::function<void(json&)>& edit) {
  json doc = fenced_plan();
  edit(doc);
  return error_of(doc);
}

TEST(QgcPlanFence, ReadsPolygonsCirclesAndRallyPoints) {
  const sim::LocalPlan p = sim::plan_from_json(fenced_plan());
  ASSERT_EQ(p.fence.area_count(), 2U);
  EXPECT_EQ(p.fence.polygon_count(), 1U);
  EXPECT_EQ(p.fence.circle_count(), 1U);
  EXPECT_EQ(p.fence.item_count(), 5U);  // 4 vertices + 1 circle, as the MAVLink fence list
  EXPECT_TRUE(p.fence.area(0).inclusion);
  EXPECT_FALSE(p.fence.area(1).inclusion);
  EXPECT_FLOAT_EQ(p.fence.area(1).radius_m, 50.0F);
  // Home (47.3977419, 8.5455938) is inside; the square's south-west corner is 193 m south and
  // 196 m west of it.
  EXPECT_TRUE(p.fence.contains(0, 0));
  EXPECT_NEAR(p.fence.vertex(0).north_m, -193.5, 1.0);
  EXPECT_NEAR(p.fence.vertex(0).east_m, -195.9, 1.0);
  EXPECT_FALSE(p.fence.contains(300, 0));
  EXPECT_FALSE(p.fence.contains(p.fence.vertex(4).north_m, p.fence.vertex(4).east_m));
  ASSERT_EQ(p.rally.count(), 2U);
  EXPECT_FLOAT_EQ(p.rally.point(1).alt_m, 80.0F);
}

TEST(QgcPlanFence, RoundTripKeepsTheFenceAndRallyPoints) {
  const sim::LocalPlan a = sim::plan_from_json(fenced_plan());
  const json written = sim::plan_to_json(a);
  EXPECT_EQ(written["geoFence"]["version"], 2);
  EXPECT_EQ(written["geoFence"]["polygons"].size(), 1U);
  EXPECT_EQ(written["geoFence"]["circles"][0]["circle"]["radius"], 50.0);
  EXPECT_EQ(written["rallyPoints"]["points"].size(), 2U);
  const sim::LocalPlan b = sim::plan_from_json(written);
  ASSERT_EQ(b.fence.area_count(), a.fence.area_count());
  ASSERT_EQ(b.fence.item_count(), a.fence.item_count());
  for (std::size_t k = 0; k < a.fence.item_count(); ++k) {
    EXPECT_NEAR(b.fence.vertex(k).north_m, a.fence.vertex(k).north_m, 1e-3);
    EXPECT_NEAR(b.fence.vertex(k).east_m, a.fence.vertex(k).east_m, 1e-3);
  }
  for (std::size_t k = 0; k < a.fence.area_count(); ++k) {
    EXPECT_EQ(b.fence.area(k).shape, a.fence.area(k).shape);
    EXPECT_EQ(b.fence.area(k).inclusion, a.fence.area(k).inclusion);
    EXPECT_EQ(b.fence.area(k).radius_m, a.fence.area(k).radius_m);
  }
  ASSERT_EQ(b.rally.count(), 2U);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_NEAR(b.rally.point(k).north_m, a.rally.point(k).north_m, 1e-3);
    EXPECT_NEAR(b.rally.point(k).east_m, a.rally.point(k).east_m, 1e-3);
    EXPECT_EQ(b.rally.point(k).alt_m, a.rally.point(k).alt_m);
  }
  // No fence and no rally points: absent sections read as empty.
  json bare = user_plan();
  bare.erase("geoFence");
  bare.erase("rallyPoints");
  EXPECT_TRUE(sim::plan_from_json(bare).fence.empty());
}

TEST(QgcPlanFence, ErrorsNameTheAreaAndTheProblem) {
  const auto has = [](const std::string& e, const std::string& part) {
    return e.find(part) != std::string::npos;
  };
  std::string e = fence_error([](json& d) { d["geoFence"]["version"] = 1; });
  EXPECT_TRUE(has(e, "geoFence: field 'version' = 1 is not supported (2 is)")) << e;
  e = fence_error([](json& d) { d["rallyPoints"]["version"] = 3; });
  EXPECT_TRUE(has(e, "rallyPoints: field 'version' = 3 is not supported")) << e;
  e = fence_error([](json& d) { d["geoFence"]["polygons"][0]["polygon"].erase(0); });
  EXPECT_EQ(e, "no error");  // a triangle is a polygon
  e = fence_error([](json& d) {
    d["geoFence"]["polygons"][0]["polygon"].erase(0);
    d["geoFence"]["polygons"][0]["polygon"].erase(0);
  });
  EXPECT_TRUE(has(e,
                  "geoFence.polygons[0]: field 'polygon' has 2 vertices; a polygon needs at "
                  "least 3"))
      << e;
  e = fence_error([](json& d) { d["geoFence"]["polygons"][0]["polygon"][2][1] = "x"; });
  EXPECT_TRUE(has(e, "geoFence.polygons[0].polygon[2]: [1] must be a finite number")) << e;
  e = fence_error([](json& d) { d["geoFence"]["polygons"][0]["polygon"][1][0] = 91.0; });
  EXPECT_TRUE(has(e, "geoFence.polygons[0].polygon[1]: [0] (latitude) = 91")) << e;
  e = fence_error([](json& d) { d["geoFence"]["circles"][0]["circle"]["radius"] = 0; });
  EXPECT_TRUE(has(e, "geoFence.circles[0]: field 'circle.radius' = 0 must be a number > 0")) << e;
  e = fence_error([](json& d) { d["geoFence"]["circles"][0]["circle"]["radius"] = -3.5; });
  EXPECT_TRUE(has(e, "geoFence.circles[0]: field 'circle.radius' = -3.5")) << e;
  e = fence_error([](json& d) { d["geoFence"]["circles"][0].erase("inclusion"); });
  EXPECT_TRUE(has(e, "geoFence.circles[0]: missing field 'inclusion'")) << e;
  e = fence_error([](json& d) {
    json big = json::array();
    for (int k = 0; k < 60; ++k) big.push_back({47.39 + 0.0001 * k, 8.54 + 0.0001 * (k % 2)});
    d["geoFence"]["polygons"].push_back({{"inclusion", false}, {"polygon", big}});
  });
  EXPECT_TRUE(has(e, "geoFence.polygons[1]: with this area the fence has 64 items")) << e;
  EXPECT_TRUE(has(e, "at most 63")) << e;
  e = fence_error([](json& d) {
    for (int k = 0; k < 6; ++k) d["rallyPoints"]["points"].push_back({47.398, 8.546, 50});
  });
  EXPECT_TRUE(has(e, "rallyPoints: field 'points' has 8 rally points; the board keeps at most 7"))
      << e;
  e = fence_error([](json& d) { d["rallyPoints"]["points"][1] = {47.398, 8.546}; });
  EXPECT_TRUE(has(e, "rallyPoints.points[1]: must be [latitude, longitude, altitude]")) << e;
}

}  // namespace
