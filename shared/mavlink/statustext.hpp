// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>

#include "shared/mavlink/message.hpp"

namespace fc::mavlink {

/// STATUSTEXT (#253): a human-readable event, e.g. a failure transition.
struct Statustext {
  static constexpr std::uint32_t kId = 253;
  static constexpr std::uint8_t kCrcExtra = 83;
  static constexpr std::size_t kBaseLength = 51;
  static constexpr std::size_t kLength = 54;
  static constexpr std::size_t kTextLength = 50;

  std::uint8_t severity = 0;             ///< MAV_SEVERITY
  std::array<char, kTextLength> text{};  ///< NUL-terminated only when shorter than 50
  std::uint16_t id = 0;                  ///< extension: groups chunks of one long text, 0 = single
  std::uint8_t chunk_seq = 0;            ///< extension

  /// The fields in wire order, for encoding and decoding alike (message.hpp).
  static constexpr void fields(auto& m, auto& io) { io(m.severity, m.text, m.id, m.chunk_seq); }
};
static_assert(Message<Statustext> && encoded_length<Statustext>() == Statustext::kLength);

}  // namespace fc::mavlink
