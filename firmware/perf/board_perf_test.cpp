// SPDX-License-Identifier: MIT
// The board's perf counters: the cost reader, the parser's per-byte timing, the report period and
// the console table.
#include "firmware/perf/board_perf.hpp"

#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

#include "firmware/boards/common/periodic_due.hpp"
#include "firmware/hil/hil_link.hpp"
#include "firmware/perf/cost_reader.hpp"
#include "shared/mavlink/frame_encoder.hpp"
#include "shared/mavlink/hil_state_quaternion.hpp"

namespace {

namespace mav = fc::mavlink;

/// Advances `step` per read, like a counter of the work between two reads.
struct StepCounter {
  std::uint32_t step = 40;
  mutable std::uint32_t n = 0;
  std::uint32_t count() const { return n += step; }
};

struct FakeApp {
  std::array<fw::PerfCounter, fw::kTaskCount> c{};
  const fw::PerfCounter& perf(fw::Task t) const { return c[static_cast<std::size_t>(t)]; }
};

struct FakePort {
  std::vector<std::uint8_t> in;
  std::size_t at = 0;
  std::size_t write(std::span<const std::uint8_t> b) { return b.size(); }
  std::size_t read(std::span<std::uint8_t> b) {
    std::size_t n = 0;
    while (n < b.size() && at < in.size()) b[n++] = in[at++];
    return n;
  }
  std::uint32_t dropped() const { return 0; }
};

struct StringConsole {
  std::string text;
  void write(std::string_view s) { text += s; }
};

TEST(CostReader, ReadsTheBoundCounter) {
  StepCounter c;
  c.step = 7;
  const fw::CostReader read = fw::bind_cost_reader(c);
  EXPECT_EQ(read(), 7U);
  EXPECT_EQ(read(), 14U);
  fw::PerfCounter p;
  { const fw::ScopedCost s(p, read); }
  EXPECT_EQ(p.max(), 7U);  // one step between the two reads
}

TEST(BoardPerf, ParseCounterIsTheLoopsTheRestTheApps) {
  FakeApp app;
  app.c[static_cast<std::size_t>(fw::Task::Tick)].add(5000);
  app.c[static_cast<std::size_t>(fw::Task::MavlinkParse)].add(1);  // the app never counts this one
  fw::BoardPerf<FakeApp> perf{app};
  perf.parse_per_byte.add(77);
  EXPECT_EQ(perf.perf(fw::Task::Tick).max(), 5000U);
  EXPECT_EQ(perf.perf(fw::Task::MavlinkParse).max(), 77U);
}

TEST(ParseTimer, PeriodCostIsSharedOverTheBytesItsPollsConsumed) {
  mav::FrameEncoder sim({0, 0});
  std::array<std::uint8_t, mav::kMaxFrameLength> buf{};
  mav::HilStateQuaternion m;
  m.time_usec = 4000;
  m.attitude_quaternion = {1, 0, 0, 0};
  const std::size_t n = sim.encode(m, buf);
  FakePort port;
  port.in.assign(buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(n));

  fw::HilLink link;
  StepCounter c;
  c.step = 1000;
  fw::ParseTimer timer;
  fw::PerfCounter per_byte;
  EXPECT_TRUE(timer.poll(link, port, c));
  EXPECT_FALSE(timer.poll(link, port, c));  // nothing waiting: waiting is not parsing
  EXPECT_EQ(per_byte.count(), 0U);          // counted when the period ends
  timer.end_period(per_byte);
  ASSERT_EQ(per_byte.count(), 1U);
  EXPECT_EQ(per_byte.max(), 1000U / n);
  timer.end_period(per_byte);  // a period without bytes adds nothing
  EXPECT_EQ(per_byte.count(), 1U);
}

TEST(ParseTimer, BytePerPollIsStillTheMeanOverTheFrame) {
  mav::FrameEncoder sim({0, 0});
  std::array<std::uint8_t, mav::kMaxFrameLength> buf{};
  mav::HilStateQuaternion m;
  m.time_usec = 4000;
  m.attitude_quaternion = {1, 0, 0, 0};
  const std::size_t n = sim.encode(m, buf);
  fw::HilLink link;
  StepCounter c;
  c.step = 1000;
  fw::ParseTimer timer;
  fw::PerfCounter per_byte;
  FakePort port;
  bool fresh = false;
  for (std::size_t i = 0; i < n; ++i) {  // a UART that hands over one byte per poll
    port.in.push_back(buf[i]);
    fresh = timer.poll(link, port, c);
  }
  EXPECT_TRUE(fresh);
  timer.end_period(per_byte);
  ASSERT_EQ(per_byte.count(), 1U);
  EXPECT_EQ(per_byte.max(), 1000U);  // n polls of 1000 over n bytes
}

TEST(PeriodicDue, OnTheGridOfTheFirstCall) {
  fw::PeriodicDue due(10'000'000);
  EXPECT_FALSE(due.due(0));
  EXPECT_FALSE(due.due(9'996'000));
  EXPECT_TRUE(due.due(10'000'000));
  EXPECT_FALSE(due.due(10'004'000));
  EXPECT_TRUE(due.due(20'003'000));  // late by 3 ms: the next is still at 30 s
  EXPECT_TRUE(due.due(30'000'000));
  EXPECT_TRUE(due.due(95'000'000));  // a gap of several periods: once, then from here
  EXPECT_FALSE(due.due(104'999'999));
  EXPECT_TRUE(due.due(105'000'000));
}

TEST(PrintPerf, HeaderWithUnitThenOneLinePerTask) {
  FakeApp app;
  app.c[static_cast<std::size_t>(fw::Task::Tick)].add(3000);
  app.c[static_cast<std::size_t>(fw::Task::Tick)].add(5000);
  fw::BoardPerf<FakeApp> perf{app};
  perf.parse_per_byte.add(60);
  StringConsole console;
  fw::print_perf(console, perf, "cycles", 10'000'000);

  std::vector<std::string> lines;
  for (std::size_t at = 0; at < console.text.size();) {
    const std::size_t nl = console.text.find('\n', at);
    ASSERT_NE(nl, std::string::npos) << "every line ends with a newline";
    lines.push_back(console.text.substr(at, nl - at));
    at = nl + 1;
  }
  ASSERT_EQ(lines.size(), 1 + fw::kTaskCount);
  EXPECT_EQ(lines[0], "perf: t_us=10000000 unit=cycles budget_unit=instructions");
  EXPECT_EQ(lines[1], "perf task=tick count=2 min=3000 mean=4000 max=5000 budget=4400");
  for (std::size_t i = 0; i < fw::kTaskCount; ++i) {
    EXPECT_EQ(
        lines[1 + i].rfind("perf task=" + std::string(fw::kTaskBudgets[i].name) + " count=", 0),
        0U);
  }
  EXPECT_EQ(lines[1 + static_cast<std::size_t>(fw::Task::MavlinkParse)],
            "perf task=mavlink_parse_byte count=1 min=60 mean=60 max=60 budget=150");
}

}  // namespace
