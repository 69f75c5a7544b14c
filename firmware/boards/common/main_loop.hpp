// SPDX-License-Identifier: MIT
#pragma once
// The main loop of every board: the flight application (fw::FlightApp) fed by the MAVLink HIL
// link (fw::HilLink) on the board's telemetry port. v1 has no onboard estimator: the state is the
// simulator's HIL_STATE_QUATERNION. Each period (250 Hz, fc::kBaseTickUs):
//   1. wait for the next state until the period ends (lock-step: the simulator sends
//      HIL_SENSOR, [HIL_GPS], RC_CHANNELS, then HIL_STATE_QUATERNION, and waits for our reply);
//   2. with a new state: tick the app at the state's time stamp (never the board clock, so the
//      flight does not depend on how long the simulator took), send STATUSTEXT for a failure
//      transition, the status values that changed, acks, heartbeat, and last
//      HIL_ACTUATOR_CONTROLS (it releases the simulator); AUX PWM armed;
//      without one for FW_FS_STATE_T (board clock): the HIL state is lost, AUX PWM disarmed (the
//      safe values), the entry and the exit logged on the console and as STATUSTEXT; a GCS
//      HEARTBEAT is passed to the app (data-link failsafe), the app's failsafe events are sent
//      as STATUSTEXT and printed, and its safe nav states disarm the outputs too;
//   3. kick the watchdog, print a status line every 250 periods.
// Perf counters: the app counts its tasks with the board's cost counter (cycles() as
// fw::CostReader), the loop counts the parser per byte over each period's polls. Every
// kPerfReportPeriodUs the table goes to the console (board clock) and, as NAMED_VALUE_FLOATs, to
// the simulator (on the states' time, as the heartbeat: a lock-stepped flight sends the same
// frames at the same times); the table is printed once more at the end.
// Ground station (fw::GcsServer on the same link): parameters and the mission may be changed
// until the first state; the flight then starts from them (the application is re-made from the
// parameters if they changed, and flies the uploaded mission about home, the first state's fix,
// instead of kHilMission). An uploaded mission the start refuses (checked again about the real
// home) is not replaced by kHilMission: as PX4 without a valid mission, AUTO_MISSION is not
// started, the board stays disarmed (outputs disarmed, heartbeat STANDBY) and says why
// (STATUSTEXT, console); Mission can then be neither armed nor selected. Modes and arming act at
// the next tick. Telemetry goes out on the states' time once a ground station has spoken (before
// the first state: the board clock). Disarmed by command, the outputs are disarmed as with no
// state; the heartbeat shows the arming state (a lockdown or termination is armed, its outputs
// at their disarmed values).
// The loop ends when board.keep_running() says so (QEMU `loops=N`) or when the simulator sends
// MAV_CMD_PREFLIGHT_REBOOT_SHUTDOWN(2) at the end of its flight.
#include <array>
#include <cstdint>
#include <optional>

#include "firmware/app/flight_app.hpp"
#include "firmware/app/param_table.hpp"
#include "firmware/boards/common/board.hpp"
#include "firmware/boards/common/periodic_due.hpp"
#include "firmware/boards/common/stack_watermark.hpp"
#include "firmware/boards/common/syscalls.hpp"
#include "firmware/boards/common/text_buffer.hpp"
#include "firmware/hil/hil_link.hpp"
#include "firmware/hil/hil_mission.hpp"
#include "firmware/hil/hil_params.hpp"
#include "firmware/perf/board_perf.hpp"
#include "firmware/perf/cost_reader.hpp"
#include "shared/control/pwm_mapper.hpp"
#include "shared/core/schedule.hpp"
#include "shared/mavlink/statustext.hpp"

namespace fw {

struct MainLoopStats {
  std::uint64_t loops = 0;      ///< periods run (with or without a state)
  std::uint64_t hil_steps = 0;  ///< periods that ticked the app on a new state
  std::uint64_t overruns = 0;   ///< periods whose work ended after their deadline
  std::uint32_t max_cost =
      0;  ///< worst period's work, in cycle-counter units (cycles, or QEMU instructions)
  std::uint64_t telemetry_bytes = 0;  ///< bytes the parser saw
  bool shutdown = false;              ///< ended by the simulator's shutdown command
  bool config_error = false;          ///< the parameters did not make a configuration: nothing ran
};

inline constexpr std::uint32_t kMainLoopPeriodUs =
    fc::kBaseTickUs;  // 250 Hz, the attitude/RCAC rate
/// Without received bytes for this long the loop stops waiting for states within a period. (The
/// outputs' failsafe is FW_FS_STATE_T, fc::FailsafeConfig::state_loss_timeout_us.)
inline constexpr std::uint64_t kLinkLostUs = 500'000;

namespace detail {
/// The flight stack lives in static storage (too big for the 16 KiB stack); re-made on each call.
struct FlightStorage {
  std::optional<fc::ParamStore> params;
  std::optional<FlightApp> app;
  HilLink link;
  GcsMissionStore missions;  ///< the ground station's uploads (two slots, the local items)
  std::optional<GcsServer> gcs;
};

inline FlightStorage& flight_storage() {
  static FlightStorage s;
  return s;
}

template <Board B>
void print_status(B& board, const MainLoopStats& stats, const HilLink& link, std::uint64_t now_us) {
  TextBuffer<256> line;
  line << "t_us=";
  line.dec(now_us) << " loops=";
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
  board.console().write(line.view());
}

/// Console line of a failsafe entry or exit (the same facts as its STATUSTEXT).
template <Board B>
void print_failsafe(B& board, const fc::FailsafeEvent& e) {
  TextBuffer<128> line;
  line << "failsafe: t_us=";
  line.dec(e.time_us) << " " << fc::to_string(e.from) << "->" << fc::to_string(e.to) << " lost=";
  line.dec(e.causes_after) << "\n";
  board.console().write(line.view());
}
/// `pwm`: the pulses the outputs get from now on (printed on a loss: the safe values).
template <Board B>
void print_state_loss(B& board, fc::LossChange change, std::uint64_t board_us,
                      const fc::PwmFrame& pwm) {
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
  board.console().write(line.view());
}
}  // namespace detail

template <Board B>
MainLoopStats run_main_loop(B& board) {
  MainLoopStats stats;
  auto& clock = board.clock();
  auto& cycles = board.cycles();
  auto& pwm = board.pwm();
  auto& port = board.telemetry();
  using Pwm = std::remove_cvref_t<decltype(pwm)>;
  static_assert(Pwm::kChannels == fc::kAuxChannels);

  // PX4 v1.10 defaults, then the simulator airframe's changes (the same as SITL's).
  detail::FlightStorage& fs = detail::flight_storage();
  fs.params.emplace(kParamTable);
  const fc::ParamBatchResult set = fs.params->set_all(kHilParamOverrides);
  const AppConfigResult cfg = load_app_config(*fs.params);
  if (set.error != fc::ParamError::None || !cfg.ok()) {
    TextBuffer<160> err;
    err << B::kName << ": bad configuration: ";
    if (set.error != fc::ParamError::None) {
      err << "override " << kHilParamOverrides[set.index].name << " rejected\n";
    } else {
      err << cfg.param << " " << cfg.reason << "\n";
    }
    board.console().write(err.view());
    stats.config_error = true;
    return stats;
  }
  fs.app.emplace(cfg.config);
  FlightApp& app = *fs.app;
  const std::uint32_t params_built = fs.params->generation();
  app.set_cost_reader(bind_cost_reader(cycles));
  BoardPerf<FlightApp> perf{app};
  ParseTimer parse_timer;
  PeriodicDue console_perf_due(kPerfReportPeriodUs);  // board clock
  PeriodicDue link_perf_due(kPerfReportPeriodUs);     // the states' time
  (void)app.load_mission(kHilMission);                // constexpr mission, checked by tests/hil
  fs.link = HilLink{};
  HilLink& link = fs.link;
  fs.gcs.emplace(fs.missions);
  GcsServer& gcs = *fs.gcs;
  gcs.attach_params(&*fs.params);
  gcs.set_config_check([](const fc::ParamStore& p) { return load_app_config(p).reason; });
  link.attach_gcs(&gcs);
  const std::uint32_t missions_at_boot = fs.missions.generation();
  bool armed = true;  // HIL: armed when states flow, unless a ground station disarms
  fc::PwmMapper pwm_mapper(cfg.config.pwm);

  {
    TextBuffer<96> hello;
    hello << B::kName << ": flight application, MAVLink HIL on telemetry, 250 Hz\n";
    board.console().write(hello.view());
  }

  std::uint64_t deadline = clock.now_us();
  fc::LossMonitor hil_state(cfg.config.failsafe.state_loss_timeout_us);  // board clock
  std::uint32_t gcs_heartbeats = 0;
  std::uint64_t last_rx_board_us = 0;
  std::uint32_t rx_bytes = 0;
  bool have_state = false;
  while (board.keep_running(stats.loops)) {
    deadline += kMainLoopPeriodUs;
    // Waiting: while states flow, poll until the next one or the period's end; otherwise sleep
    // to the period's end first (QEMU back-pressures the UART, so nothing is lost meanwhile).
    const bool linked = rx_bytes != 0U && clock.now_us() - last_rx_board_us < kLinkLostUs;
    if (!linked) board.idle_until_us(deadline);
    bool fresh = parse_timer.poll(link, port, cycles);
    while (linked && !fresh && !link.shutdown_requested() && clock.now_us() < deadline) {
      if (link.ack_pending()) link.send_pending_acks(port);  // a command stops the poll
      fresh = parse_timer.poll(link, port, cycles);
    }
    parse_timer.end_period(perf.parse_per_byte);
    if (link.parser_stats().bytes != rx_bytes) {
      rx_bytes = link.parser_stats().bytes;
      last_rx_board_us = clock.now_us();
    }

    const std::uint32_t start = cycles.count();
    const std::uint64_t board_now = clock.now_us();
    if (fresh && !have_state) {
      // The flight starts: from what the ground station set (parameters, mission) until now.
      if (fs.params->generation() != params_built) {
        const AppConfigResult now_cfg = load_app_config(*fs.params);  // checked at each set
        fs.app.emplace(now_cfg.config);
        app.set_cost_reader(bind_cost_reader(cycles));
        pwm_mapper = fc::PwmMapper(now_cfg.config.pwm);
        (void)app.load_mission(kHilMission);
      }
      if (fs.missions.generation() != missions_at_boot) {
        const std::span<const GcsMissionItem> up = fs.missions.active();
        GcsMissionCheck c = check_uploaded(up, link.projection(), app.config().position.mission,
                                           fs.missions.local());
        if (c.ok()) {
          const fc::MissionCheck loaded = app.load_mission(fs.missions.local().first(up.size()));
          if (!loaded.ok())
            c = {fc::mavlink::MavMissionResult::Invalid, loaded.index, loaded.error};
        }
        if (c.ok()) {
          link.send_statustext(port, static_cast<std::uint8_t>(fc::mavlink::MavSeverity::Info),
                               "mission: flying the uploaded mission");
        } else {
          gcs.refuse_mission_start();
          armed = false;
          TextBuffer<fc::mavlink::Statustext::kTextLength> why;
          why << "mission refused: item ";
          why.dec(c.index) << ": " << short_reason(c);
          link.send_statustext(port, static_cast<std::uint8_t>(fc::mavlink::MavSeverity::Critical),
                               why.view());
          link.send_statustext(port, static_cast<std::uint8_t>(fc::mavlink::MavSeverity::Critical),
                               "mission: not started, disarmed");
          TextBuffer<128> line;
          line << "mission: the uploaded mission is refused at the start (item ";
          line.dec(c.index) << ": " << short_reason(c) << "): not started, disarmed\n";
          board.console().write(line.view());
        }
      }
    }
    if (const std::optional<fc::FlightMode> m = gcs.take_mode_request()) app.set_mode(*m);
    if (const std::optional<bool> a = gcs.take_arm_request()) armed = *a;
    if (fresh) {
      const fc::VehicleState& state = link.state();
      const std::uint64_t t = state.time_us;
      if (link.stats().gcs_heartbeats != gcs_heartbeats) {
        gcs_heartbeats = link.stats().gcs_heartbeats;
        app.on_gcs_heartbeat(t);  // on the states' clock, the one the app's failsafe reads
      }
      const fc::ActuatorCommands cmd = app.tick(t, state, link.rc());
      const FlightStatus& st = app.status();
      if (st.failure_event.has_value()) {
        link.send_failure_event(port, *st.failure_event);
      }
      if (st.failsafe_event.has_value()) {
        link.send_failsafe_event(port, *st.failsafe_event);
        detail::print_failsafe(board, *st.failsafe_event);
      }
      const bool safe = fc::safe_outputs(st.nav_state) || !armed;
      const fc::PositionControlStatus pos = app.position_status();  // built on request: once
      link.send_status_if_changed(port, t, static_cast<std::uint32_t>(pos.mission_index),
                                  pos.mission_finished, st.failure_state, st.failure_mask);
      link.send_pending_acks(port);
      link.send_heartbeat_if_due(port, t, HilLink::reports_armed(armed, st.nav_state),
                                 st.nav_state);
      if (link_perf_due.due(t)) link.send_perf(port, perf, t);
      GcsVehicle v;
      v.time_us = t;
      v.state = &state;
      v.fix = link.fix();
      v.home_alt_mm = link.projection().origin().alt_mm;
      v.throttle = cmd.value[static_cast<std::size_t>(fc::Actuator::Thr)];
      v.armed = !safe;
      v.flight_started = true;
      v.mode = app.mode();
      v.nav = st.nav_state;
      v.failsafe_causes = st.failsafe_causes;
      v.comm_errors = static_cast<std::uint16_t>(
          std::min<std::uint32_t>(link.parser_stats().crc_errors, 0xFFFF));
      link.send_gcs(port, v);
      link.send_actuators(port, t, cmd, !safe);
      const fc::PwmFrame frame = safe ? pwm_mapper.disarmed() : pwm_mapper.map(cmd, /*armed=*/true);
      for (std::size_t ch = 0; ch < Pwm::kChannels; ++ch) pwm.set_pulse_us(ch, frame.pulse_us[ch]);
      pwm.commit();
      have_state = true;
      hil_state.arrived(board_now);
      ++stats.hil_steps;
      // Lock-step: the next period starts when this step's reply is out.
      deadline = clock.now_us();
    }
    if (const fc::LossChange c = hil_state.update(board_now); c != fc::LossChange::None) {
      link.send_state_loss(port, c, board_now);
      detail::print_state_loss(board, c, board_now, pwm_mapper.disarmed());
    }
    if (!fresh) {
      link.send_pending_acks(port);
      if (!have_state || hil_state.lost()) {
        // No simulator (or it went away): disarmed outputs, heartbeats on the board clock.
        const fc::PwmFrame frame = pwm_mapper.disarmed();
        for (std::size_t ch = 0; ch < Pwm::kChannels; ++ch)
          pwm.set_pulse_us(ch, frame.pulse_us[ch]);
        pwm.commit();
        link.send_heartbeat_if_due(port, board_now, false, app.status().nav_state);
        GcsVehicle v;
        v.time_us = board_now;
        v.flight_started = have_state;
        v.mode = app.mode();
        v.nav = app.status().nav_state;
        link.send_gcs(port, v);
      }
    }

    const std::uint32_t cost = cycles.count() - start;
    if (cost > stats.max_cost) stats.max_cost = cost;
    ++stats.loops;
    if (clock.now_us() - board_now > kMainLoopPeriodUs) ++stats.overruns;  // the work took a period
    board.kick_watchdog();
    if (stats.loops % 250U == 0U) detail::print_status(board, stats, link, clock.now_us());
    if (const std::uint64_t now = clock.now_us(); console_perf_due.due(now)) {
      print_perf(board.console(), perf, B::kCostUnit, now);
    }
    if (link.shutdown_requested()) {
      link.send_pending_acks(port);
      stats.shutdown = true;
      break;
    }
  }
  stats.telemetry_bytes = link.parser_stats().bytes;
  detail::print_status(board, stats, link, clock.now_us());
  print_perf(board.console(), perf, B::kCostUnit, clock.now_us());
  app.set_cost_reader(nullptr);  // the board's counter need not outlive the loop
  {
    TextBuffer<200> end;
    end << B::kName << ": hil states=";
    end.dec(link.stats().states) << " sensors=";
    end.dec(link.stats().sensors) << " gps=";
    end.dec(link.stats().gps) << " rc=";
    end.dec(link.stats().rc_frames) << " actuators_sent=";
    end.dec(link.stats().actuators_sent) << " tx_dropped=";
    end.dec(link.stats().tx_dropped_bytes) << (stats.shutdown ? " shutdown by simulator\n" : "\n");
    board.console().write(end.view());
  }
  return stats;
}

}  // namespace fw
