// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "shared/core/actuator.hpp"

namespace fc {

/// The failable sensors of the joint chain, in the order used in masks, logs and parameters.
enum class Sensor : std::uint8_t { Gps = 0, Airspeed = 1, Baro = 2, Mag = 3, Gyro = 4, Accel = 5 };

inline constexpr std::size_t kSensorCount = 6;
inline constexpr std::array<std::string_view, kSensorCount> kSensorNames{"GPS", "ARSP", "BARO",
                                                                         "MAG", "GYRO", "ACC"};

/// Components of the joint chain: the 5 actuators (bits 0..4, as in the actuator-only chain's
/// masks), then the 6 sensors (bits 5..10).
inline constexpr std::size_t kComponentCount = kActuatorCount + kSensorCount;
using ComponentMask = std::uint16_t;

constexpr std::size_t index_of(Sensor s) {
  return static_cast<std::size_t>(s);
}
/// Bit of a sensor in a joint mask.
constexpr ComponentMask bit_of_sensor(Sensor s) {
  return static_cast<ComponentMask>(1U << (kActuatorCount + index_of(s)));
}
inline constexpr ComponentMask kActuatorComponents = (1U << kActuatorCount) - 1U;
inline constexpr ComponentMask kSensorComponents =
    static_cast<ComponentMask>(((1U << kSensorCount) - 1U) << kActuatorCount);
inline constexpr ComponentMask kAllComponents = kActuatorComponents | kSensorComponents;
/// The sensors the attitude solution rests on: at most one of them may fail at a time.
inline constexpr ComponentMask kAttitudeSensors =
    bit_of_sensor(Sensor::Mag) | bit_of_sensor(Sensor::Gyro) | bit_of_sensor(Sensor::Accel);

/// The sensors of a joint mask, bit i = Sensor i.
constexpr std::uint8_t sensors_of(ComponentMask m) {
  return static_cast<std::uint8_t>((m & kSensorComponents) >> kActuatorCount);
}
/// The actuators of a joint mask, bit i = Actuator i (the actuator injector's mask).
constexpr std::uint8_t actuators_of(ComponentMask m) {
  return static_cast<std::uint8_t>(m & kActuatorComponents);
}

/// Name of component bit i (actuators, then sensors).
constexpr std::string_view component_name(std::size_t i) {
  return i < kActuatorCount    ? kActuatorNames[i]
         : i < kComponentCount ? kSensorNames[i - kActuatorCount]
                               : std::string_view{"?"};
}

/// A validity rule of the joint chain: at most `most` components of `set` failed at once.
struct ComponentLimit {
  ComponentMask set;
  std::uint8_t most;
};

/// The forbidden sets: never both ailerons, never elevator with throttle (the actuator chain's
/// pairs), never two attitude-critical sensors (magnetometer, gyro, accelerometer).
inline constexpr std::array<ComponentLimit, 3> kForbiddenSets{{
    {static_cast<ComponentMask>(bit_of(Actuator::AilL) | bit_of(Actuator::AilR)), 1},
    {static_cast<ComponentMask>(bit_of(Actuator::Ele) | bit_of(Actuator::Thr)), 1},
    {kAttitudeSensors, 1},
}};

}  // namespace fc
