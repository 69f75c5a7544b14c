// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <optional>

#include "shared/mavlink/command_long.hpp"
#include "shared/mavlink/mav_enums.hpp"

namespace fc::mavlink {

/// MAV_CMD_SET_MESSAGE_INTERVAL (511) carried in COMMAND_LONG: param1 = message id,
/// param2 = interval in us (-1 disables the stream, 0 restores the default rate).
struct SetMessageInterval {
  std::uint32_t message_id = 0;
  std::int32_t interval_us = 0;
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;

  constexpr CommandLong to_command() const {
    CommandLong c;
    c.command = mav_cmd::kSetMessageInterval;
    // Message ids are < 2^24 and intervals we use < 2^24 us, so float holds them exactly.
    c.param[0] = static_cast<float>(message_id);
    c.param[1] = static_cast<float>(interval_us);
    c.target_system = target_system;
    c.target_component = target_component;
    return c;
  }

  /// The request inside a COMMAND_LONG, or nothing if it is another command or a malformed one
  /// (message id not a whole number in [0, 2^24), interval not a whole number >= -1).
  static constexpr std::optional<SetMessageInterval> from_command(const CommandLong& c) {
    if (c.command != mav_cmd::kSetMessageInterval) return std::nullopt;
    const float id = c.param[0];
    const float iv = c.param[1];
    if (!(id >= 0.0F && id < 16777216.0F) ||
        static_cast<float>(static_cast<std::uint32_t>(id)) != id) {
      return std::nullopt;
    }
    if (!(iv >= -1.0F && iv < 2147483520.0F) ||
        static_cast<float>(static_cast<std::int32_t>(iv)) != iv) {
      return std::nullopt;
    }
    return SetMessageInterval{static_cast<std::uint32_t>(id), static_cast<std::int32_t>(iv),
                              c.target_system, c.target_component};
  }
};

}  // namespace fc::mavlink
