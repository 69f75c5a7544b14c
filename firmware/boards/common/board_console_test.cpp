// SPDX-License-Identifier: MIT
// The board console's boot report of FlightApp::config_check(): what the constructor refused.
#include "firmware/boards/common/board_console.hpp"

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "firmware/app/app_config.hpp"
#include "firmware/app/flight_app.hpp"
#include "firmware/app/param_table.hpp"
#include "shared/params/param_store.hpp"

namespace {

/// The least of a fw::Board: the console is captured, the rest does nothing.
struct TextBoard {
  struct Clock {
    std::uint64_t now_us() const { return 0; }
  };
  struct Cycles {
    std::uint32_t count() const { return 0; }
  };
  struct Console {
    std::string text;
    void write(std::string_view s) { text += s; }
  };
  struct Port {
    std::size_t write(std::span<const std::uint8_t> out) { return out.size(); }
    std::size_t read(std::span<std::uint8_t>) { return 0; }
    std::uint32_t dropped() const { return 0; }
  };
  struct Pwm {
    static constexpr std::size_t kChannels = 8;
    void set_pulse_us(std::size_t, std::uint16_t) {}
    void commit() {}
  };
  static constexpr const char* kName = "board";
  static constexpr const char* kCostUnit = "cycles";
  Clock& clock() { return clock_; }
  Cycles& cycles() { return cycles_; }
  Console& console() { return console_; }
  Port& telemetry() { return port_; }
  Pwm& pwm() { return pwm_; }
  void kick_watchdog() {}
  void idle_until_us(std::uint64_t) {}
  bool keep_running(std::uint64_t) { return false; }

  Clock clock_;
  Cycles cycles_;
  Console console_;
  Port port_;
  Pwm pwm_;
};
static_assert(fw::Board<TextBoard>);

fw::AppConfig default_config() {
  const fc::ParamStore params{fw::kParamTable};
  const fw::AppConfigResult r = fw::load_app_config(params);
  EXPECT_TRUE(r.ok()) << r.param << " " << r.reason;
  return r.config;
}

std::string report(const fw::AppConfig& config) {
  const auto app = std::make_unique<fw::FlightApp>(config);
  TextBoard board;
  fw::BoardConsole<TextBoard> console(board);
  console.config_check(app->config_check());
  return board.console_.text;
}

TEST(BoardConsole, ConfigCheckSaysAllWasTaken) {
  EXPECT_EQ(report(default_config()), "board: configuration: failure table ok, RCAC ok\n");
}

TEST(BoardConsole, ConfigCheckNamesWhatTheConstructorRefused) {
  fw::AppConfig bad = default_config();
  bad.failure.max_order = 0;  // no table from rules of order 0
  bad.rcac.enabled = true;
  bad.rcac.channel[static_cast<std::size_t>(fc::RcacAxis::RollRate)].rcac.p0 = -1.0F;
  EXPECT_EQ(report(bad), "board: configuration: failure table refused (" +
                             std::string(fc::to_string(fc::FailureTableError::BadOrder)) +
                             ", state 0, other 0): failure injection off, RCAC refused (" +
                             fc::to_string(fc::RcacConfigError::P0) +
                             " on roll_rate): RCAC off, the PX4 laws alone\n");
}

}  // namespace
