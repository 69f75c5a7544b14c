// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "shared/mavlink/message.hpp"

namespace fc::mavlink {

/// HIL_SENSOR (#107): simulated IMU, magnetometer and pressures; its time_usec drives lock-step.
struct HilSensor {
  static constexpr std::uint32_t kId = 107;
  static constexpr std::uint8_t kCrcExtra = 108;
  static constexpr std::size_t kBaseLength = 64;
  static constexpr std::size_t kLength = 65;

  std::uint64_t time_usec = 0;            ///< simulation time, us
  float xacc = 0, yacc = 0, zacc = 0;     ///< specific force, m/s^2, body FRD
  float xgyro = 0, ygyro = 0, zgyro = 0;  ///< body rate, rad/s, FRD
  float xmag = 0, ymag = 0, zmag = 0;     ///< magnetic field, gauss, body FRD
  float abs_pressure = 0;                 ///< static pressure, hPa
  float diff_pressure = 0;                ///< pitot differential pressure, hPa
  float pressure_alt = 0;                 ///< barometric altitude, m
  float temperature = 0;                  ///< degC
  std::uint32_t fields_updated = 0;       ///< bitmask, see kHilSensorAllFields
  std::uint8_t id = 0;                    ///< extension: sensor instance

  /// The fields in wire order, for encoding and decoding alike (message.hpp).
  static constexpr void fields(auto& m, auto& io) {
    io(m.time_usec, m.xacc, m.yacc, m.zacc, m.xgyro, m.ygyro, m.zgyro, m.xmag, m.ymag, m.zmag,
       m.abs_pressure, m.diff_pressure, m.pressure_alt, m.temperature, m.fields_updated, m.id);
  }
};
static_assert(Message<HilSensor> && encoded_length<HilSensor>() == HilSensor::kLength);

}  // namespace fc::mavlink
