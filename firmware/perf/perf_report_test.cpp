// SPDX-License-Identifier: MIT
#include "firmware/perf/perf_report.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

struct FakeSource {
  std::array<fw::PerfCounter, fw::kTaskCount> c{};
  const fw::PerfCounter& perf(fw::Task t) const { return c[static_cast<std::size_t>(t)]; }
};

TEST(PerfReport, LineHasEveryStatistic) {
  fw::PerfCounter c;
  c.add(10);
  c.add(20);
  c.add(33);  // mean 63 / 3 = 21
  fw::PerfLine line;
  fw::format_perf_line(line, "mixer", c, 300);
  EXPECT_EQ(line.view(), "perf task=mixer count=3 min=10 mean=21 max=33 budget=300\n");
  EXPECT_FALSE(line.truncated());
}

TEST(PerfReport, WorstCaseLineFits) {
  fw::PerfCounter c;
  c.add(4'294'967'295U);
  fw::PerfLine line;
  fw::format_perf_line(line, "position_control", c, 4'294'967'295U);
  EXPECT_FALSE(line.truncated());
}

TEST(PerfReport, NamedValuesCarryMaxAndMean) {
  fw::PerfCounter c;
  c.add(100);
  c.add(300);
  const auto max = fw::perf_named_value(fw::Task::Mixer, fw::PerfStat::Max, c, 1234);
  EXPECT_EQ(std::string(max.name.data(), 7), "mix_max");
  EXPECT_EQ(max.name[7], '\0');
  EXPECT_EQ(max.value, 300.0F);
  EXPECT_EQ(max.time_boot_ms, 1234U);
  const auto mean = fw::perf_named_value(fw::Task::Rcac, fw::PerfStat::Mean, c, 0);
  EXPECT_EQ(std::string(mean.name.data(), 8), "rcac_avg");
  EXPECT_EQ(mean.value, 200.0F);
}

TEST(PerfReport, TableHasOneLinePerTaskInBudgetOrder) {
  FakeSource s;
  s.c[static_cast<std::size_t>(fw::Task::Tick)].add(5000);
  std::vector<std::string> lines;
  fw::write_perf_table(s, [&](std::string_view v) { lines.emplace_back(v); });
  ASSERT_EQ(lines.size(), fw::kTaskCount);
  EXPECT_EQ(lines[0], "perf task=tick count=1 min=5000 mean=5000 max=5000 budget=4400\n");
  EXPECT_EQ(lines[5].rfind("perf task=failure_chain count=0 min=0 mean=0 max=0 budget=200", 0), 0U);
  EXPECT_EQ(lines[6].rfind("perf task=injector count=0 min=0 mean=0 max=0 budget=150", 0), 0U);
  std::vector<fc::mavlink::NamedValueFloat> sent;
  fw::send_perf_values(s, 7, [&](const fc::mavlink::NamedValueFloat& m) { sent.push_back(m); });
  ASSERT_EQ(sent.size(), 2 * fw::kTaskCount);
  EXPECT_EQ(std::string(sent[0].name.data(), 8), "tick_max");
  EXPECT_EQ(sent[0].value, 5000.0F);
}

}  // namespace
