// SPDX-License-Identifier: MIT
#pragma once
// What the board sends on the HIL link, in the order the simulator and a ground station read it.
// After a tick, on the state's time: STATUSTEXT for a failure or failsafe transition, the status
// values that changed, acks, heartbeat (the arming state: a lockdown or termination is armed,
// its outputs at their disarmed values), then the ground station's streams and last
// HIL_ACTUATOR_CONTROLS, which releases the simulator. Without a simulator: heartbeats and the
// ground station's streams on the board clock.
#include <algorithm>
#include <cstdint>
#include <string_view>

#include "firmware/app/flight_app.hpp"
#include "firmware/hil/gcs_server.hpp"
#include "firmware/hil/hil_link.hpp"
#include "firmware/text/text_buffer.hpp"
#include "hal/serial_port.hpp"
#include "shared/mavlink/statustext.hpp"

namespace fw {

template <hal::SerialPort P>
class HilTelemetry {
 public:
  HilTelemetry(HilLink& link, P& port) : link_(link), port_(port) {}

  /// After the tick at `t_us`: transitions, changed status values, acks, heartbeat. `armed`: the
  /// board's arming state (HIL: armed while states flow, unless disarmed by command).
  void send_tick_status(const FlightApp& app, std::uint64_t t_us, bool armed) {
    const FlightStatus& st = app.status();
    if (st.failure_event.has_value()) link_.send_failure_event(port_, *st.failure_event);
    if (st.failsafe_event.has_value()) link_.send_failsafe_event(port_, *st.failsafe_event);
    const fc::PositionControlStatus pos = app.position_status();  // built on request: once
    link_.send_status_if_changed(port_, t_us, static_cast<std::uint32_t>(pos.mission_index),
                                 pos.mission_finished, st.failure_state, st.failure_mask);
    link_.send_pending_acks(port_);
    link_.send_heartbeat_if_due(port_, t_us, HilLink::reports_armed(armed, st.nav_state),
                                st.nav_state);
  }
  /// Then the ground station's streams and HIL_ACTUATOR_CONTROLS of `cmd` (`outputs_armed`: the
  /// outputs follow the commands, not their disarmed values).
  void send_tick_outputs(const FlightApp& app, const fc::ActuatorCommands& cmd,
                         bool outputs_armed) {
    const fc::VehicleState& state = link_.state();
    const FlightStatus& st = app.status();
    GcsVehicle v;
    v.time_us = state.time_us;
    v.state = &state;
    v.fix = link_.fix();
    v.home_alt_mm = link_.projection().origin().alt_mm;
    v.throttle = cmd.value[static_cast<std::size_t>(fc::Actuator::Thr)];
    v.armed = outputs_armed;
    v.flight_started = true;
    v.mode = app.mode();
    v.nav = st.nav_state;
    v.failsafe_causes = st.failsafe_causes;
    v.comm_errors = static_cast<std::uint16_t>(
        std::min<std::uint32_t>(link_.parser_stats().crc_errors, 0xFFFF));
    link_.send_gcs(port_, v);
    link_.send_actuators(port_, state.time_us, cmd, outputs_armed);
  }

  void send_pending_acks() { link_.send_pending_acks(port_); }

  /// No simulator (or it went away), at `board_us`: heartbeats and the ground station's streams
  /// on the board clock. `flight_started`: a state has been flown.
  void send_without_state(const FlightApp& app, std::uint64_t board_us, bool flight_started) {
    link_.send_heartbeat_if_due(port_, board_us, false, app.status().nav_state);
    GcsVehicle v;
    v.time_us = board_us;
    v.flight_started = flight_started;
    v.mode = app.mode();
    v.nav = app.status().nav_state;
    link_.send_gcs(port_, v);
  }

  /// The HIL state's loss or return on the board clock (STATUSTEXT).
  void send_state_loss(fc::LossChange change, std::uint64_t board_us) {
    link_.send_state_loss(port_, change, board_us);
  }

  /// At the first state, what became of the uploaded mission `c` (STATUSTEXT).
  void send_mission_start(const GcsMissionCheck& c) {
    if (c.ok()) {
      statustext(fc::mavlink::MavSeverity::Info, "mission: flying the uploaded mission");
      return;
    }
    TextBuffer<fc::mavlink::Statustext::kTextLength> why;
    why << "mission refused: item ";
    why.dec(c.index) << ": " << short_reason(c);
    statustext(fc::mavlink::MavSeverity::Critical, why.view());
    statustext(fc::mavlink::MavSeverity::Critical, "mission: not started, disarmed");
  }

 private:
  void statustext(fc::mavlink::MavSeverity severity, std::string_view text) {
    link_.send_statustext(port_, static_cast<std::uint8_t>(severity), text);
  }

  HilLink& link_;
  P& port_;
};

}  // namespace fw
