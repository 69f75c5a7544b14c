// SPDX-License-Identifier: MIT
#include "sim/budget/budget_report.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace {

// A log as the budget image prints it, with QEMU noise around it. Budgets come from the source
// table: tick 4400, position 1400, attitude 1200, rcac 1400, mixer 300, chain 200, injector 150,
// parse 150, estimator 15000, sensor injector 140, IMU vote 600.
std::string log_with(std::string_view mixer_max) {
  return std::string(
             "qemu noise\n"
             "budget: replayed records=100 seed=3 unit=instructions resolution=40 opt=-O2\n"
             "budget: failures events=4 max_failed_at_once=2 rcac_enabled=1\n"
             "perf task=tick count=100 min=3000 mean=4000 max=4360 budget=4400\n"
             "perf task=position_control count=20 min=1000 mean=1100 max=1300 budget=1400\n"
             "perf task=attitude_rate count=100 min=500 mean=700 max=900 budget=1200\n"
             "perf task=rcac count=100 min=800 mean=1200 max=1300 budget=1400\n"
             "perf task=mixer count=100 min=40 mean=80 max=") +
         std::string(mixer_max) +
         " budget=300\r\n"
         "perf task=failure_chain count=100 min=40 mean=60 max=120 budget=320\n"
         "perf task=injector count=100 min=40 mean=60 max=80 budget=150\n"
         "perf task=mavlink_parse_byte count=100 min=20 mean=30 max=40 budget=150\n"
         "perf task=estimator count=18231 min=240 mean=9040 max=12880 budget=15000\n"
         "perf task=sensor_injector count=150000 min=4 mean=37 max=120 budget=140\n"
         "perf task=imu_vote count=18231 min=100 mean=150 max=200 budget=600\n"
         "law name=attitude_rate count=100 mean=640 max=800 overhead=40 reference=885\n"
         "law name=tecs_update count=20 mean=840 max=900 overhead=40 reference=752\n"
         "stack used=3000 reserved=16384 heap_requests=0\n";
}

TEST(BudgetReport, ParsesEveryLine) {
  const sim::budget::BudgetLog log = sim::budget::parse_budget_log(log_with("120"));
  EXPECT_EQ(log.records, 100U);
  EXPECT_EQ(log.resolution, 40U);
  EXPECT_EQ(log.opt, "-O2");
  EXPECT_EQ(log.failure_events, 4U);
  EXPECT_EQ(log.max_failed, 2U);
  ASSERT_EQ(log.tasks.size(), 11U);
  EXPECT_EQ(log.tasks[4].task, "mixer");
  EXPECT_EQ(log.tasks[4].max, 120U);  // the CR of a CRLF line is not part of the number
  ASSERT_EQ(log.laws.size(), 2U);
  EXPECT_EQ(log.laws[1].reference, 752U);
  EXPECT_EQ(log.stack_used, 3000U);
}

TEST(BudgetReport, WithinBudgetMarginsAndLawRatios) {
  const auto r = sim::budget::evaluate(sim::budget::parse_budget_log(log_with("120")));
  ASSERT_EQ(r.tasks.size(), 11U);
  EXPECT_EQ(r.tasks[0].margin, 40);   // 4400 - 4360
  EXPECT_EQ(r.tasks[4].margin, 180);  // 300 - 120
  EXPECT_TRUE(r.tasks[4].ok);
  ASSERT_EQ(r.laws.size(), 2U);
  EXPECT_EQ(r.laws[0].ours, 600U);  // 640 - 40 overhead
  EXPECT_NEAR(r.laws[0].ratio, 600.0 / 885.0, 1e-12);
  EXPECT_TRUE(r.laws[0].ok);
  EXPECT_EQ(r.laws[1].ours, 800U);  // 840 - 40 > 752: above PX4
  EXPECT_FALSE(r.laws[1].ok);
  ASSERT_EQ(r.problems.size(), 1U);
  EXPECT_NE(r.problems[0].find("tecs_update"), std::string::npos);
}

TEST(BudgetReport, OverBudgetNamesTheTask) {
  const auto log = sim::budget::parse_budget_log(log_with("301"));
  const auto r = sim::budget::evaluate(log);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.tasks[4].margin, -1);
  EXPECT_FALSE(r.tasks[4].ok);
  EXPECT_NE(r.problems[0].find("task mixer: over budget, worst 301 > budget 300"),
            std::string::npos);
  const std::string text = sim::budget::format_report(log, r);
  EXPECT_NE(text.find("OVER"), std::string::npos);
  EXPECT_NE(text.find("BUDGET EXCEEDED"), std::string::npos);
  EXPECT_NE(text.find("failure_no_float_m3"), std::string::npos);
}

TEST(BudgetReport, MissingTaskIsAProblem) {
  std::string text = log_with("120");
  const std::size_t at = text.find("perf task=rcac");
  text.erase(at, text.find('\n', at) + 1 - at);
  const auto r = sim::budget::evaluate(sim::budget::parse_budget_log(text));
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.problems[0], "task rcac: not in the log");
}

TEST(BudgetReport, AnEstimatorThatNeverRanIsAProblem) {
  // The replay feeds the sensor tick, so the estimator runs on every record: a count of 0 means a
  // state trace or a broken replay.
  std::string text = log_with("120");
  const std::string line = "perf task=estimator count=18231 min=240 mean=9040 max=12880";
  text.replace(text.find(line), line.size(), "perf task=estimator count=0 min=0 mean=0 max=0");
  const auto r = sim::budget::evaluate(sim::budget::parse_budget_log(text));
  EXPECT_FALSE(r.ok());
  ASSERT_FALSE(r.problems.empty());
  EXPECT_EQ(r.problems[0], "task estimator: never ran in the flight");
}

TEST(BudgetReport, MalformedInputIsNamed) {
  try {
    (void)sim::budget::parse_budget_log(log_with("12x"));
    FAIL() << "accepted max=12x";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("line 8: field max='12x'"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)sim::budget::parse_budget_log("perf task=tick count=1 min=1 mean=1 max=1\n"),
               std::invalid_argument);  // no replay line: the image did not finish
}

}  // namespace
