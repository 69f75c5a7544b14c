// SPDX-License-Identifier: MIT
#pragma once
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

#include "hal/pwm_output.hpp"
#include "shared/core/actuator.hpp"

namespace hal::host {

/// The SITL "servo rail": takes PWM pulses (as the boards' AUX outputs do) or actuator commands
/// directly (the in-process path), and hands the physics the latched commands.
/// Channel i carries actuator i (AIL_L, AIL_R, ELE, THR, RUD); 1000..2000 us is -1..1 for a
/// surface and 0..1 for THR, as PX4's PWM_MIN/PWM_MAX.
class ActuatorSink {
 public:
  static constexpr std::size_t kChannels = 8;
  static constexpr std::uint16_t kMinUs = 1000;
  static constexpr std::uint16_t kMaxUs = 2000;

  void set_pulse_us(std::size_t channel, std::uint16_t pulse_us) {
    if (channel >= kChannels) {
      ++rejected_;
      return;
    }
    staged_[channel] = std::clamp(pulse_us, kMinUs, kMaxUs);
  }
  void commit() {
    for (std::size_t i = 0; i < fc::kActuatorCount; ++i) {
      const float x = static_cast<float>(staged_[i] - kMinUs) / static_cast<float>(kMaxUs - kMinUs);
      latched_.value[i] = i == fc::index_of(fc::Actuator::Thr) ? x : 2.0F * x - 1.0F;
    }
  }
  /// In-process path: the flight application's commands, unquantised.
  void write(const fc::ActuatorCommands& c) { latched_ = c; }

  const fc::ActuatorCommands& latched() const { return latched_; }
  std::uint32_t rejected() const { return rejected_; }  ///< writes to a channel that does not exist

 private:
  std::array<std::uint16_t, kChannels> staged_{1500, 1500, 1500, 1000, 1500, 1500, 1500, 1500};
  fc::ActuatorCommands latched_{};
  std::uint32_t rejected_ = 0;
};
static_assert(hal::PwmOutput<ActuatorSink>);

}  // namespace hal::host
