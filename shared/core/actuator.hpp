// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace fc {

/// The physical actuators of the paper's airframe, in the order used everywhere (logs, masks, PWM).
enum class Actuator : std::uint8_t { AilL = 0, AilR = 1, Ele = 2, Thr = 3, Rud = 4 };

inline constexpr std::size_t kActuatorCount = 5;
inline constexpr std::array<std::string_view, kActuatorCount> kActuatorNames{"AIL_L", "AIL_R",
                                                                             "ELE", "THR", "RUD"};

constexpr std::size_t index_of(Actuator a) {
  return static_cast<std::size_t>(a);
}

/// Bit of an actuator in a failure mask (bit i = actuator i).
constexpr std::uint8_t bit_of(Actuator a) {
  return static_cast<std::uint8_t>(1U << index_of(a));
}

/// Physical actuator commands after the mixer: surfaces normalised to [-1, 1], THR to [0, 1].
/// Sign convention (fixed for the whole project, servo reversal is the mixer's job): a positive
/// surface command makes a positive body moment about FRD axes.
///  AIL_L > 0: left aileron trailing edge down  -> roll right
///  AIL_R > 0: right aileron trailing edge up   -> roll right
///  ELE   > 0: elevator trailing edge up        -> pitch nose up
///  RUD   > 0: rudder trailing edge to the right -> yaw nose right
/// +1 / -1 is the surface's full deflection limit (airframe data, radians).
struct ActuatorCommands {
  std::array<float, kActuatorCount> value{};

  constexpr float& operator[](Actuator a) { return value[index_of(a)]; }
  constexpr float operator[](Actuator a) const { return value[index_of(a)]; }
};

}  // namespace fc
