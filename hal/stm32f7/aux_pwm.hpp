// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>

#include "hal/pwm_output.hpp"
#include "hal/stm32f7/gpio.hpp"

namespace hal::stm32f7 {

/// One timer driving PWM outputs: board data.
struct PwmTimer {
  std::uintptr_t base;
  std::uint32_t clock_hz;          ///< timer kernel clock (2 x APB when the APB divides)
  std::uintptr_t enable_register;  ///< RCC APBxENR
  std::uint32_t enable_mask;
  bool advanced;          ///< TIM1/TIM8: outputs also need BDTR.MOE
  std::uint8_t channels;  ///< how many compare channels the timer has
};

/// One output: which timer (index into the timer table), which channel (1..4), which pin.
struct PwmChannel {
  std::uint8_t timer;
  std::uint8_t channel;
  gpio::AltPin pin;
};

/// FMU AUX1-8 servo outputs: 1 us resolution, 50..400 Hz, pulses clamped to 1000..2000 us.
/// commit() latches every channel at the next period: the timers' update events are held off
/// (CR1.UDIS) while the preloaded compare registers are written.
class AuxPwm {
 public:
  static constexpr std::size_t kChannels = 8;
  static constexpr std::size_t kTimers = 3;
  static constexpr std::uint16_t kMinUs = 1000;
  static constexpr std::uint16_t kMaxUs = 2000;
  static constexpr std::uint32_t kMinRateHz = 50;
  static constexpr std::uint32_t kMaxRateHz = 400;
  static constexpr std::uint32_t kTickHz = 1'000'000;  // 1 us per count

  constexpr AuxPwm(const std::array<PwmTimer, kTimers>& timers,
                   const std::array<PwmChannel, kChannels>& channels)
      : timers_(timers), channels_(channels) {}

  /// False (nothing started) when `rate_hz` is outside 50..400 Hz.
  bool start(std::uint32_t rate_hz, std::uint16_t initial_us);
  void set_pulse_us(std::size_t channel, std::uint16_t pulse_us);
  void commit();
  std::uint32_t rejected() const { return rejected_; }  ///< channel numbers out of range

 private:
  std::array<PwmTimer, kTimers> timers_;
  std::array<PwmChannel, kChannels> channels_;
  std::array<std::uint16_t, kChannels> pending_{};
  std::uint32_t rejected_ = 0;
  bool started_ = false;
};
static_assert(hal::PwmOutput<AuxPwm>);

/// Compile-time check of a board's PWM table: channels exist on their timer, timers tick at 1 us.
constexpr bool pwm_table_valid(const std::array<PwmTimer, AuxPwm::kTimers>& timers,
                               const std::array<PwmChannel, AuxPwm::kChannels>& channels) {
  for (const PwmTimer& t : timers) {
    if (t.clock_hz % AuxPwm::kTickHz != 0U || t.clock_hz / AuxPwm::kTickHz > 65536U) return false;
  }
  for (const PwmChannel& c : channels) {
    if (c.timer >= timers.size() || c.channel < 1U || c.channel > timers[c.timer].channels ||
        !gpio::valid(c.pin)) {
      return false;
    }
  }
  // 1e6 / 50 Hz - 1 = 19999 must fit the 16-bit auto-reload register.
  return AuxPwm::kTickHz / AuxPwm::kMinRateHz - 1U <= 0xFFFFU;
}

}  // namespace hal::stm32f7
