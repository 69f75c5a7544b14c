// SPDX-License-Identifier: MIT
#pragma once
// The firmware's end of the MAVLink HIL link (PX4 v1.10's HITL conventions). The simulator's
// stream sets the input mode for the session (fw::HilInput): the first HIL_SENSOR or
// HIL_STATE_QUATERNION that passes its checks decides, and the other is then not flown.
//   in:  HIL_SENSOR (+ HIL_GPS, sent before it when new) -> fw::SensorInput (sensor mode, PX4's
//          HIL set: the onboard estimator flies; each HIL_SENSOR closes a step, checked and
//          stored on arrival, converted by take_sensor_input(); see hil_sensor_input.hpp for the
//          units, checks and freshness)
//        HIL_STATE_QUATERNION -> fc::VehicleState (state mode: flown as the state; it closes a
//          step)
//        RC_CHANNELS / HIL_RC_INPUTS_RAW -> hal::RcFrame (failure switch on channel 8)
//        COMMAND_LONG         -> COMMAND_ACK; MAV_CMD_PREFLIGHT_REBOOT_SHUTDOWN(param1 = 2) ends,
//                                the others go to the ground-station server (fw::GcsServer)
//        HEARTBEAT from a GCS -> counted (the data link is alive: PX4's data-link-loss source)
//        parameter and mission protocols -> fw::GcsServer, when one is attached
//   out: HIL_ACTUATOR_CONTROLS, HEARTBEAT (1 Hz, PX4's autopilot type and custom modes),
//        STATUSTEXT (failure transitions, failsafes), NAMED_VALUE_FLOAT (mission item, failure
//        state/mask, on change; perf counters, when asked), the GcsServer's replies and streams.
// Every rejected or stale input is counted. No heap, no clock: times come from the caller.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "firmware/hil/fw_land_detector.hpp"
#include "firmware/hil/gcs_server.hpp"
#include "firmware/hil/hil_sensor_input.hpp"
#include "firmware/hil/local_projection.hpp"
#include "firmware/perf/perf_report.hpp"
#include "hal/rc_input.hpp"
#include "hal/serial_port.hpp"
#include "shared/core/actuator.hpp"
#include "shared/core/schedule.hpp"
#include "shared/core/vehicle_state.hpp"
#include "shared/failsafe/failsafe_types.hpp"
#include "shared/failsafe/loss_monitor.hpp"
#include "shared/failure/failure_event.hpp"
#include "shared/mavlink/frame.hpp"
#include "shared/mavlink/frame_encoder.hpp"
#include "shared/mavlink/hil_gps.hpp"
#include "shared/mavlink/hil_sensor.hpp"
#include "shared/mavlink/named_value_float.hpp"
#include "shared/mavlink/parser.hpp"

namespace fw {

/// What the simulator feeds the flight application: decided by the first HIL_SENSOR or
/// HIL_STATE_QUATERNION accepted, for the whole session.
enum class HilInput : std::uint8_t { Undecided, Sensors, State };

struct HilLinkStats {
  std::uint32_t states = 0;   ///< HIL_STATE_QUATERNION accepted (sensor mode: counted, not flown)
  std::uint32_t sensors = 0;  ///< HIL_SENSOR accepted
  std::uint32_t gps = 0;      ///< HIL_GPS accepted
  std::uint32_t gps_unusable = 0;    ///< of them, below EKF2's quality requirements (not fused)
  std::uint32_t steps = 0;           ///< steps of the session's input mode
  std::uint32_t rc_frames = 0;       ///< RC_CHANNELS / HIL_RC_INPUTS_RAW accepted
  std::uint32_t commands = 0;        ///< COMMAND_LONG addressed to us
  std::uint32_t gcs_heartbeats = 0;  ///< HEARTBEAT with MAV_TYPE_GCS
  std::uint32_t rejected = 0;        ///< inputs with non-finite or out-of-range fields
  std::uint32_t stale = 0;           ///< states/sensors whose time did not advance
  std::uint32_t ignored = 0;         ///< valid frames of messages we do not use
  std::uint32_t actuators_sent = 0;
  std::uint32_t tx_dropped_bytes = 0;  ///< bytes the port did not take (link too slow)
  std::uint32_t acks_dropped = 0;      ///< COMMAND_ACKs owed that did not fit the queue
};

class HilLink {
 public:
  static constexpr std::uint64_t kHeartbeatPeriodUs = 1'000'000;
  /// Below this height above home (the first fix) the vehicle counts as landed. With home taken at
  /// rest on the gear this is the SITL runner's rule (CG within 5 cm of its rest height).
  static constexpr float kLandedHeightM = 0.05F;
  static constexpr std::uint16_t kCmdRebootShutdown = 246;  ///< MAV_CMD_PREFLIGHT_REBOOT_SHUTDOWN
  /// COMMAND_ACKs owed at once (a read stops at each command, so one is the usual).
  static constexpr std::size_t kAckQueue = 4;
  /// Sensor mode: the longest time one IMU sample is integrated over (five base ticks), us.
  static constexpr std::uint64_t kMaxImuDtUs = 5 * fc::kBaseTickUs;

  explicit HilLink(fc::mavlink::LinkAddress self = {1, 1}) : encoder_(self) {}

  /// Serves a ground station on this link (null: none). `gcs` must outlive the link.
  void attach_gcs(GcsServer* gcs) { gcs_ = gcs; }

  /// Feeds received bytes; returns true if a new step arrived (the caller then ticks once).
  bool receive(std::span<const std::uint8_t> bytes);

  /// Reads what `port` has waiting; true when a new step arrived. Stops at the first new step so
  /// that each step is ticked once even if the next one is already in the port, and at a command
  /// (its ack is owed now: the simulator waits for it, e.g. for the shutdown's, without sending
  /// more).
  template <hal::SerialPort P>
  bool poll(P& port) {
    std::array<std::uint8_t, 1> b{};
    while (!pending_step_ && ack_count_ == 0 && port.read(b) == 1U) receive(b);
    flush_gcs(port);  // replies to what was just read (parameters, mission items)
    const bool fresh = pending_step_;
    pending_step_ = false;
    return fresh;
  }

  HilInput input() const { return input_; }
  /// The last step's time stamp (the simulator's clock, us): the time the app ticks at.
  std::uint64_t step_time_us() const { return step_time_us_; }
  /// Sensor mode: the last step's sensor input (the app's sensor tick). The frame handler only
  /// validates and stores the step's HIL_SENSOR (and HIL_GPS); the conversion and the land
  /// detector run here, on the first call after the step, so that the parser's time is that of
  /// the bytes. Every call for one step returns the same buffer, the drivers' of this step: the
  /// application's sensor tick attacks it in place (FlightApp::tick), once per step.
  SensorInput& take_sensor_input();
  /// Sensor mode: the state the app flew at step `time_us` (its estimate), kept as state() and
  /// fix() for the telemetry.
  void set_estimate(std::uint64_t time_us, const fc::VehicleState& s);
  /// State mode: the last state; sensor mode: the estimate of set_estimate().
  const fc::VehicleState& state() const { return state_; }
  /// The state's position (lat/lon degE7, alt mm AMSL): state mode the state's own.
  const LocalProjection::Fix& fix() const { return fix_; }
  bool ack_pending() const { return ack_count_ != 0; }
  const hal::RcFrame& rc() const { return rc_; }
  bool has_rc() const { return stats_.rc_frames > 0; }
  const fc::mavlink::HilSensor& sensor() const { return sensor_; }
  const fc::mavlink::HilGps& gps() const { return gps_; }
  const LocalProjection& projection() const { return projection_; }
  bool shutdown_requested() const { return shutdown_; }
  HilReject last_reject() const { return last_reject_; }
  const HilLinkStats& stats() const { return stats_; }
  const fc::mavlink::ParserStats& parser_stats() const { return parser_.stats(); }

  // ---- output: each encodes one frame into a scratch buffer and writes it to the port ----

  /// HIL_ACTUATOR_CONTROLS for the step at `time_us` (the state's time: the simulator matches it).
  template <hal::SerialPort P>
  void send_actuators(P& port, std::uint64_t time_us, const fc::ActuatorCommands& c, bool armed) {
    send(port, encode_actuators(time_us, c, armed));
    ++stats_.actuators_sent;
  }
  /// HEARTBEAT when a second has passed since the last one (first call: at once). A `now_us` more
  /// than two periods before the due time means the caller switched time base (simulated <->
  /// board clock, when the link comes or goes): then it is due at once. As PX4 v1.10 sends it:
  /// MAV_TYPE_FIXED_WING, MAV_AUTOPILOT_PX4, the custom mode of `nav` (px4_custom_mode), and
  /// from the arming state (`armed`) base mode SAFETY_ARMED and system status ACTIVE (armed) or
  /// STANDBY (get_mavlink_mode_state: a failsafe does not change it; a lockdown or termination
  /// is armed with the outputs at their disarmed values).
  template <hal::SerialPort P>
  void send_heartbeat_if_due(P& port, std::uint64_t now_us, bool armed,
                             fc::NavState nav = fc::NavState::Mission) {
    if (heartbeat_sent_ && now_us < next_heartbeat_us_ &&
        next_heartbeat_us_ - now_us <= 2 * kHeartbeatPeriodUs) {
      return;
    }
    heartbeat_sent_ = true;
    next_heartbeat_us_ = now_us + kHeartbeatPeriodUs;
    send(port, encode_heartbeat(armed, nav));
  }
  /// The arming state a heartbeat shows for the board's `armed` (HIL: armed while states flow,
  /// unless disarmed by command) and `nav`: a lockdown or termination is armed with its outputs
  /// at their disarmed values (PX4 keeps arming_state ARMED); without a state nothing is armed.
  static constexpr bool reports_armed(bool armed, fc::NavState nav) {
    return armed && nav != fc::NavState::NoState;
  }
  /// The ground-station server's streams for this period (`v`: the vehicle as it is), and its
  /// replies; nothing without a server.
  template <hal::SerialPort P>
  void send_gcs(P& port, const GcsVehicle& v) {
    if (gcs_ == nullptr) return;
    gcs_->service(v, encoder_);
    flush_gcs(port);
  }
  /// STATUSTEXT (severity MAV_SEVERITY) with `text` cut to 50 characters.
  template <hal::SerialPort P>
  void send_statustext(P& port, std::uint8_t severity, std::string_view text) {
    send(port, encode_statustext(severity, text));
  }
  /// STATUSTEXT for a failure transition: "FAIL t_ms=<ms> <from>-><to> mask=0x<hex>".
  template <hal::SerialPort P>
  void send_failure_event(P& port, const fc::FailureEvent& e) {
    send(port, encode_failure_event(e));
  }
  /// STATUSTEXT for a failsafe entry or exit of the flight application:
  /// "FS t_ms=<ms> <from>-><to> lost=0x<causes>" (fc::failsafe_cause bits; CRITICAL while any
  /// loss is in force, INFO when the last one ended).
  template <hal::SerialPort P>
  void send_failsafe_event(P& port, const fc::FailsafeEvent& e) {
    send(port, encode_failsafe_event(e));
  }
  /// STATUSTEXT for the loss of the HIL state on the board's clock: "FS board_ms=<ms> HIL state
  /// lost, outputs safe" (CRITICAL) or "FS board_ms=<ms> HIL state back" (INFO).
  template <hal::SerialPort P>
  void send_state_loss(P& port, fc::LossChange change, std::uint64_t board_us) {
    send(port, encode_state_loss(change, board_us));
  }
  /// NAMED_VALUE_FLOAT MIS_IDX, MIS_DONE, FAIL_ST, FAIL_MASK, each only when it changed (all on
  /// the first call), stamped with `time_us`. The simulator reads them as the autopilot's status.
  template <hal::SerialPort P>
  void send_status_if_changed(P& port, std::uint64_t time_us, std::uint32_t mission_index,
                              bool mission_finished, std::uint8_t failure_state,
                              std::uint8_t failure_mask) {
    const std::array<float, 4> now{
        static_cast<float>(mission_index), mission_finished ? 1.0F : 0.0F,
        static_cast<float>(failure_state), static_cast<float>(failure_mask)};
    for (std::size_t i = 0; i < now.size(); ++i) {
      if (status_sent_ && now[i] == last_status_[i]) continue;
      send(port, encode_named_value(time_us, kStatusNames[i], now[i]));
      last_status_[i] = now[i];
    }
    status_sent_ = true;
  }
  /// NAMED_VALUE_FLOAT `<short>_max` and `<short>_avg` per task of fw::kTaskBudgets (names:
  /// fw::kTaskBudgets' short names), values in the board's counter units, stamped with `time_us`.
  /// `source` has perf(Task) (fw::BoardPerf, fw::FlightApp). Two frames per task: send it every few
  /// seconds.
  template <hal::SerialPort P, class Source>
  void send_perf(P& port, const Source& source, std::uint64_t time_us) {
    send_perf_values(
        source, static_cast<std::uint32_t>(time_us / 1000U),
        [&](const fc::mavlink::NamedValueFloat& m) { send(port, encode_named_value(m)); });
  }
  /// Writes any COMMAND_ACK owed for received commands (each addressed to its requester; one that
  /// did not fit the queue of kAckQueue is counted in acks_dropped).
  template <hal::SerialPort P>
  void send_pending_acks(P& port) {
    for (std::size_t i = 0; i < ack_count_; ++i) send(port, encode_ack(acks_[i]));
    ack_count_ = 0;
    flush_gcs(port);
  }

  static constexpr std::array<std::string_view, 4> kStatusNames{"MIS_IDX", "MIS_DONE", "FAIL_ST",
                                                                "FAIL_MASK"};

 private:
  struct Encoded {
    std::array<std::uint8_t, fc::mavlink::kMaxFrameLength> bytes{};
    std::size_t length = 0;
  };
  struct Ack {
    std::uint16_t command = 0;
    std::uint8_t result = 0;
    std::uint8_t target_system = 0;  ///< the requester
    std::uint8_t target_component = 0;
  };

  template <hal::SerialPort P>
  void flush_gcs(P& port) {
    if (gcs_ == nullptr || gcs_->outbox().empty()) return;
    write_all(port, gcs_->outbox());
    gcs_->clear_outbox();
  }
  template <hal::SerialPort P>
  void send(P& port, const Encoded& e) {
    write_all(port, std::span<const std::uint8_t>(e.bytes.data(), e.length));
  }
  template <hal::SerialPort P>
  void write_all(P& port, std::span<const std::uint8_t> bytes) {
    // A UART with a full FIFO takes bytes a few at a time: retry a bounded number of times, then
    // count what is left rather than stall the control loop.
    constexpr int kMaxSpins = 100'000;
    std::size_t sent = 0;
    for (int spin = 0; sent < bytes.size() && spin < kMaxSpins; ++spin) {
      sent += port.write(bytes.subspan(sent));
    }
    stats_.tx_dropped_bytes += static_cast<std::uint32_t>(bytes.size() - sent);
  }

  void handle(const fc::mavlink::Frame& f);
  void on_state(const fc::mavlink::Frame& f);
  void on_sensor(const fc::mavlink::Frame& f);
  void convert_sensor_step();
  void on_gps(const fc::mavlink::Frame& f);
  void on_rc_channels(const fc::mavlink::Frame& f);
  void on_rc_inputs_raw(const fc::mavlink::Frame& f);
  void on_command(const fc::mavlink::Frame& f);
  void on_heartbeat(const fc::mavlink::Frame& f);
  void reject(HilReject why);

  Encoded encode_actuators(std::uint64_t time_us, const fc::ActuatorCommands& c, bool armed);
  Encoded encode_heartbeat(bool armed, fc::NavState nav);
  Encoded encode_statustext(std::uint8_t severity, std::string_view text);
  Encoded encode_failure_event(const fc::FailureEvent& e);
  Encoded encode_failsafe_event(const fc::FailsafeEvent& e);
  Encoded encode_state_loss(fc::LossChange change, std::uint64_t board_us);
  Encoded encode_named_value(std::uint64_t time_us, std::string_view name, float value);
  Encoded encode_named_value(const fc::mavlink::NamedValueFloat& m);
  Encoded encode_ack(const Ack& a);

  fc::mavlink::Parser parser_;
  fc::mavlink::FrameEncoder encoder_;
  LocalProjection projection_;
  fc::VehicleState state_{};
  LocalProjection::Fix fix_{};
  GcsServer* gcs_ = nullptr;
  hal::RcFrame rc_{};
  fc::mavlink::HilSensor sensor_{};
  fc::mavlink::HilGps gps_{};
  HilLinkStats stats_{};
  HilReject last_reject_ = HilReject::None;
  std::uint64_t last_state_us_ = 0;
  std::uint64_t last_sensor_us_ = 0;
  std::uint64_t next_heartbeat_us_ = 0;
  std::array<Ack, kAckQueue> acks_{};
  std::size_t ack_count_ = 0;
  std::array<float, 4> last_status_{};
  HilInput input_ = HilInput::Undecided;
  SensorInput sensor_input_{};
  FwLandDetector land_detector_;
  // Sensor mode: the step received and not yet converted (its HIL_SENSOR is sensor_).
  fc::mavlink::HilGps step_gps_{};  ///< the usable fix received before it, when step_gps_new_
  std::uint64_t step_imu_dt_us_ = 0;
  bool step_gps_new_ = false;
  bool step_converted_ = true;
  std::uint64_t step_time_us_ = 0;
  bool gps_new_ = false;  ///< a usable HIL_GPS since the last step
  bool pending_step_ = false;
  bool heartbeat_sent_ = false;
  bool status_sent_ = false;
  bool shutdown_ = false;
};

}  // namespace fw
