// SPDX-License-Identifier: MIT
#pragma once
// The board's perf counters (fw::BoardPerf: the app's tasks, counted with the board's cost
// counter, and the MAVLink parser per byte, timed over each period's polls) and their reports:
// every kPerfReportPeriodUs the table goes to the console (board clock) and, as
// NAMED_VALUE_FLOATs, to the simulator (on the states' time, as the heartbeat: a lock-stepped
// flight sends the same frames at the same times); the table is printed once more at the end.
#include <cstdint>

#include "firmware/app/flight_app.hpp"
#include "firmware/boards/common/board.hpp"
#include "firmware/boards/common/periodic_due.hpp"
#include "firmware/hil/hil_link.hpp"
#include "firmware/perf/board_perf.hpp"
#include "firmware/perf/perf_report.hpp"

namespace fw {

template <Board B>
class PerfReporter {
 public:
  PerfReporter(B& board, const FlightApp& app) : board_(board), perf_{app} {}

  /// link.poll(port), timed for Task::MavlinkParse.
  bool poll(HilLink& link) { return parse_timer_.poll(link, board_.telemetry(), board_.cycles()); }
  /// After a period's polls.
  void end_period() { parse_timer_.end_period(perf_.parse_per_byte); }

  /// The values to the simulator when due at the state's time `t_us`.
  void send_if_due(HilLink& link, std::uint64_t t_us) {
    if (link_due_.due(t_us)) link.send_perf(board_.telemetry(), perf_, t_us);
  }
  /// The table to the console when due (board clock).
  void print_if_due() {
    if (const std::uint64_t now = board_.clock().now_us(); console_due_.due(now)) print(now);
  }
  void print(std::uint64_t board_us) {
    print_perf(board_.console(), perf_, B::kCostUnit, board_us);
  }

 private:
  B& board_;
  BoardPerf<FlightApp> perf_;
  ParseTimer parse_timer_;
  PeriodicDue console_due_{kPerfReportPeriodUs};  // board clock
  PeriodicDue link_due_{kPerfReportPeriodUs};     // the states' time
};

}  // namespace fw
