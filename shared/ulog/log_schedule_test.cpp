// SPDX-License-Identifier: MIT
#include "shared/ulog/log_schedule.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace fc::ulog {
namespace {

constexpr std::uint64_t kTickUs = 4'000;  // the 250 Hz control tick

/// Times (us) at which `topic` is due over `ticks` ticks of kTickUs from time 0.
std::vector<std::uint64_t> due_times(LogSchedule s, LoggedTopic topic, std::uint64_t ticks) {
  std::vector<std::uint64_t> out;
  for (std::uint64_t k = 0; k < ticks; ++k) {
    if (LogSchedule::has(s.due(k * kTickUs), topic)) out.push_back(k * kTickUs);
  }
  return out;
}

TEST(LogSchedule, Px4V110DefaultProfileIntervals) {
  // PX4 v1.10 logger, default profile, in ms: the values this table exists to carry.
  const LogSchedule s{123'000};
  EXPECT_EQ(s.interval_us(LoggedTopic::VehicleAttitude), 50'000U);
  EXPECT_EQ(s.interval_us(LoggedTopic::VehicleAngularVelocity), 20'000U);
  EXPECT_EQ(s.interval_us(LoggedTopic::VehicleAttitudeSetpoint), 100'000U);
  EXPECT_EQ(s.interval_us(LoggedTopic::VehicleRatesSetpoint), 20'000U);
  EXPECT_EQ(s.interval_us(LoggedTopic::VehicleLocalPosition), 100'000U);
  EXPECT_EQ(s.interval_us(LoggedTopic::VehicleGlobalPosition), 200'000U);
  EXPECT_EQ(s.interval_us(LoggedTopic::VehicleGpsPosition), 0U);
  EXPECT_EQ(s.interval_us(LoggedTopic::VehicleStatus), 200'000U);
  EXPECT_EQ(s.interval_us(LoggedTopic::Airspeed), 200'000U);
  EXPECT_EQ(s.interval_us(LoggedTopic::SensorCombined), 100'000U);
  EXPECT_EQ(s.interval_us(LoggedTopic::ActuatorOutputs), 100'000U);
  EXPECT_EQ(s.interval_us(LoggedTopic::EstimatorStatus), 200'000U);
  // The testbed's own topics take the caller's interval.
  EXPECT_EQ(s.interval_us(LoggedTopic::ActuatorNormalised), 123'000U);
  EXPECT_EQ(s.interval_us(LoggedTopic::RcacStatus), 123'000U);
}

TEST(LogSchedule, IntervalOnTheTickGridIsExact) {
  // 100 ms = 25 ticks: every 25th tick from time 0.
  const std::vector<std::uint64_t> t =
      due_times(LogSchedule{100'000}, LoggedTopic::VehicleLocalPosition, 101);
  ASSERT_EQ(t.size(), 5U);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_EQ(t[i], i * 100'000U);
}

TEST(LogSchedule, IntervalOffTheTickGridIsWrittenOnTheFirstTickAtOrAfterEachDueTime) {
  // 50 ms is 12.5 ticks: due 0, 50, 100, 150 ms; written at 0, 52, 100, 152 ms.
  const std::vector<std::uint64_t> t =
      due_times(LogSchedule{100'000}, LoggedTopic::VehicleAttitude, 39);
  EXPECT_EQ(t, (std::vector<std::uint64_t>{0, 52'000, 100'000, 152'000}));
  // The mean rate is the interval's: 20 per second over 60 s (a 50 ms interval measured from the
  // last write would give one every 52 ms, 19.2 a second).
  EXPECT_EQ(due_times(LogSchedule{100'000}, LoggedTopic::VehicleAttitude, 15'000).size(), 1'200U);
  // 20 ms = 5 ticks: 50 a second.
  EXPECT_EQ(due_times(LogSchedule{100'000}, LoggedTopic::VehicleRatesSetpoint, 250).size(), 50U);
}

TEST(LogSchedule, IntervalZeroIsDueOnEveryCall) {
  EXPECT_EQ(due_times(LogSchedule{0}, LoggedTopic::RcacStatus, 10).size(), 10U);
  EXPECT_EQ(due_times(LogSchedule{100'000}, LoggedTopic::VehicleGpsPosition, 10).size(), 10U);
}

TEST(LogSchedule, AGapIsNotMadeUpInABurst) {
  LogSchedule s{100'000};
  EXPECT_TRUE(LogSchedule::has(s.due(0), LoggedTopic::SensorCombined));
  // Next call 1 s later: one sample, then the next due time is the grid's next point.
  EXPECT_TRUE(LogSchedule::has(s.due(1'000'000), LoggedTopic::SensorCombined));
  EXPECT_FALSE(LogSchedule::has(s.due(1'004'000), LoggedTopic::SensorCombined));
  EXPECT_FALSE(LogSchedule::has(s.due(1'096'000), LoggedTopic::SensorCombined));
  EXPECT_TRUE(LogSchedule::has(s.due(1'100'000), LoggedTopic::SensorCombined));
}

TEST(LogSchedule, ATimeBeforeTheNextDueTimeIsDueNothingPeriodic) {
  LogSchedule s{100'000};
  s.due(200'000);
  const LogSchedule::Mask m = s.due(100'000);
  EXPECT_FALSE(LogSchedule::has(m, LoggedTopic::VehicleLocalPosition));
  EXPECT_FALSE(LogSchedule::has(m, LoggedTopic::RcacStatus));
  EXPECT_TRUE(LogSchedule::has(m, LoggedTopic::VehicleGpsPosition));  // interval 0
}

TEST(LogSchedule, EveryTopicIsDueAtTimeZero) {
  LogSchedule s{100'000};
  const LogSchedule::Mask m = s.due(0);
  for (std::size_t i = 0; i < kLoggedTopicCount; ++i) {
    EXPECT_TRUE(LogSchedule::has(m, static_cast<LoggedTopic>(i))) << i;
  }
}

}  // namespace
}  // namespace fc::ulog
