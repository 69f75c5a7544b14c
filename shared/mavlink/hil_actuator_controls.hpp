// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>

#include "shared/mavlink/message.hpp"

namespace fc::mavlink {

/// HIL_ACTUATOR_CONTROLS (#93): the autopilot's outputs, normalised (surfaces [-1,1], throttle
/// [0,1]).
struct HilActuatorControls {
  static constexpr std::uint32_t kId = 93;
  static constexpr std::uint8_t kCrcExtra = 47;
  static constexpr std::size_t kBaseLength = 81;
  static constexpr std::size_t kLength = 81;
  static constexpr std::size_t kControls = 16;

  std::uint64_t time_usec = 0;  ///< us
  std::uint64_t flags = 0;      ///< bit 0: lock-step
  std::array<float, kControls> controls{};
  std::uint8_t mode = 0;  ///< MAV_MODE_FLAG bits

  /// The fields in wire order, for encoding and decoding alike (message.hpp).
  static constexpr void fields(auto& m, auto& io) { io(m.time_usec, m.flags, m.controls, m.mode); }
};
static_assert(Message<HilActuatorControls> &&
              encoded_length<HilActuatorControls>() == HilActuatorControls::kLength);

}  // namespace fc::mavlink
