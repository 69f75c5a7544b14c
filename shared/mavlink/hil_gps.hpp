// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "shared/mavlink/message.hpp"

namespace fc::mavlink {

/// HIL_GPS (#113): simulated GNSS fix.
struct HilGps {
  static constexpr std::uint32_t kId = 113;
  static constexpr std::uint8_t kCrcExtra = 124;
  static constexpr std::size_t kBaseLength = 36;
  static constexpr std::size_t kLength = 39;

  std::uint64_t time_usec = 0;  ///< us
  std::int32_t lat = 0;         ///< degE7
  std::int32_t lon = 0;         ///< degE7
  std::int32_t alt = 0;         ///< mm above MSL
  std::uint16_t eph = 0xFFFF;   ///< horizontal dilution, cm (65535 unknown)
  std::uint16_t epv = 0xFFFF;   ///< vertical dilution, cm (65535 unknown)
  std::uint16_t vel = 0xFFFF;   ///< ground speed, cm/s (65535 unknown)
  std::int16_t vn = 0;          ///< velocity north, cm/s
  std::int16_t ve = 0;          ///< velocity east, cm/s
  std::int16_t vd = 0;          ///< velocity down, cm/s
  std::uint16_t cog = 0xFFFF;   ///< course over ground, cdeg (65535 unknown)
  std::uint8_t fix_type = 0;    ///< 3 = 3D fix
  std::uint8_t satellites_visible = 0xFF;
  std::uint8_t id = 0;    ///< extension: receiver instance
  std::uint16_t yaw = 0;  ///< extension: cdeg, 0 = not available

  /// The fields in wire order, for encoding and decoding alike (message.hpp).
  static constexpr void fields(auto& m, auto& io) {
    io(m.time_usec, m.lat, m.lon, m.alt, m.eph, m.epv, m.vel, m.vn, m.ve, m.vd, m.cog, m.fix_type,
       m.satellites_visible, m.id, m.yaw);
  }
};
static_assert(Message<HilGps> && encoded_length<HilGps>() == HilGps::kLength);

}  // namespace fc::mavlink
