// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>

#include "shared/mavlink/message.hpp"

namespace fc::mavlink {

/// COMMAND_LONG (#76): a MAV_CMD with seven float parameters.
struct CommandLong {
  static constexpr std::uint32_t kId = 76;
  static constexpr std::uint8_t kCrcExtra = 152;
  static constexpr std::size_t kBaseLength = 33;
  static constexpr std::size_t kLength = 33;

  std::array<float, 7> param{};  ///< param1..param7
  std::uint16_t command = 0;     ///< MAV_CMD
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::uint8_t confirmation = 0;

  /// The fields in wire order, for encoding and decoding alike (message.hpp).
  static constexpr void fields(auto& m, auto& io) {
    io(m.param, m.command, m.target_system, m.target_component, m.confirmation);
  }
};
static_assert(Message<CommandLong> && encoded_length<CommandLong>() == CommandLong::kLength);

}  // namespace fc::mavlink
