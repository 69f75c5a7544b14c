// SPDX-License-Identifier: MIT
#include "sim/physics/sensor_suite.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/physics/atmosphere.hpp"

namespace {

TEST(Atmosphere, IsaTableValues) {
  // ISA tables: 101325 Pa / 1.2250 kg/m^3 at 0 m; 89875 Pa / 1.1117 kg/m^3 at 1000 m.
  EXPECT_NEAR(sim::Atmosphere::pressure_pa(0.0), 101325.0, 1e-6);
  EXPECT_NEAR(sim::Atmosphere::density(0.0), 1.2250, 1e-3);
  EXPECT_NEAR(sim::Atmosphere::pressure_pa(1000.0), 89875.0, 5.0);
  EXPECT_NEAR(sim::Atmosphere::density(1000.0), 1.1117, 1e-3);
}

sim::TruthState flying(std::uint64_t t_us) {
  sim::TruthState t;
  t.time_us = t_us;
  t.pos_ned = {15.0 * static_cast<double>(t_us) * 1e-6, 0.0, -100.0};
  t.vel_ned = {15.0, 0.0, 0.0};
  t.rates_frd = {0.1, -0.2, 0.3};
  t.accel_frd = {0.5, 0.0, -9.8};
  t.density = sim::Atmosphere::density(100.0);
  return t;
}

TEST(SensorSuite, NoiseOffReportsTheTruth) {
  sim::SensorSuite::Config cfg;
  cfg.noise = false;
  sim::SensorSuite s(cfg, 1);
  const auto& out = s.update(flying(0), 0.004);
  EXPECT_EQ(out.gyro_frd, Eigen::Vector3d(0.1, -0.2, 0.3));
  EXPECT_EQ(out.accel_frd, Eigen::Vector3d(0.5, 0.0, -9.8));
  EXPECT_EQ(out.gyro1_frd, out.gyro_frd);
  EXPECT_EQ(out.accel1_frd, out.accel_frd);
  EXPECT_NEAR(out.baro_alt_m, 100.0, 1e-6);
  // Pitot: 0.5 rho u^2 with u = 15 m/s.
  EXPECT_NEAR(out.diff_pressure_pa, 0.5 * sim::Atmosphere::density(100.0) * 225.0, 1e-9);
  // Level, facing north: the body field is the earth field.
  EXPECT_NEAR((out.mag_frd - cfg.earth_field_ned).norm(), 0.0, 1e-12);
}

TEST(SensorSuite, GpsAtFiveHertzReportsTheStateOneDelayEarlier) {
  sim::SensorSuite::Config cfg;
  cfg.noise = false;
  sim::SensorSuite s(cfg, 1);
  int fixes = 0;
  for (std::uint64_t t = 0; t < 2'000'000; t += 4000) {
    const auto& out = s.update(flying(t), 0.004);
    if (!out.gps_fresh) continue;
    ++fixes;
    if (t >= 100'000) {
      EXPECT_NEAR(out.gps_pos_ned.x(), 15.0 * static_cast<double>(t - 100'000) * 1e-6, 1e-9) << t;
    }
  }
  EXPECT_EQ(fixes, 10);  // 2 s at 5 Hz
}

TEST(SensorSuite, GyroWhiteNoiseMatchesTheDensity) {
  sim::SensorSuite::Config cfg;
  cfg.noise_params.gyro_random_walk = 0.0;  // isolate the white noise
  sim::SensorSuite s(cfg, 5);
  double sum = 0.0, sum2 = 0.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double e =
        s.update(flying(static_cast<std::uint64_t>(k) * 4000), 0.004).gyro_frd.x() - 0.1;
    sum += e;
    sum2 += e * e;
  }
  // sigma = 3.394e-4 rad/s/sqrt(Hz) * sqrt(250 Hz) = 5.366e-3 rad/s
  const double sd = std::sqrt(sum2 / n - (sum / n) * (sum / n));
  EXPECT_NEAR(sd / (3.394e-4 * std::sqrt(250.0)), 1.0, 0.05);
}

TEST(SensorSuite, TheSecondImuHasItsOwnNoiseOfTheSameDensity) {
  sim::SensorSuite::Config cfg;
  cfg.noise_params.gyro_random_walk = 0.0;
  sim::SensorSuite s(cfg, 5);
  double sum = 0.0, sum2 = 0.0, cross = 0.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const auto& out = s.update(flying(static_cast<std::uint64_t>(k) * 4000), 0.004);
    const double e1 = out.gyro1_frd.x() - 0.1;
    sum += e1;
    sum2 += e1 * e1;
    cross += e1 * (out.gyro_frd.x() - 0.1);
  }
  const double var = sum2 / n - (sum / n) * (sum / n);
  EXPECT_NEAR(std::sqrt(var) / (3.394e-4 * std::sqrt(250.0)), 1.0, 0.05);
  // Independent of the first IMU's: their correlation is sampling noise (1/sqrt(n) = 0.007).
  EXPECT_LT(std::abs(cross / n) / var, 0.03);
}

TEST(SensorSuite, TheSecondImuLeavesTheOtherSensorsStreamAlone) {
  // The first IMU and every other sensor draw from the suite's stream as before the second IMU:
  // a suite's first IMU sample is the seed's first draws, whatever the second IMU drew.
  sim::SensorSuite a({}, 9);
  sim::Random r(9);
  const sim::SensorNoise n{};
  const auto& sa = a.update(flying(4000), 0.004);
  const double walk = n.gyro_random_walk * std::sqrt(0.004);
  const double bias_x = walk * r.gaussian();
  EXPECT_NE(sa.gyro1_frd, sa.gyro_frd);
  r.gaussian();
  r.gaussian();
  for (int k = 0; k < 3; ++k) r.gaussian();  // the accelerometer's walk
  const double white_x = n.gyro_noise_density * std::sqrt(250.0) * r.gaussian();
  EXPECT_EQ(sa.gyro_frd.x(), 0.1 + bias_x + white_x);
}

TEST(SensorSuite, SameSeedSameSamples) {
  sim::SensorSuite a({}, 9), b({}, 9), c({}, 10);
  const auto& sa = a.update(flying(4000), 0.004);
  const auto& sb = b.update(flying(4000), 0.004);
  const auto& sc = c.update(flying(4000), 0.004);
  EXPECT_EQ(sa.gyro_frd, sb.gyro_frd);
  EXPECT_NE(sa.gyro_frd, sc.gyro_frd);
}

}  // namespace
