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

  constexpr void encode(PayloadWriter& w) const {
    for (float p : param) w.f32(p);
    w.u16(command).u8(target_system).u8(target_component).u8(confirmation);
  }
  static constexpr CommandLong decode(PayloadReader& r) {
    CommandLong m;
    for (float& p : m.param) p = r.f32();
    m.command = r.u16();
    m.target_system = r.u8();
    m.target_component = r.u8();
    m.confirmation = r.u8();
    return m;
  }
};
static_assert(Message<CommandLong> && encoded_length<CommandLong>() == CommandLong::kLength);

}  // namespace fc::mavlink
