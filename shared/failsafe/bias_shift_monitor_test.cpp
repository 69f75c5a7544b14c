// SPDX-License-Identifier: MIT
#include "shared/failsafe/bias_shift_monitor.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace {

constexpr std::uint32_t kDtUs = 4000;
constexpr fc::BiasShiftConfig kCfg{0.006F, 60'000'000};

TEST(BiasShiftMonitor, AStepIsFoundWithinTheBoundAndASlowWalkIsFollowed) {
  // A step of 0.02 on y learned with a 10 s time constant, as an estimator would.
  fc::BiasShiftMonitor m(kCfg);
  const float x0 = 0.003F;
  for (int k = 0; k < 2500; ++k)
    ASSERT_FALSE(m.update(kDtUs, std::array<float, 3>{0.0F, x0, 0.0F}));
  const double c0 = static_cast<double>(std::fabs(m.reference(1) - x0));
  double decay = 1.0;  // (1 - a)^n
  const double a = static_cast<double>(m.weight(kDtUs));
  std::uint32_t fired = 0, bound = 0;
  double max_dx = 0.0;
  for (std::uint32_t n = 1; n < 20'000 && (fired == 0 || bound == 0); ++n) {
    const double t = n * kDtUs * 1e-6;
    const double dx = 0.02 * (1.0 - std::exp(-t / 10.0));
    max_dx = std::max(max_dx, dx);
    decay *= 1.0 - a;
    const bool shifted =
        m.update(kDtUs, std::array<float, 3>{0.0F, x0 + static_cast<float>(dx), 0.0F});
    if (shifted && fired == 0) fired = n;
    if (bound == 0 && dx - (1.0 - decay) * max_dx - decay * c0 > 0.006) bound = n;
  }
  ASSERT_NE(fired, 0U);
  EXPECT_LE(fired, bound);
  // 0.006 of 0.02 learned at 10 s time constant: about 3.6 s plus what the reference followed.
  EXPECT_GT(fired * kDtUs, 3'000'000U);
  EXPECT_LT(fired * kDtUs, 6'000'000U);
  EXPECT_TRUE(m.shifted());
  m.reset();
  EXPECT_FALSE(m.shifted());

  // A ramp trails its reference by at most rate * tau: 5e-5 per s for 300 s (0.015 in all) stays
  // 0.003 behind, under the threshold.
  fc::BiasShiftMonitor walk(kCfg);
  for (std::uint32_t n = 0; n < 75'000; ++n) {
    const float v = 5e-5F * static_cast<float>(n) * 4e-3F;
    ASSERT_FALSE(walk.update(kDtUs, std::array<float, 3>{v, -v, 0.0F})) << n;
  }
}

TEST(BiasShiftMonitor, ANonFiniteEstimateRestartsTheReference) {
  fc::BiasShiftMonitor m(kCfg);
  const float q = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(m.update(kDtUs, std::array<float, 3>{0.0F, 0.0F, 0.0F}));
  EXPECT_FALSE(m.update(kDtUs, std::array<float, 3>{q, 0.0F, 0.0F}));
  // The next finite estimate is the new reference: a jump across the gap is not a shift.
  EXPECT_FALSE(m.update(kDtUs, std::array<float, 3>{0.05F, 0.05F, 0.05F}));
  EXPECT_FALSE(m.update(kDtUs, std::array<float, 3>{0.05F, 0.05F, 0.05F}));
  EXPECT_FLOAT_EQ(m.reference(2), 0.05F);
  // Without the gap the same jump is one at once.
  EXPECT_TRUE(m.update(kDtUs, std::array<float, 3>{0.05F, 0.05F, 0.0F}));
  EXPECT_TRUE(m.update(kDtUs, std::array<float, 3>{0.05F, 0.05F, 0.05F}));  // latched
}

}  // namespace
