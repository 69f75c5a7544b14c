// SPDX-License-Identifier: MIT
#include "shared/failsafe/airspeed_monitor.hpp"

#include <gtest/gtest.h>

#include <cstdint>

namespace {

constexpr std::uint32_t kDtUs = 4000;

TEST(AirspeedMonitor, TestRatioOverTheLimitForThreeSecondsInhibits) {
  fc::AirspeedMonitor m;
  // A live airspeed (changing) so that only the ratio rule can fire.
  std::uint32_t k = 0;
  const auto live = [&k] { return 15.0F + 0.1F * static_cast<float>(k % 7); };
  for (; k < 500; ++k) EXPECT_FALSE(m.update(kDtUs, live(), 15.0F, 0.9F));
  // A ratio above 1.0 for 2.9 s, interrupted: nothing.
  for (std::uint32_t i = 0; i < 725; ++i, ++k) EXPECT_FALSE(m.update(kDtUs, live(), 15.0F, 1.5F));
  EXPECT_FALSE(m.update(kDtUs, live(), 15.0F, 1.0F));  // exactly the limit is not above it
  std::uint32_t n = 0;
  for (; n < 2000 && !m.update(kDtUs, live(), 15.0F, 1.5F); ++n, ++k) {
  }
  EXPECT_EQ(n + 1U, 750U);  // the 750th update reaches 3 s
  EXPECT_TRUE(m.use_inhibit());
  EXPECT_EQ(m.fault(), fc::AirspeedFault::Innovation);
}

TEST(AirspeedMonitor, BlockedPitotInhibitsOnceTheGroundSpeedMoved) {
  fc::AirspeedMonitor m;
  std::uint32_t k = 0;
  // Ground speed ramps 1 m/s per s: 2 m/s after 2 s, the window's length too.
  for (; k < 2000 && !m.update(kDtUs, 14.0F, 15.0F + 0.004F * static_cast<float>(k), 0.2F); ++k) {
  }
  EXPECT_EQ(m.fault(), fc::AirspeedFault::Stuck);
  EXPECT_LE(k, 501U);
  EXPECT_GE(k, 499U);
}

TEST(AirspeedMonitor, HealthyAirspeedInAllConditionsNeverInhibits) {
  fc::AirspeedMonitor m;
  for (std::uint32_t k = 0; k < 25'000; ++k) {
    const float gs = 15.0F + 5.0F * static_cast<float>((k / 500) % 2);  // turns in wind
    const float ias = 15.0F + 0.05F * static_cast<float>(k % 3);
    EXPECT_FALSE(m.update(kDtUs, ias, gs, 0.5F));
  }
}

}  // namespace
