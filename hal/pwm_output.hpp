// SPDX-License-Identifier: MIT
#pragma once
#include <concepts>
#include <cstddef>
#include <cstdint>

namespace hal {

/// Servo/ESC pulse outputs (FMU AUX1-8 on Pixhawk 4). Pulse widths in microseconds.
template <class T>
concept PwmOutput = requires(T& p, std::size_t channel, std::uint16_t pulse_us) {
  { T::kChannels } -> std::convertible_to<std::size_t>;
  { p.set_pulse_us(channel, pulse_us) } -> std::same_as<void>;  ///< clamped to the output's range
  { p.commit() } -> std::same_as<void>;  ///< latch all channels at the next period together
};

}  // namespace hal
