// SPDX-License-Identifier: MIT
#pragma once
// Formats the flight application's per-task perf counters for the console and for MAVLink, the
// same on every board (portable: no heap, no printf). The console line is machine-readable:
//   perf task=<name> count=<n> min=<c> mean=<c> max=<c> budget=<c>
// (c: cost-counter units: instructions in QEMU, cycles on a Pixhawk 4); `fwsim budget report`
// parses it.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "firmware/perf/perf_counter.hpp"
#include "firmware/perf/task_budget.hpp"
#include "firmware/text/text_buffer.hpp"
#include "shared/mavlink/named_value_float.hpp"

namespace fw {

/// Longest console line of format_perf_line (name + six 10-digit numbers + keys).
inline constexpr std::size_t kPerfLineCapacity = 128;
using PerfLine = TextBuffer<kPerfLineCapacity>;

/// Writes one counter as `perf task=... budget=...` with a trailing newline.
inline void format_perf_line(PerfLine& out, std::string_view task, const PerfCounter& c,
                             std::uint32_t budget) {
  out.clear();
  out << "perf task=" << task << " count=";
  out.dec(c.count()) << " min=";
  out.dec(c.min()) << " mean=";
  out.dec(c.mean()) << " max=";
  out.dec(c.max()) << " budget=";
  out.dec(budget) << "\n";
}

static_assert(kPerfShortNameMax + 4 <= fc::mavlink::NamedValueFloat::kNameLength,
              "a short name and its suffix fit NAMED_VALUE_FLOAT's name");

enum class PerfStat : std::uint8_t { Max, Mean };

/// NAMED_VALUE_FLOAT "<short>_max" / "<short>_avg" of one task's counter (value in counter units;
/// exact as float up to 2^24).
inline fc::mavlink::NamedValueFloat perf_named_value(Task task, PerfStat stat, const PerfCounter& c,
                                                     std::uint32_t time_boot_ms) {
  fc::mavlink::NamedValueFloat m;
  m.time_boot_ms = time_boot_ms;
  m.value = static_cast<float>(stat == PerfStat::Max ? c.max() : c.mean());
  const std::string_view base = budget_of(task).short_name;
  const std::string_view suffix = stat == PerfStat::Max ? "_max" : "_avg";
  std::size_t n = 0;
  for (char ch : base) m.name[n++] = ch;
  for (char ch : suffix) m.name[n++] = ch;
  return m;  // the rest of name stays NUL (value-initialised)
}

/// Every task's counter, by fw::Task: the app's, and Task::MavlinkParse, which whoever feeds the
/// parser counts (the board's main loop, or the budget image).
template <class App>
struct BoardPerf {
  const App& app;
  PerfCounter parse_per_byte{};
  const PerfCounter& perf(Task t) const {
    return t == Task::MavlinkParse ? parse_per_byte : app.perf(t);
  }
};

/// All tasks of `source` (anything with perf(Task), e.g. fw::FlightApp): one console line each,
/// through `write(std::string_view)`.
template <class Source, class Write>
void write_perf_table(const Source& source, Write&& write) {
  PerfLine line;
  for (const TaskBudget& b : kTaskBudgets) {
    format_perf_line(line, b.name, source.perf(b.task), b.budget);
    write(line.view());
  }
}

/// All tasks as NAMED_VALUE_FLOAT (max then mean per task), through `send(const NamedValueFloat&)`.
/// Two messages of 30 bytes per task (18 for the 9 tasks of kTaskBudgets): send them at 1 Hz or
/// slower, the telemetry link is shared.
template <class Source, class Send>
void send_perf_values(const Source& source, std::uint32_t time_boot_ms, Send&& send) {
  for (const TaskBudget& b : kTaskBudgets) {
    send(perf_named_value(b.task, PerfStat::Max, source.perf(b.task), time_boot_ms));
    send(perf_named_value(b.task, PerfStat::Mean, source.perf(b.task), time_boot_ms));
  }
}

}  // namespace fw
