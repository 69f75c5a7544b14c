// SPDX-License-Identifier: MIT
// Determinism: zero wind and noise off flies exactly the same twice; with noise and turbulence
// the same seed writes a byte-identical log and another seed a different one.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "scenario_fixture.hpp"
#include "sim/sitl/missions.hpp"

namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

sim::TruthState fly_clean() {
  const auto mission = sim::sitl::rectangle_mission();
  auto app = scenario::flight_app(mission);
  sim::sitl::Scenario sc;
  sc.sensor_noise = false;
  sc.duration_s = 40.0;
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), *app, mission);
  run.run();
  return run.truth();
}

std::string fly_logged(std::uint64_t seed, const std::string& path) {
  const auto mission = sim::sitl::rectangle_mission();
  auto app = scenario::flight_app(mission);
  sim::sitl::Scenario sc;
  sc.seed = seed;
  sc.duration_s = 40.0;
  sc.wind_ned = {2.0, -1.0, 0.0};
  sc.turbulence_w20_m_s = 4.0;
  sc.failure_switch = {{20'000'000, 30'000'000}};
  {
    sim::sitl::CsvLogWriter log(path);
    sim::sitl::SitlRunner run(sc, sim::default_airframe(), *app, mission, &log);
    run.run();
  }
  return read_file(path);
}

TEST(Repeatability, ZeroWindNoiseOffIsExactlyRepeatable) {
  const sim::TruthState a = fly_clean();
  const sim::TruthState b = fly_clean();
  EXPECT_EQ(a.time_us, 40'000'000U);
  EXPECT_EQ(a.pos_ned, b.pos_ned);  // bitwise equal doubles
  EXPECT_EQ(a.vel_ned, b.vel_ned);
  EXPECT_EQ(a.q_nb.coeffs(), b.q_nb.coeffs());
  EXPECT_GT(-a.pos_ned.z(), 20.0) << "it really flew";
}

TEST(Repeatability, SameSeedByteIdenticalLogsOtherSeedDifferent) {
  const std::string dir = testing::TempDir();
  const std::string a = fly_logged(5, dir + "fwsim_seed5_a.csv");
  const std::string b = fly_logged(5, dir + "fwsim_seed5_b.csv");
  const std::string c = fly_logged(6, dir + "fwsim_seed6.csv");
  ASSERT_GT(a.size(), 100'000U);
  EXPECT_TRUE(a == b) << "same seed, same bytes";
  EXPECT_FALSE(a == c) << "another seed, other noise and gusts";
  std::remove((dir + "fwsim_seed5_a.csv").c_str());
  std::remove((dir + "fwsim_seed5_b.csv").c_str());
  std::remove((dir + "fwsim_seed6.csv").c_str());
}

}  // namespace
