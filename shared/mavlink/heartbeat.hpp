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

  /// The fields in wire order, for encoding and decoding alike (message.hpp).
  static constexpr void fields(auto& m, auto& io) {
    io(m.custom_mode, m.type, m.autopilot, m.base_mode, m.system_status, m.mavlink_version);
  }
};
static_assert(Message<Heartbeat> && encoded_length<Heartbeat>() == Heartbeat::kLength);

}  // namespace fc::mavlink
