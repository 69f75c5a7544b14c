// SPDX-License-Identifier: MIT
#pragma once
// The board's AUX PWM outputs driven through the PWM stage (fc::PwmMapper: trims, reversals, the
// AUX assignment, disarmed pulses): every channel is set, then committed together.
#include <cstddef>

#include "hal/pwm_output.hpp"
#include "shared/control/pwm_mapper.hpp"
#include "shared/core/actuator.hpp"

namespace fw {

template <hal::PwmOutput P>
class PwmStage {
 public:
  static_assert(P::kChannels == fc::kAuxChannels);

  PwmStage(P& pwm, const fc::PwmConfig& config) : pwm_(pwm), mapper_(config) {}

  /// A new configuration (the application was re-made from changed parameters).
  void reconfigure(const fc::PwmConfig& config) { mapper_ = fc::PwmMapper(config); }

  /// The pulses of `commands` (after the failure injector), or the disarmed ones while `armed` is
  /// false (outputs safe, or disarmed by command).
  void write(const fc::ActuatorCommands& commands, bool armed) {
    commit(mapper_.map(commands, armed));
  }
  /// No state (boot, or the simulator went away): the disarmed pulses.
  void write_disarmed() { commit(mapper_.disarmed()); }
  fc::PwmFrame disarmed() const { return mapper_.disarmed(); }

 private:
  void commit(const fc::PwmFrame& frame) {
    for (std::size_t ch = 0; ch < P::kChannels; ++ch) pwm_.set_pulse_us(ch, frame.pulse_us[ch]);
    pwm_.commit();
  }

  P& pwm_;
  fc::PwmMapper mapper_;
};

}  // namespace fw
