// SPDX-License-Identifier: MIT
#pragma once
// The main loop of every board: the flight application (fw::FlightApp) fed by the MAVLink HIL
// link (fw::HilLink) on the board's telemetry port. The simulator's stream sets the input mode
// (fw::HilInput): PX4's HIL set (HIL_SENSOR, HIL_GPS), which the app's onboard estimator turns
// into the state it flies (its sensor tick), or the state itself (HIL_STATE_QUATERNION, the
// state tick). A "state" below is either mode's step. Each period (250 Hz, fc::kBaseTickUs):
//   1. wait for the next state until the period ends (fw::HilSession: lock-step);
//   2. with a new state: tick the app at the step's time stamp (never the board clock, so the
//      flight does not depend on how long the simulator took), send the telemetry (the state
//      it reports: sensor mode the estimate; armed in sensor mode once the estimator's preflight
//      check has passed)
//      (fw::HilTelemetry, the perf values of fw::PerfReporter when due), AUX PWM armed
//      (fw::PwmStage); the app's safe nav states, or a disarm command, disarm the outputs;
//      without one for FW_FS_STATE_T (board clock): the HIL state is lost, AUX PWM disarmed (the
//      safe values), the entry and the exit logged on the console (fw::BoardConsole) and as
//      STATUSTEXT;
//   3. kick the watchdog, print a status line every 250 periods and the perf table when due.
// At boot, and again when the flight starts from parameters the ground station changed, the
// console says what FlightApp's constructor refused of the configuration (config_check()).
// Ground station (fw::GcsServer on the same link): parameters and the mission may be changed
// until the first state; the flight then starts from them (fw::FlightStack). An uploaded mission
// the start refuses is not replaced by kHilMission: as PX4 without a valid mission, AUTO_MISSION
// is not started, the board stays disarmed (outputs disarmed, heartbeat STANDBY) and says why
// (STATUSTEXT, console); Mission can then be neither armed nor selected. Modes and arming act at
// the next tick. Telemetry goes out on the states' time once a ground station has spoken (before
// the first state: the board clock). Disarmed by command, the outputs are disarmed as with no
// state.
// The loop ends when board.keep_running() says so (QEMU `loops=N`) or when the simulator sends
// MAV_CMD_PREFLIGHT_REBOOT_SHUTDOWN(2) at the end of its flight.
#include <cstdint>
#include <optional>

#include "firmware/app/flight_app.hpp"
#include "firmware/boards/common/board.hpp"
#include "firmware/boards/common/board_console.hpp"
#include "firmware/boards/common/flight_stack.hpp"
#include "firmware/boards/common/hil_session.hpp"
#include "firmware/boards/common/hil_telemetry.hpp"
#include "firmware/boards/common/main_loop_stats.hpp"
#include "firmware/boards/common/perf_reporter.hpp"
#include "firmware/boards/common/pwm_stage.hpp"
#include "shared/core/schedule.hpp"

namespace fw {

inline constexpr std::uint32_t kMainLoopPeriodUs =
    fc::kBaseTickUs;  // 250 Hz, the attitude/RCAC rate

template <Board B>
MainLoopStats run_main_loop(B& board) {
  MainLoopStats stats;
  auto& clock = board.clock();
  auto& cycles = board.cycles();
  BoardConsole<B> console(board);
  FlightStack& stack = FlightStack::instance();
  const BootConfig boot = stack.boot(cycles);
  if (!boot.ok()) {
    console.bad_configuration(boot);
    stats.config_error = true;
    return stats;
  }
  FlightApp& app = stack.app();  // re-made in place if the ground station changes parameters
  HilLink& link = stack.link();
  PerfReporter<B> perf(board, app);
  PwmStage pwm(board.pwm(), boot.app.config.pwm);
  HilTelemetry telemetry(link, board.telemetry());
  HilSession session(boot.app.config.failsafe.state_loss_timeout_us);
  bool armed = true;  // HIL: armed when states flow, unless a ground station disarms
  console.hello();
  console.config_check(app.config_check());

  std::uint64_t deadline = clock.now_us();
  while (board.keep_running(stats.loops)) {
    deadline += kMainLoopPeriodUs;
    const bool fresh =
        session.wait(board, link, deadline, [&](HilLink& l) { return perf.poll(l); });
    perf.end_period();
    session.note_bytes(link, clock.now_us());

    const std::uint32_t start = cycles.count();
    const std::uint64_t board_now = clock.now_us();
    if (fresh && !session.have_state()) {
      // The flight starts: from what the ground station set (parameters, mission) until now.
      if (stack.remake_if_params_changed(cycles)) {
        pwm.reconfigure(app.config().pwm);
        console.config_check(app.config_check());
      }
      if (stack.mission_uploaded()) {
        const GcsMissionCheck c = stack.load_uploaded_mission();
        telemetry.send_mission_start(c);
        if (!c.ok()) {
          stack.gcs().refuse_mission_start();
          armed = false;
          console.mission_refused(c);
        }
      }
    }
    if (const std::optional<fc::FlightMode> m = stack.gcs().take_mode_request()) app.set_mode(*m);
    if (const std::optional<bool> a = stack.gcs().take_arm_request()) armed = *a;
    if (fresh) {
      const std::uint64_t t = link.step_time_us();
      session.pass_gcs_heartbeat(link, app, t);
      fc::ActuatorCommands cmd;
      if (link.input() == HilInput::Sensors) {
        // Converted here, not in the poll: the parser's time is the bytes', this the tick's.
        // Attacked in place by the sensor injector: the reply's airspeed is the one flown.
        SensorInput& in = link.take_sensor_input();
        cmd = app.tick(t, in, link.rc());
        link.set_estimate(t, estimated_state(app.estimator().output(), in));
      } else {
        cmd = app.tick(t, link.state(), link.rc());
      }
      const FlightStatus& st = app.status();
      // Sensor mode: armed once the estimator's preflight check has passed on the ground (PX4
      // refuses to arm before it); until then the outputs are disarmed, the heartbeat STANDBY.
      const bool app_armed = armed && (link.input() != HilInput::Sensors || st.estimator_armed);
      const bool outputs_armed = app_armed && !fc::safe_outputs(st.nav_state);
      telemetry.send_tick_status(app, t, app_armed);
      if (st.failsafe_event.has_value()) console.failsafe(*st.failsafe_event);
      perf.send_if_due(link, t);
      telemetry.send_tick_outputs(app, cmd, outputs_armed);
      pwm.write(cmd, outputs_armed);
      session.state_flown(board_now);
      ++stats.hil_steps;
      deadline = clock.now_us();  // lock-step: the next period starts when this reply is out
    }
    if (const fc::LossChange c = session.update(board_now); c != fc::LossChange::None) {
      telemetry.send_state_loss(c, board_now);
      console.state_loss(c, board_now, pwm.disarmed());
    }
    if (!fresh) {
      telemetry.send_pending_acks();
      if (!session.flying()) {
        pwm.write_disarmed();
        telemetry.send_without_state(app, board_now, session.have_state());
      }
    }

    const std::uint32_t cost = cycles.count() - start;
    if (cost > stats.max_cost) stats.max_cost = cost;
    ++stats.loops;
    if (clock.now_us() - board_now > kMainLoopPeriodUs) ++stats.overruns;  // the work took a period
    board.kick_watchdog();
    console.status_if_due(stats, link);
    perf.print_if_due();
    if (link.shutdown_requested()) {
      telemetry.send_pending_acks();
      stats.shutdown = true;
      break;
    }
  }
  stats.telemetry_bytes = link.parser_stats().bytes;
  console.status(stats, link);
  perf.print(clock.now_us());
  app.set_cost_reader(nullptr);  // the board's counter need not outlive the loop
  console.end(stats, link);
  return stats;
}

}  // namespace fw
