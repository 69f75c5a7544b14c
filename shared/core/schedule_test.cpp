// SPDX-License-Identifier: MIT
#include "shared/core/schedule.hpp"

#include <gtest/gtest.h>

#include <cstdint>

namespace {

using fc::Stage;

TEST(Schedule, BaseTickIs250Hz) {
  EXPECT_EQ(fc::kBaseTickUs, 4000U);
  EXPECT_EQ(fc::rate_hz(Stage::AttitudeControl), 250U);
  EXPECT_EQ(fc::rate_hz(Stage::FailureChain), 250U);
  EXPECT_EQ(fc::rate_hz(Stage::PositionControl), 50U);
  EXPECT_EQ(fc::rate_hz(Stage::Logging), 50U);
  EXPECT_EQ(fc::rate_hz(Stage::Telemetry), 10U);
  EXPECT_EQ(fc::rate_hz(Stage::Heartbeat), 1U);
}

TEST(Schedule, PeriodsInTicks) {
  // 20000 / 4000 = 5, 100000 / 4000 = 25, 1e6 / 4000 = 250.
  EXPECT_EQ(fc::period_ticks(Stage::PositionControl), 5U);
  EXPECT_EQ(fc::period_ticks(Stage::AttitudeControl), 1U);
  EXPECT_EQ(fc::period_ticks(Stage::Telemetry), 25U);
  EXPECT_EQ(fc::period_ticks(Stage::Heartbeat), 250U);
}

TEST(Schedule, DueCountsMatchRatesOverOneSecond) {
  // Over 250 ticks (1 s) every stage runs exactly rate_hz times.
  for (const fc::StageDef& d : fc::kSchedule) {
    std::uint32_t runs = 0;
    for (std::uint64_t t = 0; t < 250; ++t) runs += fc::due(d.stage, t) ? 1U : 0U;
    EXPECT_EQ(runs, fc::rate_hz(d.stage)) << d.name;
  }
}

TEST(Schedule, PhasesSpreadSlowStages) {
  // Position control on ticks 0, 5, 10...; logging one tick later; telemetry on 2, 27, 52...
  EXPECT_TRUE(fc::due(Stage::PositionControl, 0));
  EXPECT_TRUE(fc::due(Stage::PositionControl, 10));
  EXPECT_FALSE(fc::due(Stage::PositionControl, 1));
  EXPECT_TRUE(fc::due(Stage::Logging, 1));
  EXPECT_TRUE(fc::due(Stage::Logging, 6));
  EXPECT_FALSE(fc::due(Stage::Logging, 5));
  EXPECT_TRUE(fc::due(Stage::Telemetry, 27));
  EXPECT_FALSE(fc::due(Stage::Telemetry, 25));
  EXPECT_TRUE(fc::due(Stage::Heartbeat, 253));
  // 64-bit tick indices keep the pattern: 2^40 = 16^10 = 1 (mod 5), so logging (phase 1) is due.
  const std::uint64_t big = std::uint64_t{1} << 40;
  EXPECT_TRUE(fc::due(Stage::Logging, big));
  EXPECT_FALSE(fc::due(Stage::PositionControl, big));
  for (std::uint64_t t = 0; t < 1000; ++t) {
    ASSERT_TRUE(fc::due(Stage::AttitudeControl, t));
    ASSERT_FALSE(fc::due(Stage::PositionControl, t) && fc::due(Stage::Logging, t));
  }
}

TEST(Schedule, TableIndexedByStage) {
  for (std::size_t i = 0; i < fc::kStageCount; ++i) {
    EXPECT_EQ(static_cast<std::size_t>(fc::kSchedule[i].stage), i);
  }
  EXPECT_EQ(fc::stage_def(Stage::Telemetry).name, "telemetry");
}

TEST(Schedule, ValidatorRejectsBadTables) {
  auto bad = fc::kSchedule;
  bad[0].period_us = 4100;  // not a multiple of 4000
  EXPECT_FALSE(fc::schedule_valid(bad));
  bad = fc::kSchedule;
  bad[3].phase_ticks = 5;  // phase outside the 5-tick period
  EXPECT_FALSE(fc::schedule_valid(bad));
  bad = fc::kSchedule;
  bad[1].stage = Stage::PositionControl;  // not indexed by Stage
  EXPECT_FALSE(fc::schedule_valid(bad));
}

}  // namespace
