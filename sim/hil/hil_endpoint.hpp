// SPDX-License-Identifier: MIT
#pragma once
// The simulator's end of the MAVLink HIL link, as an Autopilot the lock-step SitlRunner drives
// unchanged: each tick() sends one step stamped with the tick's time, then waits (bounded,
// counted) for the HIL_ACTUATOR_CONTROLS with that time stamp and returns it. A step is, in
// sensor mode (the default, PX4's HIL set: the firmware estimates onboard), HIL_GPS when the
// simulated receiver has a new fix, RC_CHANNELS and, last, HIL_SENSOR (fields_updated: the
// sensors with a new sample); in state mode RC_CHANNELS and, last, HIL_STATE_QUATERNION (the
// true state, flown as it is). The firmware takes its mode from the first of the two it sees,
// so state mode sends no HIL_SENSOR. The autopilot's status (mission item,
// failure mask) comes back as NAMED_VALUE_FLOAT, failure transitions as STATUSTEXT; the
// firmware's perf counters as NAMED_VALUE_FLOAT `<task>_max` / `<task>_avg` (kept, not used).
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "firmware/hil/local_projection.hpp"
#include "shared/mavlink/frame_encoder.hpp"
#include "shared/mavlink/parser.hpp"
#include "sim/hil/socket_port.hpp"
#include "sim/physics/sensor_suite.hpp"
#include "sim/sitl/autopilot.hpp"

namespace sim::hil {

/// What the simulator sends the firmware as its input (`fwsim hil --hil-input`).
enum class HilInputMode : std::uint8_t {
  Sensors,  ///< HIL_SENSOR + HIL_GPS: the firmware's onboard estimator flies
  State,    ///< HIL_STATE_QUATERNION: the true state flies
};
std::string_view to_string(HilInputMode m);

/// HIL_GPS accuracy the simulated receiver reports (eph, epv, cm): its noise model's, the
/// horizontal radial RMS sqrt(2) sigma and the vertical 1.5 sigma (sim::SensorNoise).
std::uint16_t gps_eph_cm(const SensorNoise& n);
std::uint16_t gps_epv_cm(const SensorNoise& n);

struct HilEndpointConfig {
  HilInputMode input = HilInputMode::Sensors;
  fw::LocalProjection::Fix home{473977418, 85455939,
                                0};  ///< NED origin (lat/lon degE7, alt mm MSL)
  int reply_timeout_ms = 2000;       ///< wait for each HIL_ACTUATOR_CONTROLS (real time)
  /// The first state's wait (the firmware may still be booting): never shorter than
  /// reply_timeout_ms. No answer to it ends the flight at once: the firmware is not there.
  int first_reply_timeout_ms = 30000;
  /// HIL_GPS at 5 Hz when no sensor sample is attached (with one: at the receiver's fixes).
  std::uint64_t gps_period_us = 200'000;
  /// HIL_GPS fix_type and satellites_visible: the simulated receiver has neither, so a 3-D fix
  /// with 10 satellites (an open-sky u-blox M8N's); eph and epv from its noise model.
  std::uint8_t gps_fix_type = 3;
  std::uint8_t gps_satellites = 10;
  std::uint16_t gps_eph_cm = sim::hil::gps_eph_cm(SensorNoise{});
  std::uint16_t gps_epv_cm = sim::hil::gps_epv_cm(SensorNoise{});
  int max_consecutive_timeouts = 3;  ///< then the link counts as lost
  std::size_t max_texts = 1000;      ///< STATUSTEXTs kept for texts(); the rest are only counted
  std::size_t max_capture_bytes = std::size_t{64} << 20U;  ///< per direction; the rest is counted
  /// A ground station's HEARTBEAT (MAV_TYPE_GCS, system 255, component 190, as QGC) once per
  /// second of simulated time, before the step's state, while the time is below this; none by
  /// default. The firmware's data-link-loss failsafe (COM_DL_LOSS_T, NAV_DLL_ACT) then sees the
  /// heartbeats stop.
  std::optional<std::uint64_t> gcs_heartbeat_until_us;
};

struct HilEndpointStats {
  std::uint64_t steps = 0;          ///< ticks sent
  std::uint64_t replies = 0;        ///< matching HIL_ACTUATOR_CONTROLS taken (at most one per step)
  std::uint64_t timeouts = 0;       ///< ticks without a reply in time (last commands held)
  std::uint64_t stale_replies = 0;  ///< replies for an earlier tick (late, after a time-out)
  std::uint64_t duplicate_replies = 0;  ///< a second reply for a tick already answered (ignored)
  std::uint64_t rejected_replies =
      0;  ///< replies with a bad value (non-finite, out of range, a time never sent)
  std::uint64_t heartbeats = 0;     ///< HEARTBEATs from the firmware
  std::uint64_t statustexts = 0;    ///< every STATUSTEXT received
  std::uint64_t texts_dropped = 0;  ///< STATUSTEXTs beyond max_texts (counted, not kept)
  std::uint64_t bad_failure_texts =
      0;                          ///< "FAIL ..." texts that are not a failure event of this flight
  std::uint64_t perf_values = 0;  ///< NAMED_VALUE_FLOAT `*_max` / `*_avg` (firmware perf counters)
  std::uint64_t ignored_values = 0;  ///< NAMED_VALUE_FLOATs with a name the link does not define
  std::uint64_t capture_dropped_bytes = 0;  ///< bytes beyond max_capture_bytes, both directions
  std::uint64_t gcs_heartbeats = 0;         ///< ground-station HEARTBEATs sent
};

/// Why the link counts as lost.
enum class LinkLoss : std::uint8_t { None, NoFirstReply, Timeouts, Closed };

/// A failure transition as the firmware reported it ("FAIL t_ms=.. from->to mask=0x..").
struct ReportedFailure {
  std::uint64_t time_ms = 0;
  unsigned from = 0;
  unsigned to = 0;
  unsigned mask = 0;
  bool operator==(const ReportedFailure&) const = default;
};

/// Exactly the firmware's text (fw::HilLink::send_failure_event): "FAIL t_ms=<ms> <from>-><to>
/// mask=0x<2 hex digits>", decimal without signs or leading zeros, states below
/// fc::kMaxFailureStates, a mask of the five actuators; nothing before or after.
std::optional<ReportedFailure> parse_failure_text(std::string_view text);

class HilEndpoint final : public sitl::Autopilot {
 public:
  HilEndpoint(SocketPort& port, const HilEndpointConfig& config);

  /// The sensor sample of the tick (the runner's SensorSuite, updated before each tick); without
  /// one HIL_SENSOR and HIL_GPS are made from the exact state.
  void attach_sensors(const SensorSample* sensors) { sensors_ = sensors; }
  /// Copies of every byte sent and received (for the interop capture); null = none.
  void capture(std::vector<std::uint8_t>* sent, std::vector<std::uint8_t>* received) {
    sent_capture_ = sent;
    received_capture_ = received;
  }

  fc::ActuatorCommands tick(std::uint64_t now_us, const fc::VehicleState& state,
                            const hal::RcFrame& rc) override;
  sitl::AutopilotStatus status() const override { return status_; }

  /// Where the endpoint says what goes wrong while it happens (time-outs, ignored texts, the
  /// link's loss): one line each, bounded in number. None by default.
  void set_notice(std::function<void(const std::string&)> notice) { notice_ = std::move(notice); }

  /// Ends the session: COMMAND_LONG MAV_CMD_PREFLIGHT_REBOOT_SHUTDOWN(2); true if it was acked
  /// within the reply time-out (no wait when the link is lost).
  bool shutdown();

  bool link_lost() const { return loss() != LinkLoss::None; }
  LinkLoss loss() const;
  /// The loss in words, e.g. "the firmware closed the connection (Connection reset by peer)".
  std::string loss_text() const;
  const HilEndpointStats& stats() const { return stats_; }
  const fc::mavlink::ParserStats& parser_stats() const { return parser_.stats(); }
  const std::vector<ReportedFailure>& failures() const { return failures_; }
  const std::vector<std::string>& texts() const { return texts_; }
  /// The last value of each perf NAMED_VALUE_FLOAT, by name (firmware counter units).
  const std::map<std::string, float>& perf() const { return perf_; }

 private:
  template <class M>
  void send(const M& m);
  template <class M>
  void send_with(fc::mavlink::FrameEncoder& enc, const M& m);
  void send_sensor(std::uint64_t now_us, const fc::VehicleState& state, double alt_msl);
  void send_gps_if_new(std::uint64_t now_us, const Eigen::Vector3d& pos,
                       const Eigen::Vector3d& vel);
  void send_rc(std::uint64_t now_us, const hal::RcFrame& rc);
  void send_state(std::uint64_t now_us, const fc::VehicleState& state, const Eigen::Vector3d& pos,
                  const Eigen::Vector3d& vel);
  void handle(const fc::mavlink::Frame& f, std::uint64_t now_us, bool& got_reply);
  void handle_reply(const fc::mavlink::Frame& f, std::uint64_t now_us, bool& got_reply);
  void handle_text(const fc::mavlink::Frame& f);
  /// Reads and handles frames until a reply for `now_us` or the time-out; false on time-out.
  bool pump(int timeout_ms, std::uint64_t now_us, bool& got_reply);
  void receive(std::span<const std::uint8_t> bytes, std::uint64_t now_us, bool& got_reply);
  void capture_into(std::vector<std::uint8_t>* to, std::span<const std::uint8_t> bytes);
  void notice(const std::string& line, std::uint64_t& count);

  SocketPort& port_;
  HilEndpointConfig cfg_;
  fw::LocalProjection projection_;
  /// System 1, component 200: how PX4's Gazebo plugin signs its HIL messages (0 is broadcast).
  fc::mavlink::FrameEncoder encoder_{{1, 200}};
  /// The ground station's own address (QGC's): its heartbeats are not the simulator's.
  fc::mavlink::FrameEncoder gcs_encoder_{{255, 190}};
  std::uint64_t next_gcs_heartbeat_us_ = 0;
  fc::mavlink::Parser parser_;
  const SensorSample* sensors_ = nullptr;
  std::vector<std::uint8_t>* sent_capture_ = nullptr;
  std::vector<std::uint8_t>* received_capture_ = nullptr;
  fc::ActuatorCommands commands_{};
  sitl::AutopilotStatus status_{};
  HilEndpointStats stats_{};
  std::vector<ReportedFailure> failures_;
  std::vector<std::string> texts_;
  std::map<std::string, float> perf_;
  std::uint64_t next_gps_us_ = 0;
  /// Times of the last states sent (a ring): a failure event must name one of them.
  std::array<std::uint64_t, 16> recent_states_us_{};
  std::uint64_t last_state_us_ = 0;               ///< time of the last state sent
  std::optional<std::uint64_t> last_reply_us_;    ///< time of the last step answered
  std::optional<std::uint64_t> last_failure_ms_;  ///< time of the last failure event taken
  std::function<void(const std::string&)> notice_;
  std::uint64_t timeout_notices_ = 0;
  std::uint64_t text_notices_ = 0;
  int consecutive_timeouts_ = 0;
  bool first_reply_missed_ = false;
  bool ack_seen_ = false;
};

}  // namespace sim::hil
