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

  constexpr void encode(PayloadWriter& w) const {
    w.u64(time_usec).i32(lat).i32(lon).i32(alt).u16(eph).u16(epv).u16(vel);
    w.i16(vn).i16(ve).i16(vd).u16(cog).u8(fix_type).u8(satellites_visible).u8(id).u16(yaw);
  }
  static constexpr HilGps decode(PayloadReader& r) {
    HilGps m;
    m.time_usec = r.u64();
    m.lat = r.i32();
    m.lon = r.i32();
    m.alt = r.i32();
    m.eph = r.u16();
    m.epv = r.u16();
    m.vel = r.u16();
    m.vn = r.i16();
    m.ve = r.i16();
    m.vd = r.i16();
    m.cog = r.u16();
    m.fix_type = r.u8();
    m.satellites_visible = r.u8();
    m.id = r.u8();
    m.yaw = r.u16();
    return m;
  }
};
static_assert(Message<HilGps> && encoded_length<HilGps>() == HilGps::kLength);

}  // namespace fc::mavlink
