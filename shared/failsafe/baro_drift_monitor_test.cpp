// SPDX-License-Identifier: MIT
#include "shared/failsafe/baro_drift_monitor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

namespace {

constexpr std::uint32_t kGpsDtUs = 200'000;  // 5 Hz

TEST(BaroDriftMonitor, TheLimitIsTheBaroGateOnBothNoises) {
  const fc::BaroDriftConfig c;
  EXPECT_NEAR(c.limit_m(), 5.0F * std::sqrt(4.0F + 0.5625F), 1e-4F);  // 10.68 m
}

TEST(BaroDriftMonitor, ADriftIsFoundWhenTheHighPassedResidualPassesTheLimit) {
  fc::BaroDriftMonitor m;
  // A 30 m offset (the datum) is learned, not a fault; then 0.5 m/s from t = 10 s.
  const float r = 0.5F, tau = 100.0F;
  const float limit = fc::BaroDriftConfig{}.limit_m();
  const float expected_s = 10.0F - tau * std::log(1.0F - limit / (r * tau)) + 1.0F;  // 35.0 s
  float t_s = 0.0F;
  for (int k = 0; k < 1000; ++k) {
    t_s = 0.2F * static_cast<float>(k);
    const float height = 40.0F + 3.0F * std::sin(0.1F * t_s);  // climbing and sinking
    const float drift = t_s > 10.0F ? r * (t_s - 10.0F) : 0.0F;
    if (m.update(kGpsDtUs, height + 30.0F + drift, height)) break;
  }
  ASSERT_TRUE(m.failed());
  EXPECT_NEAR(t_s, expected_s, 0.45F);  // the first-order filter's discretisation, one sample
}

TEST(BaroDriftMonitor, NoiseASlowDriftOrAGapIsNoFault) {
  fc::BaroDriftMonitor m;
  std::uint32_t seed = 1;
  const auto noise = [&seed] {  // +-2 m uniform, a deterministic LCG
    seed = seed * 1664525U + 1013904223U;
    return 4.0F * (static_cast<float>(seed >> 8) / 16777216.0F - 0.5F);
  };
  for (int k = 0; k < 3000; ++k) {  // 600 s
    const float t_s = 0.2F * static_cast<float>(k);
    // 0.05 m/s: r tau = 5 m, under the limit (the weather, not a fault).
    const float gps = k % 100 < 10 ? std::numeric_limits<float>::quiet_NaN() : 40.0F;
    EXPECT_FALSE(m.update(kGpsDtUs, 40.0F + 0.05F * t_s + noise(), gps)) << k;
  }
  EXPECT_LT(std::abs(m.residual_m()), 8.0F);
}

}  // namespace
