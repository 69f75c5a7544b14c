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

  /// The fields in wire order, for encoding and decoding alike (message.hpp).
  static constexpr void fields(auto& m, auto& io) {
    io(m.time_usec, m.attitude_quaternion, m.rollspeed, m.pitchspeed, m.yawspeed, m.lat, m.lon,
       m.alt, m.vx, m.vy, m.vz, m.ind_airspeed, m.true_airspeed, m.xacc, m.yacc, m.zacc);
  }
};
static_assert(Message<HilStateQuaternion> &&
              encoded_length<HilStateQuaternion>() == HilStateQuaternion::kLength);

}  // namespace fc::mavlink
