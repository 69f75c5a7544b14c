// SPDX-License-Identifier: MIT
#pragma once
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

#include "hal/pwm_output.hpp"

namespace hal::mps2 {

/// The QEMU board has no PWM timers: this model of hal::PwmOutput keeps the latched pulse widths
/// (the HIL link reports actuator outputs over MAVLink instead). Same range rule as the Pixhawk 4.
class RecordingPwm {
 public:
  static constexpr std::size_t kChannels = 8;
  static constexpr std::uint16_t kMinUs = 1000;
  static constexpr std::uint16_t kMaxUs = 2000;

  void set_pulse_us(std::size_t channel, std::uint16_t pulse_us) {
    if (channel >= kChannels) {
      ++rejected_;
      return;
    }
    pending_[channel] = std::clamp(pulse_us, kMinUs, kMaxUs);
  }
  void commit() {
    latched_ = pending_;
    ++commits_;
  }
  std::uint16_t latched(std::size_t channel) const {
    return channel < kChannels ? latched_[channel] : 0;
  }
  std::uint32_t commits() const { return commits_; }
  std::uint32_t rejected() const { return rejected_; }

 private:
  std::array<std::uint16_t, kChannels> pending_{};
  std::array<std::uint16_t, kChannels> latched_{};
  std::uint32_t commits_ = 0;
  std::uint32_t rejected_ = 0;
};
static_assert(hal::PwmOutput<RecordingPwm>);

}  // namespace hal::mps2
