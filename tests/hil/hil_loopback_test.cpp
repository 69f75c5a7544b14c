// SPDX-License-Identifier: MIT
// HIL test 1: the simulator's HIL endpoint <-> the firmware's real main loop
// (fw::run_main_loop: fw::HilLink + fw::FlightApp) over a socketpair, flying fw::kHilMission with
// the failure chain on; compared with the in-process SITL flight of the same seed. Sensor mode
// (HIL_SENSOR + HIL_GPS, the onboard estimator flies; SITL on its estimator) for the flight and
// its repeatability, state mode (HIL_STATE_QUATERNION; SITL on truth) once more: about 2.6 s per
// flight here.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "firmware/app/flight_app.hpp"
#include "firmware/app/param_table.hpp"
#include "firmware/boards/common/main_loop.hpp"
#include "firmware/hil/hil_mission.hpp"
#include "firmware/hil/hil_params.hpp"
#include "shared/mavlink/command_ack.hpp"
#include "shared/mavlink/command_long.hpp"
#include "shared/mavlink/heartbeat.hpp"
#include "shared/mavlink/hil_actuator_controls.hpp"
#include "shared/mavlink/hil_state_quaternion.hpp"
#include "shared/mavlink/mission_protocol.hpp"
#include "shared/mavlink/named_value_float.hpp"
#include "shared/mavlink/parser.hpp"
#include "shared/mavlink/statustext.hpp"
#include "sim/hil/hil_flight.hpp"
#include "sim/sitl/flight_app_autopilot.hpp"
#include "tests/hil/host_board.hpp"

// What the board start-up provides on target: a stack to measure (none here) and the heap count.
extern "C" {
std::uint32_t __stack_bottom[1];
std::uint32_t __stack_top[1];
}
namespace fw {
std::uint32_t heap_requests() {
  return 0;
}
}  // namespace fw

namespace {

/// Track tolerance: the link carries position in degE7/mm, velocity and airspeed in cm/s and
/// acceleration in mG (as PX4 v1.10's HIL reads it), and home is the first fix (on the gear, not
/// the simulator's NED origin), so the closed loop sees a slightly different state than SITL's
/// exact one; the tracks stay within this of each other.
constexpr double kTrackToleranceM = 5.0;

sim::sitl::Scenario scenario() {
  sim::sitl::Scenario sc;
  sc.seed = 7;
  sc.duration_s = 90.0;
  sc.failure_switch = {{20'000'000, 70'000'000}};  // failure chain on from 20 s to 70 s
  // As `fwsim hil`: the endpoint takes the true state from the runner (it sends the board that
  // state or the sensor samples, by mode; fly_in_process sets its own state source from the mode)
  // and the controls the board sends (HIL_ACTUATOR_CONTROLS) go straight to the servos.
  sc.state_source = sim::sitl::StateSource::Truth;
  sc.servo_pwm.reset();
  return sc;
}

struct HilRun {
  sim::hil::RecordedFlight flight;
  fw::MainLoopStats firmware;
  std::string console;
  std::vector<std::uint8_t> sent, received;
  std::uint64_t board_waits_expired =
      0;  ///< the firmware's reads that gave up waiting (none in lock-step)
};

/// The endpoint's real-time waits only bound a broken peer; on a loaded host a thread may wait
/// seconds for a core, so the test allows far more than any scheduling delay (a time-out would
/// still fail the test: it counts them, and lock-step needs none).
sim::hil::HilEndpointConfig patient_endpoint(sim::hil::HilInputMode input) {
  sim::hil::HilEndpointConfig cfg;
  cfg.input = input;
  cfg.reply_timeout_ms = 120'000;
  cfg.first_reply_timeout_ms = 120'000;
  return cfg;
}

HilRun fly_through_link(sim::hil::HilInputMode input = sim::hil::HilInputMode::Sensors) {
  auto [sim_end, fw_end] = sim::hil::SocketPort::pair();
  HilRun run;
  hiltest::HostBoard board(fw_end);
  std::thread firmware([&] { run.firmware = fw::run_main_loop(board); });
  {
    sim::hil::HilEndpoint endpoint(sim_end, patient_endpoint(input));
    endpoint.capture(&run.sent, &run.received);
    run.flight = sim::hil::fly_hil(endpoint, scenario(), sim::default_airframe());
  }
  firmware.join();
  run.console = board.console().text;
  run.board_waits_expired = board.telemetry().waits_expired;
  return run;
}

/// The firmware's frames, in order (to name the first difference between two runs).
std::vector<fc::mavlink::Frame> frames_of(const std::vector<std::uint8_t>& bytes) {
  std::vector<fc::mavlink::Frame> frames;
  fc::mavlink::Parser parser;
  parser.push(std::span<const std::uint8_t>(bytes),
              [&](const fc::mavlink::Frame& f) { frames.push_back(f); });
  return frames;
}

/// The console from its last line that starts with `prefix`.
std::string console_from_last(const std::string& console, const std::string& prefix) {
  const std::size_t at = console.rfind("\n" + prefix);
  return at == std::string::npos ? std::string() : console.substr(at + 1);
}

void write_file(const std::string& name, const std::vector<std::uint8_t>& bytes) {
  std::ofstream f(std::string(HIL_CAPTURE_DIR) + "/" + name, std::ios::binary);
  f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

TEST(HilSetup, FirmwareFliesWhatSitlFlies) {
  // The HIL images' parameter changes (also SITL's) are accepted, and the HIL mission is valid.
  fc::ParamStore params{fw::kParamTable};
  ASSERT_EQ(params.set_all(fw::kHilParamOverrides).error, fc::ParamError::None);
  const fw::AppConfigResult cfg = fw::load_app_config(params);
  ASSERT_TRUE(cfg.ok());
  fw::FlightApp app(cfg.config);
  EXPECT_TRUE(app.load_mission(fw::kHilMission).ok());
}

TEST(HilLoopback, FlightMatchesInProcessSitl) {
  const HilRun hil = fly_through_link();
  const sim::hil::RecordedFlight sitl = sim::hil::fly_in_process(
      scenario(), sim::default_airframe(), sim::hil::HilInputMode::Sensors);
  const sim::hil::FlightComparison c = sim::hil::compare_flights(hil.flight, sitl);
  std::printf("%s\n", c.describe().c_str());
  std::printf("sitl: end %s at %.2f s, mission item %zu, max alt %.1f m\n",
              std::string(sim::sitl::to_string(sitl.summary.end)).c_str(), sitl.summary.duration_s,
              sitl.summary.mission_index, sitl.summary.max_alt_m);
  for (const auto& e : hil.flight.failures) {
    std::printf("hil failure event t=%llu ms %u->%u mask=0x%02x\n",
                static_cast<unsigned long long>(e.time_ms), e.from, e.to, e.mask);
  }
  std::printf("firmware: %s", console_from_last(hil.console, "t_us=").c_str());

  // The link worked in lock-step: every tick answered, nothing rejected on either side.
  EXPECT_FALSE(hil.flight.link_lost);
  EXPECT_EQ(hil.flight.link.timeouts, 0U);
  EXPECT_EQ(hil.flight.link.stale_replies, 0U);
  EXPECT_EQ(hil.flight.link.rejected_replies, 0U);
  EXPECT_EQ(hil.flight.link.replies, hil.flight.link.steps);
  EXPECT_EQ(hil.firmware.hil_steps, hil.flight.link.steps);
  EXPECT_TRUE(hil.firmware.shutdown);
  EXPECT_GE(hil.flight.link.heartbeats, 1U);

  // The flight: launched, flew the mission, the failure chain acted, same end as SITL.
  EXPECT_TRUE(sitl.summary.mission_finished);
  EXPECT_EQ(hil.flight.summary.end, sitl.summary.end);
  EXPECT_GT(hil.flight.summary.max_alt_m, 20.0);
  EXPECT_GT(sitl.failures.size(), 0U);
  EXPECT_TRUE(c.timeline_equal) << c.describe();
  EXPECT_EQ(hil.flight.failures, sitl.failures);
  EXPECT_GT(c.compared_points, 5000U);
  EXPECT_LE(c.max_track_error_m, kTrackToleranceM) << c.describe();

  // Perf counters: NAMED_VALUE_FLOAT max and mean per task every 10 s of sim time (the first state
  // is at 0), and the table on the console at the end, one line per task.
  const std::uint64_t last_state_us = (hil.flight.link.steps - 1) * fc::kBaseTickUs;
  EXPECT_EQ(hil.flight.link.perf_values,
            2 * fw::kTaskCount * (last_state_us / fw::kPerfReportPeriodUs));
  const std::string table = console_from_last(hil.console, "perf: t_us=");
  EXPECT_NE(table.find(" unit=counts budget_unit=instructions\n"), std::string::npos) << table;
  for (const fw::TaskBudget& b : fw::kTaskBudgets) {
    EXPECT_NE(table.find("\nperf task=" + std::string(b.name) + " count="), std::string::npos)
        << b.name;
  }
  // Every task ran, the estimator included: this HIL flight is fed PX4's HIL set (HIL_SENSOR,
  // HIL_GPS) and flies on the onboard estimate. The link took every step as a sensor step.
  EXPECT_EQ(table.find("count=0 "), std::string::npos) << table;
  EXPECT_NE(
      hil.console.find("hil states=0 sensors=" + std::to_string(hil.firmware.hil_steps) + " gps="),
      std::string::npos)
      << hil.console;

  write_file("hil_sent_by_sim.bin", hil.sent);
  write_file("hil_sent_by_firmware.bin", hil.received);
}

TEST(HilLoopback, StateModeFliesTheTrueStateAsSitlOnTruth) {
  // `--hil-input state`: HIL_STATE_QUATERNION flies, the estimator does not run, and the flight
  // is the in-process one on the true state.
  const HilRun hil = fly_through_link(sim::hil::HilInputMode::State);
  const sim::hil::RecordedFlight sitl =
      sim::hil::fly_in_process(scenario(), sim::default_airframe(), sim::hil::HilInputMode::State);
  const sim::hil::FlightComparison c = sim::hil::compare_flights(hil.flight, sitl);
  std::printf("state mode: %s\n", c.describe().c_str());
  EXPECT_FALSE(hil.flight.link_lost);
  EXPECT_EQ(hil.flight.link.timeouts, 0U);
  EXPECT_EQ(hil.flight.link.replies, hil.flight.link.steps);
  EXPECT_EQ(hil.firmware.hil_steps, hil.flight.link.steps);
  EXPECT_TRUE(sitl.summary.mission_finished);
  EXPECT_EQ(hil.flight.summary.end, sitl.summary.end);
  EXPECT_TRUE(c.timeline_equal) << c.describe();
  EXPECT_GT(c.compared_points, 5000U);
  EXPECT_LE(c.max_track_error_m, kTrackToleranceM) << c.describe();
  const std::string table = console_from_last(hil.console, "perf: t_us=");
  EXPECT_NE(table.find("perf task=estimator count=0 "), std::string::npos) << table;
  EXPECT_NE(hil.console.find("hil states=" + std::to_string(hil.firmware.hil_steps) +
                             " sensors=0 gps=0 "),
            std::string::npos)
      << hil.console;
}

TEST(HilLoopback, LockStepMakesItRepeatable) {
  const HilRun a = fly_through_link();
  const HilRun b = fly_through_link();
  ASSERT_EQ(a.flight.track.size(), b.flight.track.size());
  for (std::size_t i = 0; i < a.flight.track.size(); ++i) {
    ASSERT_EQ(a.flight.track[i].pos_ned, b.flight.track[i].pos_ned) << "tick " << i;
  }
  // The firmware sent the very same frames, perf values included: the board's clock and cost
  // counter count readings, and its port waits for the simulator, so nothing times the host.
  const std::vector<fc::mavlink::Frame> fa = frames_of(a.received);
  const std::vector<fc::mavlink::Frame> fb = frames_of(b.received);
  EXPECT_EQ(a.board_waits_expired, 0U);
  EXPECT_EQ(b.board_waits_expired, 0U);
  EXPECT_EQ(a.firmware.loops, b.firmware.loops);  // the board clock saw the same periods
  ASSERT_EQ(fa.size(), fb.size());
  for (std::size_t i = 0; i < fa.size(); ++i) {
    ASSERT_EQ(fa[i].msgid, fb[i].msgid) << "frame " << i;
    ASSERT_EQ(fa[i].seq, fb[i].seq) << "frame " << i;
    ASSERT_EQ(fa[i].payload_length, fb[i].payload_length) << "frame " << i;
    ASSERT_EQ(fa[i].payload, fb[i].payload) << "frame " << i;
  }
  EXPECT_EQ(a.received, b.received);
  EXPECT_EQ(a.sent, b.sent);
  std::printf("firmware frames: %zu and %zu, %zu and %zu bytes; loops %llu and %llu\n", fa.size(),
              fb.size(), a.received.size(), b.received.size(),
              static_cast<unsigned long long>(a.firmware.loops),
              static_cast<unsigned long long>(b.firmware.loops));
}

/// A ground station and a simulator scripted by hand against the real main loop: frames go out
/// from 255/190 and the replies are read until one satisfies a predicate.
class ScriptedPeer {
 public:
  explicit ScriptedPeer(sim::hil::SocketPort& port) : port_(port) {}
  template <class M>
  void send(const M& m) {
    std::array<std::uint8_t, fc::mavlink::kMaxFrameLength> buf{};
    const std::size_t n = enc_.encode(m, buf);
    std::size_t sent = 0;
    while (sent < n)
      sent += port_.write(std::span<const std::uint8_t>(buf.data() + sent, n - sent));
  }
  /// Frames until (and with) the first of id `msgid`; empty if the link closed or stayed silent
  /// for two minutes (a hung firmware, not a slow host).
  std::vector<fc::mavlink::Frame> until(std::uint32_t msgid) {
    std::vector<fc::mavlink::Frame> got;
    bool done = false;
    std::array<std::uint8_t, 1> b{};
    int silent_polls = 0;
    while (!done) {
      if (port_.read(b) == 0) {
        if (port_.closed() || ++silent_polls > 1200) return {};
        (void)port_.wait_readable(100);
        continue;
      }
      silent_polls = 0;
      parser_.push(b, [&](const fc::mavlink::Frame& f) {
        got.push_back(f);
        done = done || f.msgid == msgid;
      });
    }
    return got;
  }

 private:
  sim::hil::SocketPort& port_;
  fc::mavlink::FrameEncoder enc_{{255, 190}};
  fc::mavlink::Parser parser_;
};

std::vector<std::string> texts_of(const std::vector<fc::mavlink::Frame>& frames) {
  std::vector<std::string> t;
  for (const auto& f : frames) {
    if (f.msgid == fc::mavlink::Statustext::kId) {
      t.emplace_back(
          fc::mavlink::char_field_view(fc::mavlink::decode<fc::mavlink::Statustext>(f)->text));
    }
  }
  return t;
}

TEST(HilLoopback, AMissionTheStartRefusesIsNotFlownAndTheBoardStaysDisarmed) {
  // An AMSL take-off at 400 m passes the upload (home's height is not known yet) and is below
  // home (488 m, the first state) at the start: PX4 then has no valid mission and does not start
  // AUTO_MISSION. The board used to fly its built-in mission instead.
  namespace mav = fc::mavlink;
  auto [sim_end, fw_end] = sim::hil::SocketPort::pair();
  hiltest::HostBoard board(fw_end);
  fw::MainLoopStats stats;
  std::thread firmware([&] { stats = fw::run_main_loop(board); });
  ScriptedPeer peer(sim_end);
  // The upload and the first state in one go: the board's port waits for the next byte (it
  // stands for a simulator that always sends), so the peer does not wait for the replies.
  mav::MissionCount count;
  count.target_system = 1;
  count.count = 1;
  peer.send(count);
  mav::MissionItemInt takeoff;
  takeoff.target_system = 1;
  takeoff.command = 22;
  takeoff.frame = mav::mav_frame::kGlobalInt;
  takeoff.x = 473977418;
  takeoff.y = 85455939;
  takeoff.z = 400.0F;  // m AMSL
  peer.send(takeoff);
  mav::HilStateQuaternion st;
  st.time_usec = 4000;
  st.attitude_quaternion = {1.0F, 0.0F, 0.0F, 0.0F};
  st.lat = 473977418;
  st.lon = 85455939;
  st.alt = 488000;  // mm AMSL: home
  peer.send(st);
  const auto step = peer.until(mav::HilActuatorControls::kId);
  ASSERT_FALSE(step.empty());
  const auto ack = std::find_if(step.begin(), step.end(), [](const mav::Frame& f) {
    return f.msgid == mav::MissionAck::kId;
  });
  ASSERT_NE(ack, step.end());
  EXPECT_EQ(mav::decode<mav::MissionAck>(*ack)->type, 0);  // accepted at upload
  const std::vector<std::string> texts = texts_of(step);
  EXPECT_NE(std::find(texts.begin(), texts.end(), "mission refused: item 0: below home"),
            texts.end());
  EXPECT_NE(std::find(texts.begin(), texts.end(), "mission: not started, disarmed"), texts.end());
  EXPECT_EQ(std::find(texts.begin(), texts.end(), "mission: flying the uploaded mission"),
            texts.end());
  // Disarmed: the simulator applies no command (the board's PWM is at its disarmed values).
  EXPECT_EQ(mav::decode<mav::HilActuatorControls>(step.back())->mode & mav::mode_flag::kSafetyArmed,
            0);
  // The next state, two seconds on: its heartbeat (due on the states' clock) shows disarmed.
  st.time_usec = 2'000'000;
  peer.send(st);
  const auto later = peer.until(mav::HilActuatorControls::kId);
  const auto hb = std::find_if(later.begin(), later.end(),
                               [](const mav::Frame& f) { return f.msgid == mav::Heartbeat::kId; });
  ASSERT_NE(hb, later.end());
  EXPECT_EQ(mav::decode<mav::Heartbeat>(*hb)->base_mode & mav::mode_flag::kSafetyArmed, 0);
  EXPECT_EQ(mav::decode<mav::Heartbeat>(*hb)->system_status, 3);  // MAV_STATE_STANDBY
  EXPECT_EQ(
      mav::decode<mav::HilActuatorControls>(later.back())->mode & mav::mode_flag::kSafetyArmed, 0);

  mav::CommandLong arm;  // arming in Mission: denied, answered to the requester
  arm.target_system = 1;
  arm.command = mav::mav_cmd::kComponentArmDisarm;
  arm.param[0] = 1.0F;
  peer.send(arm);
  const auto acked = peer.until(mav::CommandAck::kId);
  ASSERT_FALSE(acked.empty());
  const mav::CommandAck a = *mav::decode<mav::CommandAck>(acked.back());
  EXPECT_EQ(a.result, static_cast<std::uint8_t>(mav::MavResult::Denied));
  EXPECT_EQ(a.target_system, 255);
  EXPECT_EQ(a.target_component, 190);

  mav::CommandLong shutdown;
  shutdown.target_system = 1;
  shutdown.command = mav::mav_cmd::kPreflightRebootShutdown;
  shutdown.param[0] = 2.0F;
  peer.send(shutdown);
  ASSERT_FALSE(peer.until(mav::CommandAck::kId).empty());
  firmware.join();
  EXPECT_TRUE(stats.shutdown);
  EXPECT_NE(board.console().text.find("refused at the start (item 0: below home): not started"),
            std::string::npos)
      << board.console().text;
}

}  // namespace
