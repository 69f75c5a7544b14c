// SPDX-License-Identifier: MIT
#pragma once
// What the board's main loop prints on its console: the boot line or why the configuration is
// refused, what the flight application's constructor refused of it (FlightApp::config_check()),
// failsafe entries and exits (the same facts as their STATUSTEXT), the HIL state's loss
// and return, a refused uploaded mission, a status line every kStatusEveryLoops periods, and the
// link's counts at the end.
#include <cstdint>

#include "firmware/app/flight_app.hpp"
#include "firmware/boards/common/board.hpp"
#include "firmware/boards/common/flight_stack.hpp"
#include "firmware/boards/common/main_loop_stats.hpp"
#include "firmware/boards/common/stack_watermark.hpp"
#include "firmware/boards/common/syscalls.hpp"
#include "firmware/hil/gcs_server.hpp"
#include "firmware/hil/hil_link.hpp"
#include "firmware/hil/hil_params.hpp"
#include "firmware/text/text_buffer.hpp"
#include "shared/control/pwm_mapper.hpp"
#include "shared/failsafe/failsafe_types.hpp"
#include "shared/failure/failure_table.hpp"
#include "shared/rcac/rcac_axis.hpp"
#include "shared/rcac/rcac_channel_config.hpp"

namespace fw {

template <Board B>
class BoardConsole {
 public:
  /// A status line every this many periods (1 s at 250 Hz).
  static constexpr std::uint64_t kStatusEveryLoops = 250;

  explicit BoardConsole(B& board) : board_(board) {}

  void hello() {
    TextBuffer<96> line;
    line << B::kName << ": flight application, MAVLink HIL on telemetry, 250 Hz\n";
    write(line);
  }

  /// The override or the parameter that made no configuration.
  void bad_configuration(const BootConfig& boot) {
    TextBuffer<160> line;
    line << B::kName << ": bad configuration: ";
    if (boot.set.error != fc::ParamError::None) {
      line << "override " << kHilParamOverrides[boot.set.index].name << " rejected\n";
    } else {
      line << boot.app.param << " " << boot.app.reason << "\n";
    }
    write(line);
  }

  /// What FlightApp's constructor made of the configuration (FlightApp::config_check()): each
  /// module `ok`, or what it refused and what flies instead (see fw::ConfigFault).
  void config_check(const ConfigCheck& c) {
    TextBuffer<256> line;
    line << B::kName << ": configuration: failure table ";
    if (c.failure.ok()) {
      line << "ok";
    } else if (c.failure.error == fc::FailureTableError::Unreachable) {
      line << "flown with an unreachable state ";
      line.dec(c.failure.state);
    } else {
      line << "refused (" << fc::to_string(c.failure.error) << ", state ";
      line.dec(c.failure.state) << ", other ";
      line.dec(c.failure.other) << "): failure injection off";
      if (!c.failure_fallback.ok())
        line << " (default rules: " << fc::to_string(c.failure_fallback.error) << ")";
    }
    line << ", RCAC ";
    if (c.rcac == fc::RcacConfigError::None) {
      line << "ok";
    } else {
      line << "refused (" << fc::to_string(c.rcac) << " on "
           << fc::kRcacAxisNames[fc::index_of(c.rcac_axis)] << "): RCAC off, the PX4 laws alone";
    }
    line << "\n";
    write(line);
  }

  void failsafe(const fc::FailsafeEvent& e) {
    TextBuffer<128> line;
    line << "failsafe: t_us=";
    line.dec(e.time_us) << " " << fc::to_string(e.from) << "->" << fc::to_string(e.to) << " lost=";
    line.dec(e.causes_after) << "\n";
    write(line);
  }

  /// `pwm`: the pulses the outputs get from now on (printed on a loss: the safe values).
  void state_loss(fc::LossChange change, std::uint64_t board_us, const fc::PwmFrame& pwm) {
    TextBuffer<160> line;
    line << "failsafe: board_us=";
    line.dec(board_us);
    if (change == fc::LossChange::Lost) {
      line << " HIL state lost, outputs safe, PWM disarmed (us):";
      for (const std::uint16_t p : pwm.pulse_us) {
        line << " ";
        line.dec(p);
      }
      line << "\n";
    } else {
      line << " HIL state back\n";
    }
    write(line);
  }

  void mission_refused(const GcsMissionCheck& c) {
    TextBuffer<128> line;
    line << "mission: the uploaded mission is refused at the start (item ";
    line.dec(c.index) << ": " << short_reason(c) << "): not started, disarmed\n";
    write(line);
  }

  /// The status line every kStatusEveryLoops periods (`stats.loops` after the period).
  void status_if_due(const MainLoopStats& stats, const HilLink& link) {
    if (stats.loops % kStatusEveryLoops == 0U) status(stats, link);
  }
  void status(const MainLoopStats& stats, const HilLink& link) {
    TextBuffer<256> line;
    line << "t_us=";
    line.dec(board_.clock().now_us()) << " loops=";
    line.dec(stats.loops) << " hil_steps=";
    line.dec(stats.hil_steps) << " rejected=";
    line.dec(link.stats().rejected) << " stale=";
    line.dec(link.stats().stale) << " crc_errors=";
    line.dec(link.parser_stats().crc_errors) << " acks_dropped=";
    line.dec(link.stats().acks_dropped) << " overruns=";
    line.dec(stats.overruns) << " max_cost=";
    line.dec(stats.max_cost) << " heap_requests=";
    line.dec(heap_requests()) << " stack_used=";
    line.dec(stack_used_bytes()) << "\n";
    write(line);
  }

  /// The link's counts when the loop ends.
  void end(const MainLoopStats& stats, const HilLink& link) {
    TextBuffer<200> line;
    line << B::kName << ": hil states=";
    line.dec(link.stats().states) << " sensors=";
    line.dec(link.stats().sensors) << " gps=";
    line.dec(link.stats().gps) << " gps_unusable=";
    line.dec(link.stats().gps_unusable) << " rc=";
    line.dec(link.stats().rc_frames) << " actuators_sent=";
    line.dec(link.stats().actuators_sent) << " tx_dropped=";
    line.dec(link.stats().tx_dropped_bytes) << (stats.shutdown ? " shutdown by simulator\n" : "\n");
    write(line);
  }

 private:
  template <std::size_t N>
  void write(const TextBuffer<N>& line) {
    board_.console().write(line.view());
  }

  B& board_;
};

}  // namespace fw
