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
  EXPECT_EQ(sim::airframe_to_json(sim::airframe_from_json(sim::airframe_to_json(a), "x")),
            sim::airframe_to_json(a));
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
  EXPECT_EQ(error_of(j),
            "test.json: surfaces[1].actuator: must be null or one of AIL_L, AIL_R, ELE, RUD");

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
    EXPECT_EQ(std::string(e.what()), "/nonexistent/plane.json: no such file");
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

TEST(AirframeLoader, PhysicallyMeaninglessValuesAreRefusedWithTheirKey) {
  // Each of these passed the old checks and made ODE assert (abort) or every torque infinite.
  const auto with = [](auto&& edit) {
    nlohmann::json j = sim::airframe_to_json(sim::default_airframe());
    edit(j);
    return error_of(j);
  };
  EXPECT_EQ(with([](auto& j) { j["mass_kg"] = 1e-300; }),
            "test.json: mass_kg: 1e-300 kg is outside [0.01, 10000] kg");
  EXPECT_EQ(with([](auto& j) {
              for (const char* k : {"ixx", "iyy", "izz"}) j["inertia_kg_m2"][k] = 1e-300;
            }),
            "test.json: inertia_kg_m2.ixx: 1e-300 kg m^2 is outside [1e-07, 1e+06] kg m^2");
  EXPECT_EQ(with([](auto& j) {
              j["surfaces"][1]["cp_frd_m"] = {1e308, 0.0, 0.0};
            }),
            "test.json: surfaces[1].cp_frd_m: component 0 = 1e+308 m is beyond +-100 m of the CG");
  EXPECT_EQ(
      with([](auto& j) { j["inertia_kg_m2"]["izz"] = 1.0; }),  // > ixx + iyy
      "test.json: inertia_kg_m2: principal moments 0.145893, 0.197563, 1 kg m^2 break the triangle "
      "inequality (no mass distribution has them)");
  EXPECT_EQ(with([](auto& j) { j["surfaces"][0]["cm0"] = 1e300; }),
            "test.json: surfaces[0].cm0: 1e+300 is outside [-5, 5]");
  EXPECT_EQ(with([](auto& j) { j["propeller"]["thrust_coeff"] = 0.5; }),
            "test.json: propeller.thrust_coeff: static thrust k w_max^2 is 416384 times the "
            "weight, at most 100");
  EXPECT_EQ(with([](auto& j) { j["propeller"]["tau_up_s"] = 1e-300; }),
            "test.json: propeller.tau_up_s: 1e-300 s is outside [0.0001, 100] s");
  EXPECT_EQ(with([](auto& j) {
              j["contact"]["box_size_m"] = {0.8, 1e-300, 0.1};
            }),
            "test.json: contact.box_size_m[1]: 1e-300 m is outside [0.001, 100] m");
  EXPECT_EQ(with([](auto& j) { j["servos"]["RUD"]["rate_rad_s"] = 1e300; }),
            "test.json: servos.RUD.rate_rad_s: 1e+300 rad/s is outside [0.001, 1000] rad/s");
}

TEST(AirframeLoader, FileProblemsAreErrorsNotAborts) {
  const std::string dir = testing::TempDir();
  const auto error_loading = [](const std::string& path) {
    try {
      sim::load_airframe(path);
    } catch (const sim::AirframeError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  std::string text = sim::airframe_to_json(sim::default_airframe()).dump();
  text.replace(text.find("\"mass_kg\":1.5"), 14, "\"mass_kg\":1e309");
  const std::string path = dir + "/huge_mass.json";
  std::ofstream(path) << text;
  EXPECT_EQ(error_loading(path).rfind(
                path + ": mass_kg: number 1e309 is beyond the range of a double", 0),
            0U)
      << error_loading(path);
  EXPECT_EQ(error_loading(dir), dir + ": is a directory, not a file");
  const std::string deep = dir + "/deep.json";
  std::ofstream(deep) << "{\"surfaces\": " << std::string(100000, '[') << std::string(100000, ']')
                      << "}";
  const std::string e = error_loading(deep);
  EXPECT_NE(e.find("nested deeper than 64 levels"), std::string::npos) << e.substr(0, 300);
  EXPECT_LT(e.size(), 300U);
  std::remove(path.c_str());
  std::remove(deep.c_str());
}

}  // namespace
