// SPDX-License-Identifier: MIT
#pragma once
// PLACEHOLDER main loop, to be replaced by the flight application (fw::FlightApp, firmware/app).
// It runs the board at 250 Hz and steps the control core on a level, 15 m/s state: attitude
// controller -> mixer -> PWM mapper -> AUX outputs (disarmed: the mapper gives disarmed pulses);
// it drains the telemetry port, kicks the watchdog and measures each tick's cost.
// The shape (a template over the board, one call from each board's main) is what the app keeps.
#include <array>
#include <cstdint>

#include "firmware/boards/common/board.hpp"
#include "firmware/boards/common/stack_watermark.hpp"
#include "firmware/boards/common/syscalls.hpp"
#include "firmware/boards/common/text_buffer.hpp"
#include "shared/control/attitude_controller.hpp"
#include "shared/control/mixer.hpp"
#include "shared/control/pwm_mapper.hpp"

namespace fw {

struct MainLoopStats {
  std::uint64_t loops = 0;
  std::uint64_t overruns = 0;  ///< ticks that ended after their deadline
  std::uint32_t max_cost = 0;  ///< worst tick, in cycle-counter units (cycles, or QEMU instructions)
  std::uint64_t telemetry_bytes = 0;
};

inline constexpr std::uint32_t kMainLoopPeriodUs = 4000;  // 250 Hz, the attitude/RCAC rate

template <Board B>
MainLoopStats run_main_loop(B& board) {
  MainLoopStats stats;
  auto& clock = board.clock();
  auto& cycles = board.cycles();
  auto& pwm = board.pwm();
  using Pwm = std::remove_cvref_t<decltype(pwm)>;
  static_assert(Pwm::kChannels == fc::kAuxChannels);

  fc::AttitudeController attitude;  // PX4 v1.10 defaults
  fc::Mixer mixer;
  fc::PwmMapper pwm_mapper;
  fc::AttitudeMeasurement level{};
  level.airspeed_ias_mps = 15.0F;
  level.airspeed_valid = true;
  const fc::AttitudeSetpoint setpoint{};

  {
    TextBuffer<96> hello;
    hello << B::kName << ": main loop at 250 Hz\n";
    board.console().write(hello.view());
  }

  std::uint64_t deadline = clock.now_us();
  std::array<std::uint8_t, 64> rx{};
  constexpr float kDt = static_cast<float>(kMainLoopPeriodUs) * 1e-6F;
  while (board.keep_running(stats.loops)) {
    deadline += kMainLoopPeriodUs;
    const std::uint32_t start = cycles.count();

    stats.telemetry_bytes += board.telemetry().read(rx);
    const fc::ActuatorCommands commands = mixer.mix(attitude.update(setpoint, level, kDt));
    const fc::PwmFrame frame = pwm_mapper.map(commands, /*armed=*/false);
    for (std::size_t ch = 0; ch < Pwm::kChannels; ++ch) pwm.set_pulse_us(ch, frame.pulse_us[ch]);
    pwm.commit();

    const std::uint32_t cost = cycles.count() - start;
    if (cost > stats.max_cost) stats.max_cost = cost;
    ++stats.loops;
    if (clock.now_us() > deadline) ++stats.overruns;
    board.kick_watchdog();
    if (stats.loops % 250U == 0U) {
      TextBuffer<160> line;
      line << "t_us=";
      line.dec(clock.now_us()) << " loops=";
      line.dec(stats.loops) << " overruns=";
      line.dec(stats.overruns) << " max_cost=";
      line.dec(stats.max_cost) << " heap_requests=";
      line.dec(heap_requests()) << " stack_used=";
      line.dec(stack_used_bytes()) << "\n";
      board.console().write(line.view());
    }
    board.idle_until_us(deadline);
  }
  return stats;
}

}  // namespace fw
