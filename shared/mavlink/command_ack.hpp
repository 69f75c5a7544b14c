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

  /// The fields in wire order, for encoding and decoding alike (message.hpp).
  static constexpr void fields(auto& m, auto& io) {
    io(m.command, m.result, m.progress, m.result_param2, m.target_system, m.target_component);
  }
};
static_assert(Message<CommandAck> && encoded_length<CommandAck>() == CommandAck::kLength);

}  // namespace fc::mavlink
