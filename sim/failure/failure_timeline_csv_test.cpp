// SPDX-License-Identifier: MIT
#include "sim/failure/failure_timeline_csv.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "sim/failure/failure_input_error.hpp"

namespace {

std::string error_of(const std::string& csv, std::size_t table_size = 18) {
  std::istringstream in(csv);
  try {
    (void)sim::read_timeline_csv(in, "tl.csv", table_size);
  } catch (const sim::FailureInputError& e) {
    return e.what();
  }
  return "";
}

TEST(FailureTimelineCsv, RoundTrip) {
  const std::vector<fc::FailureTimelineEntry> entries{
      {1'000'000, 1}, {2'000'000, 10}, {2'000'000, 0}};
  std::ostringstream out;
  sim::write_timeline_csv(out, entries);
  EXPECT_EQ(out.str(), "time_us,state\n1000000,1\n2000000,10\n2000000,0\n");
  std::istringstream in(out.str());
  const auto back = sim::read_timeline_csv(in, "tl.csv", 18);
  ASSERT_EQ(back.size(), 3U);
  EXPECT_EQ(back[1].since_on_us, 2'000'000U);
  EXPECT_EQ(back[1].state, 10U);
}

TEST(FailureTimelineCsv, GoldenFileIsAValidTimeline) {
  const auto tl = sim::read_timeline_csv_file(
      std::string(FC_FAILURE_TESTDATA) + "/golden_seed42_default.csv", 18);
  EXPECT_EQ(tl.size(), 50U);
}

TEST(FailureTimelineCsv, ErrorsNameTheLine) {
  EXPECT_EQ(error_of("time,state\n"), "tl.csv:1: header must be \"time_us,state\"");
  EXPECT_EQ(error_of("time_us,state\n100,1\n-5,2\n"),
            "tl.csv:3: time_us \"-5\" is not a non-negative integer");
  EXPECT_EQ(error_of("time_us,state\n100,18\n"),
            "tl.csv:2: state 18 outside the failure table (0..17)");
  EXPECT_EQ(error_of("time_us,state\n200,1\n100,2\n"),
            "tl.csv:3: time_us 100 is before the previous line's 200");
  EXPECT_EQ(error_of("time_us,state\n200 1\n"), "tl.csv:2: expected \"time_us,state\"");
  EXPECT_EQ(error_of(""), "tl.csv:0: empty timeline (no \"time_us,state\" header)");
  EXPECT_EQ(error_of("# comment\n\ntime_us,state\n5,1\n"), "");
}

TEST(FailureTimelineCsv, EntriesComeFromStepsAndReplaysOnly) {
  fc::ChainTransition t{};
  t.kind = fc::ChainEventKind::Step;
  t.since_on_us = 3'000'000;
  t.to = 4;
  const auto e = sim::timeline_entry_of(t);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->since_on_us, 3'000'000U);
  EXPECT_EQ(e->state, 4U);
  t.kind = fc::ChainEventKind::SwitchOff;
  EXPECT_FALSE(sim::timeline_entry_of(t).has_value());
}

}  // namespace
