// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "shared/mavlink/message.hpp"

namespace fc::mavlink {

/// COMMAND_ACK (#77): the result of a COMMAND_LONG.
struct CommandAck {
  static constexpr std::uint32_t kId = 77;
  static constexpr std::uint8_t kCrcExtra = 143;
  static constexpr std::size_t kBaseLength = 3;
  static constexpr std::size_t kLength = 10;

  std::uint16_t command = 0;          ///< MAV_CMD acknowledged
  std::uint8_t result = 0;            ///< MAV_RESULT
  std::uint8_t progress = 0;          ///< extension: percent while in progress
  std::int32_t result_param2 = 0;     ///< extension
  std::uint8_t target_system = 0;     ///< extension
  std::uint8_t target_component = 0;  ///< extension

  constexpr void encode(PayloadWriter& w) const {
    w.u16(command)
        .u8(result)
        .u8(progress)
        .i32(result_param2)
        .u8(target_system)
        .u8(target_component);
  }
  static constexpr CommandAck decode(PayloadReader& r) {
    CommandAck m;
    m.command = r.u16();
    m.result = r.u8();
    m.progress = r.u8();
    m.result_param2 = r.i32();
    m.target_system = r.u8();
    m.target_component = r.u8();
    return m;
  }
};
static_assert(Message<CommandAck> && encoded_length<CommandAck>() == CommandAck::kLength);

}  // namespace fc::mavlink
