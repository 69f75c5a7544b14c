// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "shared/mavlink/message.hpp"

namespace fc::mavlink {

/// HEARTBEAT (#0): who we are and whether we are armed.
struct Heartbeat {
  static constexpr std::uint32_t kId = 0;
  static constexpr std::uint8_t kCrcExtra = 50;
  static constexpr std::size_t kBaseLength = 9;
  static constexpr std::size_t kLength = 9;

  std::uint32_t custom_mode = 0;
  std::uint8_t type = 0;             ///< MAV_TYPE
  std::uint8_t autopilot = 0;        ///< MAV_AUTOPILOT
  std::uint8_t base_mode = 0;        ///< MAV_MODE_FLAG bits
  std::uint8_t system_status = 0;    ///< MAV_STATE
  std::uint8_t mavlink_version = 3;  ///< fixed by the protocol

  constexpr void encode(PayloadWriter& w) const {
    w.u32(custom_mode).u8(type).u8(autopilot).u8(base_mode).u8(system_status).u8(mavlink_version);
  }
  static constexpr Heartbeat decode(PayloadReader& r) {
    Heartbeat m;
    m.custom_mode = r.u32();
    m.type = r.u8();
    m.autopilot = r.u8();
    m.base_mode = r.u8();
    m.system_status = r.u8();
    m.mavlink_version = r.u8();
    return m;
  }
};
static_assert(Message<Heartbeat> && encoded_length<Heartbeat>() == Heartbeat::kLength);

}  // namespace fc::mavlink
