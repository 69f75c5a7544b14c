// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "shared/failure/failure_component.hpp"

namespace fc {

/// What a failed sensor's samples do (the joint chain's sensor effects).
enum class SensorEffect : std::uint8_t {
  Stuck = 0,   ///< every sample equals the first one after onset (blocked pitot, frozen baro/IMU)
  Drift = 1,   ///< sample + rate * time since onset, the sign drawn at onset
  Offset = 2,  ///< sample + a constant per axis, each axis' sign drawn at onset (mag current
               ///< loop, gyro or accelerometer bias jump)
  Loss = 3,    ///< no sample delivered (GPS loss of fix)
  Jump = 4,    ///< position + a constant step north and east, the signs drawn at onset (GPS)
};

constexpr std::string_view to_string(SensorEffect e) {
  switch (e) {
    case SensorEffect::Stuck:
      return "stuck";
    case SensorEffect::Drift:
      return "drift";
    case SensorEffect::Offset:
      return "offset";
    case SensorEffect::Loss:
      return "loss";
    case SensorEffect::Jump:
      return "jump";
  }
  return "?";
}

/// The effects a sensor can have, in the order of its FW_AF_MODE_<SNS> values (a sensor with one
/// effect has no mode parameter), and the unit of its magnitude parameter.
struct SensorEffectChoice {
  std::array<SensorEffect, 2> effect;
  std::uint8_t count;
};
inline constexpr std::array<SensorEffectChoice, kSensorCount> kSensorEffectChoices{{
    {{SensorEffect::Loss, SensorEffect::Jump}, 2},      // GPS: loss of fix, position jump
    {{SensorEffect::Stuck, SensorEffect::Drift}, 2},    // airspeed: blocked pitot, drift
    {{SensorEffect::Stuck, SensorEffect::Drift}, 2},    // baro: stuck, drift
    {{SensorEffect::Offset, SensorEffect::Offset}, 1},  // magnetometer: offset
    {{SensorEffect::Stuck, SensorEffect::Offset}, 2},   // gyro: stuck, bias jump
    {{SensorEffect::Stuck, SensorEffect::Offset}, 2},   // accelerometer: stuck, bias jump
}};

constexpr bool sensor_has_effect(Sensor s, SensorEffect e) {
  const SensorEffectChoice& c = kSensorEffectChoices[index_of(s)];
  for (std::size_t k = 0; k < c.count; ++k) {
    if (c.effect[k] == e) return true;
  }
  return false;
}

}  // namespace fc
