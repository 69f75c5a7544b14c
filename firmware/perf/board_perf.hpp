// SPDX-License-Identifier: MIT
#pragma once
// The board's per-task perf counters (like PX4's `perf`): the flight application's, plus
// the MAVLink parser's per-byte cost, which the main loop times on the link (fw::FlightApp never
// sees the bytes), and their console report. Units: the board's cost counter (B::kCostUnit).
#include <cstdint>
#include <string_view>

#include "firmware/perf/perf_counter.hpp"
#include "firmware/perf/perf_report.hpp"
#include "firmware/perf/task_budget.hpp"
#include "firmware/text/text_buffer.hpp"
#include "hal/console.hpp"
#include "hal/cycle_counter.hpp"
#include "hal/serial_port.hpp"

namespace fw {

/// Console report and NAMED_VALUE_FLOATs every 10 s: the table is under 1 kB (the Pixhawk 4
/// console's buffer, drained at 57600 baud), the values two frames of at most 30 bytes per task.
inline constexpr std::uint64_t kPerfReportPeriodUs = 10'000'000;

/// Times the link's polls for Task::MavlinkParse: per byte, as the mean over what the polls of one
/// period consumed (one lock-step batch: HIL_SENSOR, RC_CHANNELS, [HIL_GPS], HIL_STATE_QUATERNION),
/// as the budget image divides a frame's cost by its length (the counter's resolution, 40
/// instructions on mps2, cannot time one byte). Over a period rather than one poll because a UART
/// may hand over a byte per poll (QEMU's CMSDK UART does): the byte that completes a frame would
/// then carry the frame's handling alone. A poll that finds nothing adds nothing: waiting is not
/// parsing. The cost includes the port reads and the link's handling of the frames. `Link` is
/// anything with poll(port) and parser_stats().bytes (fw::HilLink).
class ParseTimer {
 public:
  /// link.poll(port), timed.
  template <class Link, hal::SerialPort P, hal::CycleCounter C>
  bool poll(Link& link, P& port, const C& counter) {
    const std::uint32_t bytes_before = link.parser_stats().bytes;
    const std::uint32_t start = counter.count();
    const bool fresh = link.poll(port);
    const std::uint32_t cost = counter.count() - start;
    const std::uint32_t bytes = link.parser_stats().bytes - bytes_before;
    if (bytes != 0U) {
      cost_ += cost;
      bytes_ += bytes;
    }
    return fresh;
  }
  /// Ends a period: adds its mean cost per byte to `per_byte` when bytes came.
  void end_period(PerfCounter& per_byte) {
    if (bytes_ != 0U) per_byte.add(static_cast<std::uint32_t>(cost_ / bytes_));
    cost_ = 0;
    bytes_ = 0;
  }

 private:
  std::uint64_t cost_ = 0;
  std::uint64_t bytes_ = 0;
};

/// A header with the board time and the counter's unit, then one line per task of kTaskBudgets in
/// the budget image's format (`perf task=<name> count= min= mean= max= budget=`). Budgets are in
/// QEMU instructions on every board: compare cycles with them only through
/// firmware/budget/README.md.
template <hal::Console Con, class Source>
void print_perf(Con& console, const Source& source, std::string_view unit, std::uint64_t now_us) {
  TextBuffer<96> head;
  head << "perf: t_us=";
  head.dec(now_us) << " unit=" << unit << " budget_unit=instructions\n";
  console.write(head.view());
  write_perf_table(source, [&](std::string_view line) { console.write(line); });
}

}  // namespace fw
