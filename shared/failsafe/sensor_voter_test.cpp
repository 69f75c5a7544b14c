// SPDX-License-Identifier: MIT
#include "shared/failsafe/sensor_voter.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <limits>

namespace {

constexpr std::uint64_t kTickUs = 4000;

std::array<float, 3> live(std::uint32_t k, float offset) {
  const float t = static_cast<float>(k) * 1e-3F;
  return {offset + t, offset - 2.0F * t, offset + 0.5F * t};
}

/// Ticks k0..k1-1 of two live sensors (sensor 0 given by `zero` when set), voting each tick.
template <typename Zero>
void run(fc::SensorVoter& v, std::uint32_t k0, std::uint32_t k1, Zero zero) {
  for (std::uint32_t k = k0; k < k1; ++k) {
    const std::uint64_t t = std::uint64_t{k} * kTickUs;
    zero(v, k, t);
    v.put(1, t, live(k, 0.2F));
    v.vote(t);
  }
}
void live0(fc::SensorVoter& v, std::uint32_t k, std::uint64_t t) {
  v.put(0, t, live(k, 0.1F));
}

TEST(SensorVoter, KeepsThePrimaryWhileItIsHealthy) {
  fc::SensorVoter v;
  run(v, 1, 1000, live0);
  EXPECT_EQ(v.selected(), 0U);
  EXPECT_EQ(v.failover_count(), 0U);
  EXPECT_FALSE(v.failed(0));
  EXPECT_FALSE(v.failed(1));
  EXPECT_FALSE(v.all_failed());
  EXPECT_EQ(v.first_failure_us(), 0U);
}

TEST(SensorVoter, AStaleSensorFailsOverOnItsThirtyFourthRepeatAndNeverBack) {
  fc::SensorVoter v;
  run(v, 1, 100, live0);
  const std::array<float, 3> frozen = live(100, 0.1F);
  std::uint32_t switched_at = 0;
  for (std::uint32_t k = 100; k < 200 && switched_at == 0; ++k) {
    run(v, k, k + 1,
        [&](fc::SensorVoter& w, std::uint32_t, std::uint64_t t) { w.put(0, t, frozen); });
    if (v.selected() == 1U) switched_at = k;
  }
  // The first frozen sample (k = 100) may differ from the one before; 34 repeats follow.
  EXPECT_EQ(switched_at, 100U + fc::StaleSampleMonitor::samples_to_stale({}));
  EXPECT_EQ(v.faults(0), fc::voter_fault::kStale);
  EXPECT_EQ(v.failover_count(), 1U);
  EXPECT_EQ(v.last_failover_us(), std::uint64_t{switched_at} * kTickUs);
  EXPECT_EQ(v.first_failure_us(), std::uint64_t{switched_at} * kTickUs);
  EXPECT_EQ(v.first_failed(), 0U);
  // Sensor 0 comes back live: it is not taken again, nor counted again.
  run(v, 200, 1000, live0);
  EXPECT_EQ(v.selected(), 1U);
  EXPECT_TRUE(v.failed(0));
  EXPECT_EQ(v.failover_count(), 1U);
}

TEST(SensorVoter, ANonFiniteSampleFailsOverAtOnce) {
  fc::SensorVoter v;
  run(v, 1, 100, live0);
  run(v, 100, 101, [](fc::SensorVoter& w, std::uint32_t k, std::uint64_t t) {
    std::array<float, 3> s = live(k, 0.1F);
    s[2] = std::numeric_limits<float>::quiet_NaN();
    w.put(0, t, s);
  });
  EXPECT_EQ(v.selected(), 1U);
  EXPECT_EQ(v.faults(0), fc::voter_fault::kNonFinite);
  EXPECT_EQ(v.failover_count(), 1U);
  EXPECT_EQ(v.last_failover_us(), 100U * kTickUs);
}

TEST(SensorVoter, ASilentSensorTimesOutAfterTwentyMilliseconds) {
  fc::SensorVoter v;
  run(v, 1, 100, live0);
  // Sensor 0's last sample at tick 99; silent from tick 100 on. 20 ms = 5 ticks is still in
  // time, the sixth is late.
  std::uint32_t switched_at = 0;
  for (std::uint32_t k = 100; k < 120 && switched_at == 0; ++k) {
    run(v, k, k + 1, [](fc::SensorVoter&, std::uint32_t, std::uint64_t) {});
    if (v.selected() == 1U) switched_at = k;
  }
  EXPECT_EQ(switched_at, 99U + 6U);
  EXPECT_EQ(v.faults(0), fc::voter_fault::kTimeout);
  run(v, 120, 200, live0);  // back: not taken again
  EXPECT_EQ(v.selected(), 1U);
  EXPECT_EQ(v.failover_count(), 1U);
}

TEST(SensorVoter, BothFailedIsReportedAndTheLastSelectedStays) {
  fc::SensorVoter v;
  run(v, 1, 100, live0);
  run(v, 100, 101, [](fc::SensorVoter& w, std::uint32_t, std::uint64_t t) {
    const std::array<float, 3> inf{std::numeric_limits<float>::infinity(), 0.0F, 0.0F};
    w.put(0, t, inf);
  });
  ASSERT_EQ(v.selected(), 1U);
  EXPECT_FALSE(v.all_failed());
  // Sensor 1 goes silent too: nothing is left to fail over to.
  for (std::uint32_t k = 101; k < 120; ++k) v.vote(std::uint64_t{k} * kTickUs);
  EXPECT_TRUE(v.failed(1));
  EXPECT_EQ(v.faults(1), fc::voter_fault::kTimeout);
  EXPECT_TRUE(v.all_failed());
  EXPECT_EQ(v.selected(), 1U);
  EXPECT_EQ(v.failover_count(), 1U);
  EXPECT_EQ(v.first_failed(), 0U);
}

TEST(SensorVoter, OneSensorFailingHasNothingToFailOverTo) {
  // HIL's one IMU: sensor 1 never delivers. A stale sensor 0 is reported, and stays selected.
  fc::SensorVoter v;
  const std::array<float, 3> frozen{0.1F, 0.2F, 0.3F};
  for (std::uint32_t k = 1; k < 100; ++k) {
    v.put(0, std::uint64_t{k} * kTickUs, frozen);
    v.vote(std::uint64_t{k} * kTickUs);
  }
  EXPECT_TRUE(v.failed(0));
  EXPECT_FALSE(v.present(1));
  EXPECT_TRUE(v.all_failed());
  EXPECT_EQ(v.selected(), 0U);
  EXPECT_EQ(v.failover_count(), 0U);
}

TEST(SensorVoter, ALateSecondarySelectedFirstIsNoFailover) {
  // Sensor 0 never delivers: sensor 1 is taken without a failover.
  fc::SensorVoter v;
  run(v, 1, 10, [](fc::SensorVoter&, std::uint32_t, std::uint64_t) {});
  EXPECT_EQ(v.selected(), 1U);
  EXPECT_EQ(v.failover_count(), 0U);
  EXPECT_FALSE(v.all_failed());
}

}  // namespace
