// SPDX-License-Identifier: MIT
#include "shared/failsafe/stuck_value_monitor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

namespace {

constexpr std::uint32_t kDtUs = 4000;
constexpr fc::StuckValueConfig kCfg{0.05F, 3.0F, 2'000'000};

TEST(StuckValueMonitor, AFrozenValueIsFoundWhenTheMotionMovedAndTheWindowIsLongEnough) {
  fc::StuckValueMonitor m(kCfg);
  // Motion 1 unit/s: the 3 units come at 3 s, after the 2 s window: detected at 3 s.
  std::uint32_t k = 0;
  for (; k < 2000 && !m.update(kDtUs, 12.0F, 0.004F * static_cast<float>(k)); ++k) {
  }
  ASSERT_TRUE(m.stuck());
  // 3 s / 4 ms (one more for the float ramp's rounding): the bound max(time, t_motion).
  EXPECT_GE(k, 750U);
  EXPECT_LE(k, 751U);
  // Latched.
  EXPECT_TRUE(m.update(kDtUs, 20.0F, 0.0F));
  m.reset();
  EXPECT_FALSE(m.stuck());
}

TEST(StuckValueMonitor, FastMotionWaitsForTheWholeWindow) {
  fc::StuckValueMonitor m(kCfg);
  std::uint32_t k = 0;
  for (; k < 2000 && !m.update(kDtUs, 12.0F, 0.1F * static_cast<float>(k)); ++k) {
  }
  EXPECT_EQ(k, 500U);  // 2 s, the window (the motion had its 3 units at 0.12 s)
}

TEST(StuckValueMonitor, ALiveValueOrAStillVehicleIsNeverStuck) {
  fc::StuckValueMonitor live(kCfg);
  fc::StuckValueMonitor still(kCfg);
  for (std::uint32_t k = 0; k < 10'000; ++k) {
    // Noise of +/- 0.1 (beyond the band) while moving; a frozen value while not moving.
    const float noise = (k % 2 == 0) ? 0.1F : -0.1F;
    EXPECT_FALSE(live.update(kDtUs, 12.0F + noise, 0.01F * static_cast<float>(k)));
    EXPECT_FALSE(still.update(kDtUs, 12.0F, 5.0F));
  }
}

TEST(StuckValueMonitor, NonFiniteInputRestartsTheWindow) {
  fc::StuckValueMonitor m(kCfg);
  for (std::uint32_t k = 0; k < 400; ++k)
    (void)m.update(kDtUs, 12.0F, 0.1F * static_cast<float>(k));
  EXPECT_GT(m.window_us(), 1'000'000U);
  EXPECT_FALSE(m.update(kDtUs, std::nanf(""), 0.0F));
  EXPECT_EQ(m.window_us(), 0U);
  EXPECT_FALSE(m.update(kDtUs, 12.0F, std::nanf("")));
  EXPECT_EQ(m.window_us(), 0U);
}

}  // namespace
