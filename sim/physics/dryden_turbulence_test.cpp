// SPDX-License-Identifier: MIT
#include "sim/physics/dryden_turbulence.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

TEST(DrydenTurbulence, IntensityFollowsMilF8785cLowAltitude) {
  // h = 50 m = 164.04 ft: d = 0.177 + 0.000823 * 164.04 = 0.31200
  const auto i = sim::DrydenTurbulence::intensity(15.0, 50.0);
  const double h_ft = 50.0 / 0.3048;
  const double d = 0.177 + 0.000823 * h_ft;
  EXPECT_NEAR(i.sigma_w, 1.5, 1e-12);
  EXPECT_NEAR(i.sigma_u, 1.5 / std::pow(d, 0.4), 1e-12);  // 2.390 m/s
  EXPECT_NEAR(i.sigma_v, i.sigma_u, 1e-12);
  EXPECT_NEAR(i.length_w, 50.0, 1e-9);
  EXPECT_NEAR(i.length_u, h_ft / std::pow(d, 1.2) * 0.3048, 1e-9);  // 202 m
}

TEST(DrydenTurbulence, ZeroIntensityIsCalm) {
  sim::DrydenTurbulence d(0.0);
  sim::Random rng(1);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(d.step(20.0, 15.0, 0.001, rng).norm(), 0.0);
}

TEST(DrydenTurbulence, OutputVarianceIsSigmaSquared) {
  // Low and fast, so the correlation times are short (T_u = 0.46 s, T_w = 0.06 s at 50 m/s).
  const double alt = 3.0;
  const double v = 50.0;
  const auto in = sim::DrydenTurbulence::intensity(10.0, alt);
  sim::DrydenTurbulence d(10.0);
  sim::Random rng(7);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum2 = Eigen::Vector3d::Zero();
  const int n = 1'000'000;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d g = d.step(alt, v, 0.001, rng);
    sum += g;
    sum2 += g.cwiseProduct(g);
  }
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Vector3d var = sum2 / n - mean.cwiseProduct(mean);
  EXPECT_NEAR(std::sqrt(var.x()) / in.sigma_u, 1.0, 0.1);
  EXPECT_NEAR(std::sqrt(var.y()) / in.sigma_v, 1.0, 0.1);
  EXPECT_NEAR(std::sqrt(var.z()) / in.sigma_w, 1.0, 0.1);
}

TEST(DrydenTurbulence, SameSeedSameGusts) {
  sim::DrydenTurbulence a(8.0), b(8.0), c(8.0);
  sim::Random ra(42), rb(42), rc(43);
  bool differs = false;
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Vector3d ga = a.step(30.0, 15.0, 0.001, ra);
    const Eigen::Vector3d gb = b.step(30.0, 15.0, 0.001, rb);
    const Eigen::Vector3d gc = c.step(30.0, 15.0, 0.001, rc);
    ASSERT_EQ(ga, gb);
    differs = differs || ga != gc;
  }
  EXPECT_TRUE(differs);
}

TEST(Random, GaussianHasUnitVariance) {
  sim::Random r(3);
  double s = 0.0, s2 = 0.0;
  const int n = 200'000;
  for (int k = 0; k < n; ++k) {
    const double x = r.gaussian();
    s += x;
    s2 += x * x;
  }
  EXPECT_NEAR(s / n, 0.0, 0.01);
  EXPECT_NEAR(s2 / n, 1.0, 0.01);
}

}  // namespace
