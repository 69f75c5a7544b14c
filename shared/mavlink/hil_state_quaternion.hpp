// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>

#include "shared/mavlink/message.hpp"

namespace fc::mavlink {

/// HIL_STATE_QUATERNION (#115): ground-truth state (HITL uses it as the state estimate).
struct HilStateQuaternion {
  static constexpr std::uint32_t kId = 115;
  static constexpr std::uint8_t kCrcExtra = 4;
  static constexpr std::size_t kBaseLength = 64;
  static constexpr std::size_t kLength = 64;

  std::uint64_t time_usec = 0;                                       ///< us
  std::array<float, 4> attitude_quaternion{1.0F, 0.0F, 0.0F, 0.0F};  ///< w, x, y, z; FRD -> NED
  float rollspeed = 0, pitchspeed = 0, yawspeed = 0;                 ///< body rate, rad/s, FRD
  std::int32_t lat = 0;                                              ///< degE7
  std::int32_t lon = 0;                                              ///< degE7
  std::int32_t alt = 0;                                              ///< mm
  std::int16_t vx = 0, vy = 0, vz = 0;                               ///< ground velocity, cm/s, NED
  std::uint16_t ind_airspeed = 0;                                    ///< cm/s
  std::uint16_t true_airspeed = 0;                                   ///< cm/s
  std::int16_t xacc = 0, yacc = 0, zacc = 0;                         ///< mG, body FRD

  constexpr void encode(PayloadWriter& w) const {
    w.u64(time_usec);
    for (float q : attitude_quaternion) w.f32(q);
    w.f32(rollspeed).f32(pitchspeed).f32(yawspeed).i32(lat).i32(lon).i32(alt);
    w.i16(vx).i16(vy).i16(vz).u16(ind_airspeed).u16(true_airspeed).i16(xacc).i16(yacc).i16(zacc);
  }
  static constexpr HilStateQuaternion decode(PayloadReader& r) {
    HilStateQuaternion m;
    m.time_usec = r.u64();
    for (float& q : m.attitude_quaternion) q = r.f32();
    m.rollspeed = r.f32();
    m.pitchspeed = r.f32();
    m.yawspeed = r.f32();
    m.lat = r.i32();
    m.lon = r.i32();
    m.alt = r.i32();
    m.vx = r.i16();
    m.vy = r.i16();
    m.vz = r.i16();
    m.ind_airspeed = r.u16();
    m.true_airspeed = r.u16();
    m.xacc = r.i16();
    m.yacc = r.i16();
    m.zacc = r.i16();
    return m;
  }
};
static_assert(Message<HilStateQuaternion> &&
              encoded_length<HilStateQuaternion>() == HilStateQuaternion::kLength);

}  // namespace fc::mavlink
