// SPDX-License-Identifier: MIT
#pragma once
// A fw::Board on the host for running the firmware's real main loop (fw::run_main_loop) against
// the simulator over a socket. Its clock counts one microsecond per reading, like QEMU's
// instruction clock: virtual, deterministic, and independent of how fast the host is. Its
// telemetry port waits for the simulator's next byte instead of answering "nothing yet": on the
// board's clock the simulator answers at once, so the firmware reads the same bytes at the same
// board times however the host schedules the two threads (a busy host used to let the board clock
// run on while the simulator thread waited for a core, and the firmware then sent link-lost
// heartbeats that an idle host never sees).
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>

#include "firmware/boards/common/board.hpp"
#include "shared/control/pwm_mapper.hpp"
#include "sim/hil/socket_port.hpp"

namespace hiltest {

struct CountingClock {
  mutable std::uint64_t t_us = 0;
  std::uint64_t now_us() const { return ++t_us; }
};
/// Advances a fixed step per reading: deterministic, and every timed scope costs at least one step,
/// so per-byte parse costs (a period's poll costs / its bytes, a few hundred) stay above 0.
struct CountingCycles {
  static constexpr std::uint32_t kStep = 1000;
  mutable std::uint32_t n = 0;
  std::uint32_t count() const { return n += kStep; }
};
/// The board's end of the link: reads wait (real time, bounded) for at least one byte or the
/// peer's close. `waits_expired` counts reads that gave up: a flight with any is not lock-stepped
/// on the board clock and a test should say so.
class WaitingPort {
 public:
  static constexpr int kMaxWaitMs =
      120'000;  ///< far beyond any scheduling delay; only ends a hung test
  explicit WaitingPort(sim::hil::SocketPort& port) : port_(port) {}
  std::size_t write(std::span<const std::uint8_t> out) { return port_.write(out); }
  std::size_t read(std::span<std::uint8_t> in) {
    for (;;) {
      if (const std::size_t n = port_.read(in); n > 0 || port_.closed()) return n;
      if (!port_.wait_readable(kMaxWaitMs)) {
        ++waits_expired;
        return port_.read(in);
      }
    }
  }
  std::uint32_t dropped() const { return port_.dropped(); }
  bool closed() const { return port_.closed(); }
  std::uint64_t waits_expired = 0;

 private:
  sim::hil::SocketPort& port_;
};
static_assert(hal::SerialPort<WaitingPort>);

struct StringConsole {
  std::string text;
  void write(std::string_view s) { text += s; }
};
struct MemoryPwm {
  static constexpr std::size_t kChannels = fc::kAuxChannels;
  std::array<std::uint16_t, kChannels> pending{};
  std::array<std::uint16_t, kChannels> latched{};
  std::uint64_t commits = 0;
  void set_pulse_us(std::size_t ch, std::uint16_t us) {
    if (ch < kChannels) pending[ch] = us;
  }
  void commit() {
    latched = pending;
    ++commits;
  }
};

class HostBoard {
 public:
  static constexpr const char* kName = "host";
  static constexpr const char* kCostUnit = "counts";  ///< CountingCycles: steps per read
  explicit HostBoard(sim::hil::SocketPort& port) : port_(port) {}
  CountingClock& clock() { return clock_; }
  CountingCycles& cycles() { return cycles_; }
  StringConsole& console() { return console_; }
  WaitingPort& telemetry() { return port_; }
  MemoryPwm& pwm() { return pwm_; }
  void kick_watchdog() { ++kicks_; }
  void idle_until_us(std::uint64_t t_us) {
    if (clock_.t_us < t_us) clock_.t_us = t_us;
  }
  bool keep_running(std::uint64_t loops) const { return loops < max_loops_ && !port_.closed(); }

  std::uint64_t max_loops_ = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t kicks_ = 0;

 private:
  WaitingPort port_;
  CountingClock clock_;
  CountingCycles cycles_;
  StringConsole console_;
  MemoryPwm pwm_;
};
static_assert(fw::Board<HostBoard>);

}  // namespace hiltest
