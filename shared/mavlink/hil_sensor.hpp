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

  constexpr void encode(PayloadWriter& w) const {
    w.u64(time_usec).f32(xacc).f32(yacc).f32(zacc).f32(xgyro).f32(ygyro).f32(zgyro);
    w.f32(xmag).f32(ymag).f32(zmag).f32(abs_pressure).f32(diff_pressure).f32(pressure_alt);
    w.f32(temperature).u32(fields_updated).u8(id);
  }
  static constexpr HilSensor decode(PayloadReader& r) {
    HilSensor m;
    m.time_usec = r.u64();
    m.xacc = r.f32();
    m.yacc = r.f32();
    m.zacc = r.f32();
    m.xgyro = r.f32();
    m.ygyro = r.f32();
    m.zgyro = r.f32();
    m.xmag = r.f32();
    m.ymag = r.f32();
    m.zmag = r.f32();
    m.abs_pressure = r.f32();
    m.diff_pressure = r.f32();
    m.pressure_alt = r.f32();
    m.temperature = r.f32();
    m.fields_updated = r.u32();
    m.id = r.u8();
    return m;
  }
};
static_assert(Message<HilSensor> && encoded_length<HilSensor>() == HilSensor::kLength);

}  // namespace fc::mavlink
