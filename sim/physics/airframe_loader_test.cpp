// SPDX-License-Identifier: MIT
#include "sim/physics/airframe_loader.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

const std::string kShipped = std::string(FWSIM_AIRFRAME_DIR) + "/px4_v1.10_plane.json";

std::string error_of(const nlohmann::json& j) {
  try {
    sim::airframe_from_json(j, "test.json");
  } catch (const sim::AirframeError& e) {
    return e.what();
  }
  return "";
}

TEST(AirframeLoader, ShippedFileIsTheBuiltInDefault) {
  const sim::Airframe a = sim::load_airframe(kShipped);
  EXPECT_EQ(sim::airframe_to_json(a), sim::airframe_to_json(sim::default_airframe()));
  EXPECT_DOUBLE_EQ(a.mass_kg, 1.5);
  EXPECT_DOUBLE_EQ(a.ixx, 0.197563);
  ASSERT_EQ(a.surfaces.size(), 4U);
}

TEST(AirframeLoader, RoundTrips) {
  const sim::Airframe a = sim::default_airframe();
  EXPECT_EQ(sim::airframe_to_json(sim::airframe_from_json(sim::airframe_to_json(a), "x")), sim::airframe_to_json(a));
}

TEST(AirframeLoader, MissingKeyIsNamed) {
  nlohmann::json j = sim::airframe_to_json(sim::default_airframe());
  j["surfaces"][2].erase("cla");
  EXPECT_EQ(error_of(j), "test.json: surfaces[2].cla: missing");
}

TEST(AirframeLoader, UnknownKeyIsATypo) {
  nlohmann::json j = sim::airframe_to_json(sim::default_airframe());
  j["propeller"]["thrust_coef"] = 1.0;
  EXPECT_EQ(error_of(j), "test.json: propeller.thrust_coef: unknown key");
}

TEST(AirframeLoader, BadValuesAreNamedWithTheProblem) {
  nlohmann::json j = sim::airframe_to_json(sim::default_airframe());
  j["mass_kg"] = -1.5;
  EXPECT_NE(error_of(j).find("test.json: mass_kg: must be > 0"), std::string::npos) << error_of(j);

  j = sim::airframe_to_json(sim::default_airframe());
  j["surfaces"][0]["up_frd"] = {0.0, 0.0, -2.0};
  EXPECT_EQ(error_of(j), "test.json: surfaces[0].up_frd: must be a unit vector");

  j = sim::airframe_to_json(sim::default_airframe());
  j["surfaces"][1]["actuator"] = "THR";
  EXPECT_EQ(error_of(j), "test.json: surfaces[1].actuator: must be null or one of AIL_L, AIL_R, ELE, RUD");

  j = sim::airframe_to_json(sim::default_airframe());
  j["inertia_kg_m2"]["ixy"] = 1.0;  // |Ixy| > sqrt(Ixx Iyy): not positive definite
  EXPECT_EQ(error_of(j), "test.json: inertia_kg_m2: inertia tensor must be positive definite");

  j = sim::airframe_to_json(sim::default_airframe());
  j["servos"]["ELE"]["limit_rad"] = "wide";
  EXPECT_EQ(error_of(j), "test.json: servos.ELE.limit_rad: must be a number");
}

TEST(AirframeLoader, UnreadableOrInvalidFileIsNamed) {
  try {
    sim::load_airframe("/nonexistent/plane.json");
    FAIL();
  } catch (const sim::AirframeError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/plane.json: cannot open the file");
  }
  const std::string path = testing::TempDir() + "bad_airframe.json";
  std::ofstream(path) << "{ \"name\": ";
  try {
    sim::load_airframe(path);
    FAIL();
  } catch (const sim::AirframeError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": not valid JSON", 0), 0U) << e.what();
  }
  std::remove(path.c_str());
}

}  // namespace
