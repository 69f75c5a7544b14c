// SPDX-License-Identifier: MIT
// `fwsim hil`: the simulator as the HIL peer of a firmware (QEMU's UART on TCP, or a board on a
// serial device). Flies fw::kHilMission in lock-step, writes the same CSV log as `fwsim fly`, and
// with --compare also flies the in-process SITL reference with the same seed and compares them.
// --hil-input sensors (default: HIL_SENSOR + HIL_GPS, the firmware estimates onboard; the
// reference flies on its estimator too) or state (HIL_STATE_QUATERNION; the reference on truth).
#include <fmt/core.h>

#include <cstdio>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "firmware/hil/hil_mission.hpp"
#include "sim/cli/command_registry.hpp"
#include "sim/cli/switch_windows.hpp"
#include "sim/hil/hil_flight.hpp"
#include "sim/io/output_file.hpp"
#include "sim/physics/airframe_loader.hpp"

namespace {

struct HilOptions {
  std::string listen = "127.0.0.1";
  std::uint16_t port = 4560;
  std::string serial;
  std::uint32_t baud = 921600;
  double accept_timeout_s = 60.0;
  int reply_timeout_ms = 2000;
  double boot_timeout_s = 30.0;
  std::uint64_t seed = 1;
  double duration_s = 120.0;
  std::vector<std::string> failure_switch;
  bool no_noise = false;
  std::vector<double> wind{0.0, 0.0, 0.0};
  double turbulence = 0.0;
  std::vector<double> home{47.3977418, 8.5455939};
  std::string log;
  bool compare = false;
  double track_tolerance_m = 5.0;
  std::string sitl_log;
  std::string capture_sent;
  std::string capture_received;
  double gcs_heartbeat_until_s = -1.0;  ///< < 0: no ground-station heartbeat
  std::string hil_input = "sensors";
};

void write_bytes(const std::string& path, const std::vector<std::uint8_t>& bytes,
                 const char* option) {
  try {
    sim::io::write_file(path, std::span<const std::uint8_t>(bytes));
  } catch (const sim::io::OutputError& e) {
    throw sim::cli::CommandError{1, std::string(option) + ": " + e.what()};
  }
}

void print_flight(const char* what, const sim::hil::RecordedFlight& f) {
  const auto& s = f.summary;
  fmt::print(
      "{}: end {}, {:.2f} s, {:.1f} m flown, max alt {:.1f} m, mission item {} of {}{}, {} failure "
      "events\n",
      what, sim::sitl::to_string(s.end), s.duration_s, s.distance_m, s.max_alt_m, s.mission_index,
      fw::kHilMission.size(), s.mission_finished ? " (finished)" : "", f.failures.size());
  for (const auto& e : f.failures) {
    fmt::print("  failure t={:.3f} s {}->{} mask=0x{:02x}\n", static_cast<double>(e.time_ms) * 1e-3,
               e.from, e.to, e.mask);
  }
}

void run_hil(const HilOptions& o) {
  if (o.home.size() != 2 || !(o.home[0] >= -90.0 && o.home[0] <= 90.0) ||
      !(o.home[1] >= -180.0 && o.home[1] <= 180.0)) {
    throw sim::cli::CommandError{
        2, "--home: expected LAT LON in degrees within [-90, 90] and [-180, 180]"};
  }
  sim::sitl::Scenario sc;
  sc.seed = o.seed;
  sc.duration_s = o.duration_s;
  sc.failure_switch = sim::cli::parse_switch_windows(o.failure_switch);
  sc.failure_switch_channel =
      sim::hil::hil_failure_switch_channel();  // the firmware's FW_AF_RC_CHAN
  sc.sensor_noise = !o.no_noise;
  sc.wind_ned = {o.wind[0], o.wind[1], o.wind[2]};
  sc.turbulence_w20_m_s = o.turbulence;
  // The endpoint is the runner's autopilot and takes the true state each step; it sends the board
  // that state (state mode) or the runner's sensor samples (sensor mode). The board sends its
  // controls (HIL_ACTUATOR_CONTROLS, as PX4's HITL does), not pulses: the direct servo path.
  sc.state_source = sim::sitl::StateSource::Truth;
  sc.servo_pwm.reset();
  const sim::Airframe airframe = sim::default_airframe();

  sim::hil::HilEndpointConfig cfg;
  cfg.home = {static_cast<std::int32_t>(std::lround(o.home[0] * 1e7)),
              static_cast<std::int32_t>(std::lround(o.home[1] * 1e7)),
              static_cast<std::int32_t>(std::lround(sc.home_alt_msl_m * 1e3))};
  cfg.input =
      o.hil_input == "state" ? sim::hil::HilInputMode::State : sim::hil::HilInputMode::Sensors;
  cfg.reply_timeout_ms = o.reply_timeout_ms;
  cfg.first_reply_timeout_ms = static_cast<int>(o.boot_timeout_s * 1000.0);
  if (o.gcs_heartbeat_until_s >= 0.0) {
    cfg.gcs_heartbeat_until_us =
        static_cast<std::uint64_t>(std::llround(o.gcs_heartbeat_until_s * 1e6));
  }

  std::unique_ptr<sim::sitl::CsvLogWriter> log;
  std::unique_ptr<sim::sitl::CsvLogWriter> sitl_log;
  try {
    if (!o.log.empty()) log = std::make_unique<sim::sitl::CsvLogWriter>(o.log);
    if (!o.sitl_log.empty()) sitl_log = std::make_unique<sim::sitl::CsvLogWriter>(o.sitl_log);
  } catch (const std::runtime_error& e) {
    throw sim::cli::CommandError{2, std::string("--log/--sitl-log: ") + e.what()};
  }

  sim::hil::SocketPort port;
  try {
    if (!o.serial.empty()) {
      port = sim::hil::SocketPort::open_serial(o.serial, o.baud);
      fmt::print("hil: serial {} at {} baud\n", o.serial, o.baud);
    } else {
      port = sim::hil::SocketPort::accept_tcp(
          o.listen, o.port, static_cast<int>(o.accept_timeout_s * 1000.0),
          [&](std::uint16_t bound) {
            fmt::print("hil: listening on {}:{}\n", o.listen, bound);
            std::fflush(stdout);
          });
      fmt::print("hil: firmware connected (input: {})\n", sim::hil::to_string(cfg.input));
    }
  } catch (const sim::hil::LinkError& e) {
    throw sim::cli::CommandError{2, e.what()};
  }
  std::fflush(stdout);

  std::vector<std::uint8_t> sent;
  std::vector<std::uint8_t> received;
  sim::hil::HilEndpoint endpoint(port, cfg);
  endpoint.capture(o.capture_sent.empty() ? nullptr : &sent,
                   o.capture_received.empty() ? nullptr : &received);
  endpoint.set_notice([](const std::string& line) {
    std::fflush(stdout);
    fmt::print(stderr, "{}\n", line);
  });
  sim::hil::RecordedFlight hil;
  try {
    hil = sim::hil::fly_hil(endpoint, sc, airframe, log.get());
  } catch (const std::invalid_argument& e) {
    throw sim::cli::CommandError{2, e.what()};
  } catch (const sim::io::OutputError& e) {
    throw sim::cli::CommandError{1, std::string("--log: ") + e.what()};
  }
  // The captures and the log are written even when the link was lost: they show why.
  if (!o.capture_sent.empty()) write_bytes(o.capture_sent, sent, "--capture-sent");
  if (!o.capture_received.empty()) write_bytes(o.capture_received, received, "--capture-received");
  try {
    if (log) log->close();
  } catch (const sim::io::OutputError& e) {
    throw sim::cli::CommandError{1, std::string("--log: ") + e.what()};
  }

  print_flight("hil", hil);
  const auto& st = hil.link;
  fmt::print(
      "hil link: {} steps, {} replies, {} timeouts, {} stale, {} duplicate, {} rejected, {} "
      "heartbeats, "
      "{} texts ({} not kept, {} bad failure texts), {} unknown values; "
      "parser {} frames, {} crc errors, {} garbage bytes\n",
      st.steps, st.replies, st.timeouts, st.stale_replies, st.duplicate_replies,
      st.rejected_replies, st.heartbeats, st.statustexts, st.texts_dropped, st.bad_failure_texts,
      st.ignored_values, endpoint.parser_stats().frames, endpoint.parser_stats().crc_errors,
      endpoint.parser_stats().garbage_bytes);
  if (st.capture_dropped_bytes > 0) {
    fmt::print("hil capture: {} bytes beyond the {} byte limit per direction not written\n",
               st.capture_dropped_bytes, cfg.max_capture_bytes);
  }
  if (!endpoint.perf().empty()) {
    std::string line;
    for (const auto& [name, value] : endpoint.perf())
      line += fmt::format(" {}={:.0f}", name, value);
    fmt::print("hil firmware perf ({} values, last of each, firmware counter units):{}\n",
               st.perf_values, line);
  }
  if (hil.link_lost)
    throw sim::cli::CommandError{
        3, "hil: link lost at step " + std::to_string(st.steps) + ": " + endpoint.loss_text()};

  if (o.compare) {
    sim::hil::RecordedFlight ref;
    try {
      ref = sim::hil::fly_in_process(sc, airframe, cfg.input, sitl_log.get());
      if (sitl_log) sitl_log->close();
    } catch (const sim::io::OutputError& e) {
      throw sim::cli::CommandError{1, std::string("--sitl-log: ") + e.what()};
    }
    print_flight("sitl", ref);
    const sim::hil::FlightComparison c = sim::hil::compare_flights(hil, ref);
    fmt::print("compare: {}\n", c.describe());
    const bool ok = c.timeline_equal && c.max_track_error_m <= o.track_tolerance_m &&
                    hil.summary.end == ref.summary.end &&
                    hil.summary.crashed == ref.summary.crashed;
    fmt::print("compare: {} (track tolerance {:.2f} m)\n", ok ? "PASS" : "FAIL",
               o.track_tolerance_m);
    if (!ok)
      throw sim::cli::CommandError{4,
                                   "hil: the HIL flight differs from the in-process SITL flight"};
  }
}

const sim::cli::CommandRegistrar kHil{sim::cli::Command{
    "hil", "Be the MAVLink HIL simulator of a firmware (TCP server or serial device), lock-step",
    [](CLI::App& sub) {
      auto o = std::make_shared<HilOptions>();
      sub.add_option("--listen", o->listen, "address to listen on")->capture_default_str();
      sub.add_option("--port", o->port, "TCP port (PX4's convention: 4560; 0 = any free)")
          ->capture_default_str();
      sub.add_option("--serial", o->serial, "serial device instead of TCP (e.g. /dev/ttyUSB0)");
      sub.add_option("--baud", o->baud, "serial rate")->capture_default_str();
      sub.add_option("--accept-timeout", o->accept_timeout_s,
                     "wait this long for the firmware to connect, s")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      sub.add_option("--reply-timeout", o->reply_timeout_ms,
                     "wait this long for each actuator reply, ms")
          ->capture_default_str()
          ->check(CLI::Range(1, 3'600'000));
      sub.add_option(
             "--boot-timeout", o->boot_timeout_s,
             "wait this long for the reply to the first state (the firmware may be booting), s; "
             "never shorter than --reply-timeout; no reply = link lost")
          ->capture_default_str()
          ->check(CLI::Range(0.001, 3600.0));
      sub.add_option("--hil-input", o->hil_input,
                     "what the firmware is sent: sensors (HIL_SENSOR + HIL_GPS, it estimates "
                     "onboard) or state (HIL_STATE_QUATERNION, it flies the true state)")
          ->capture_default_str()
          ->check(CLI::IsMember({"sensors", "state"}));
      sub.add_option("--seed", o->seed, "seed of wind, turbulence and sensor noise");
      sub.add_option("--duration", o->duration_s, "longest flight, s")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      sub.add_option("--failure-switch", o->failure_switch,
                     "failure switch (RC channel FW_AF_RC_CHAN, as the firmware boots with it) on "
                     "between ON_S:OFF_S, seconds (repeatable)");
      sub.add_flag("--no-noise", o->no_noise, "sensors report the exact truth");
      sub.add_option("--gcs-heartbeat-until", o->gcs_heartbeat_until_s,
                     "send a ground station's HEARTBEAT (1 Hz of simulated time) until this time, "
                     "s; then the firmware's data-link-loss failsafe (NAV_DLL_ACT) sees it stop")
          ->check(CLI::Range(0.0, 1e6));
      sub.add_option("--wind", o->wind, "steady wind N E D, m/s")->expected(3);
      sub.add_option("--turbulence", o->turbulence, "Dryden W20, m/s")
          ->check(CLI::NonNegativeNumber);
      sub.add_option("--home", o->home, "home LAT LON, degrees")->expected(2);
      sub.add_option("--log", o->log, "CSV log of the HIL flight (the `fwsim fly` format)");
      sub.add_flag("--compare", o->compare,
                   "also fly the in-process SITL reference and compare (exit 4 if different)");
      sub.add_option("--track-tolerance", o->track_tolerance_m,
                     "largest allowed track difference, m")
          ->capture_default_str()
          ->check(CLI::NonNegativeNumber);
      sub.add_option("--sitl-log", o->sitl_log, "CSV log of the SITL reference (with --compare)");
      sub.add_option("--capture-sent", o->capture_sent,
                     "write every byte sent to the firmware to this file");
      sub.add_option("--capture-received", o->capture_received,
                     "write every byte received from the firmware");
      sub.callback([o] { run_hil(*o); });
    }}};

}  // namespace
