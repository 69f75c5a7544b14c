// SPDX-License-Identifier: MIT
#include "shared/failsafe/stale_sample_monitor.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace {

std::array<float, 3> live(std::uint32_t k) {
  const float t = static_cast<float>(k) * 1e-3F;
  return {0.01F + t, -0.02F + 2.0F * t, 0.03F - t};
}

TEST(StaleSampleMonitor, AFrozenSensorIsStaleAtItsThirtyFourthRepeat) {
  fc::StaleSampleMonitor m;
  for (std::uint32_t k = 0; k < 500; ++k) ASSERT_FALSE(m.update(live(k)));
  const std::array<float, 3> frozen = live(500);
  EXPECT_FALSE(m.update(frozen));  // the first frozen sample differs from the one before
  std::uint32_t repeats = 0;
  while (!m.update(frozen) && repeats < 1000) ++repeats;
  ++repeats;  // the repeat that made it stale
  EXPECT_EQ(repeats, 34U);
  EXPECT_EQ(repeats, fc::StaleSampleMonitor::samples_to_stale({}));
  EXPECT_EQ(m.equal_count(), 102U);
  // Latched, even once the sensor comes back.
  EXPECT_TRUE(m.update(live(3)));
  m.reset();
  EXPECT_FALSE(m.stale());
  EXPECT_EQ(m.equal_count(), 0U);
}

TEST(StaleSampleMonitor, OneOrTwoStuckAxesBesideALiveOneAreNeverStale) {
  // PX4's counter is cleared by every axis that differs: x and y stuck, z live leaves it at 0;
  // z stuck after live x and y reaches 1 each sample.
  fc::StaleSampleMonitor xy;
  fc::StaleSampleMonitor z;
  for (std::uint32_t k = 0; k < 2000; ++k) {
    const std::array<float, 3> l = live(k);
    EXPECT_FALSE(xy.update(std::array<float, 3>{1.0F, 2.0F, l[2]}));
    EXPECT_FALSE(z.update(std::array<float, 3>{l[0], l[1], 3.0F}));
  }
  EXPECT_EQ(xy.equal_count(), 0U);
  EXPECT_EQ(z.equal_count(), 1U);
}

TEST(StaleSampleMonitor, ASampleThatChangesByLessThanTheToleranceIsARepeat) {
  fc::StaleSampleMonitor m;
  std::array<float, 3> s{0.5F, 0.5F, 0.5F};
  std::uint32_t k = 0;
  // 0.5 + 1e-7 steps: each smaller than PX4's 1e-6 tolerance.
  for (; k < 200 && !m.update(s); ++k) {
    for (float& v : s) v += 1e-7F;
  }
  EXPECT_EQ(k, 34U);  // the first sample plus 34 repeats: stale on the 35th update
}

TEST(StaleSampleMonitor, NonFiniteSamplesAndACustomThreshold) {
  fc::StaleSampleMonitor nan;
  const float q = std::numeric_limits<float>::quiet_NaN();
  for (int k = 0; k < 500; ++k) EXPECT_FALSE(nan.update(std::array<float, 3>{q, q, q}));
  // A threshold of 2: three equal axes on the second sample make 3 > 2.
  fc::StaleSampleMonitor tight({2});
  EXPECT_FALSE(tight.update(std::array<float, 3>{1.0F, 1.0F, 1.0F}));
  EXPECT_TRUE(tight.update(std::array<float, 3>{1.0F, 1.0F, 1.0F}));
  EXPECT_EQ(fc::StaleSampleMonitor::samples_to_stale({2}), 1U);
}

TEST(StaleSampleMonitor, CountsAsPx4sLoopOverTheAxes) {
  // PX4's rule literally (each axis in order: equal adds one, differing clears) against the
  // monitor, which tests the axes from the last back: the same count after every sample, over
  // samples whose axes repeat, move by less than the tolerance, move, or are NaN.
  struct Px4Loop {
    float last[3] = {0.0F, 0.0F, 0.0F};
    std::uint32_t count = 0;
    bool started = false;
    void update(const std::array<float, 3>& v) {
      for (unsigned k = 0; k < 3; ++k) {
        if (started && std::fabs(last[k] - v[k]) < 1e-6F) {
          ++count;
        } else {
          count = 0;
        }
        last[k] = v[k];
      }
      started = true;
    }
  };
  fc::StaleSampleMonitor m(fc::StaleSampleConfig{1000});
  Px4Loop ref;
  std::array<float, 3> v{0.5F, -0.25F, 1e-7F};
  std::uint32_t lcg = 12345;
  for (int n = 0; n < 5000; ++n) {
    for (float& x : v) {
      lcg = lcg * 1664525U + 1013904223U;
      switch (lcg >> 29U) {
        case 0:
          x += 0.01F;
          break;
        case 1:
          x += 4e-7F;  // within the tolerance near these magnitudes
          break;
        case 2:
          x = n % 97 == 0 ? std::nanf("") : x;
          break;
        default:
          break;  // repeats
      }
      if (std::isnan(x) && (lcg & 1U) != 0U) x = 0.125F;
    }
    m.update(v);
    ref.update(v);
    ASSERT_EQ(m.equal_count(), ref.count) << "sample " << n;
  }
}

}  // namespace
