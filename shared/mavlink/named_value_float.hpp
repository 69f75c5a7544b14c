// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>

#include "shared/mavlink/message.hpp"

namespace fc::mavlink {

/// NAMED_VALUE_FLOAT (#251): one named debug value (e.g. an RCAC internal) for a ground station.
struct NamedValueFloat {
  static constexpr std::uint32_t kId = 251;
  static constexpr std::uint8_t kCrcExtra = 170;
  static constexpr std::size_t kBaseLength = 18;
  static constexpr std::size_t kLength = 18;
  static constexpr std::size_t kNameLength = 10;

  std::uint32_t time_boot_ms = 0;  ///< ms
  float value = 0;
  std::array<char, kNameLength> name{};  ///< NUL-terminated only when shorter than 10

  /// The fields in wire order, for encoding and decoding alike (message.hpp).
  static constexpr void fields(auto& m, auto& io) { io(m.time_boot_ms, m.value, m.name); }
};
static_assert(Message<NamedValueFloat> &&
              encoded_length<NamedValueFloat>() == NamedValueFloat::kLength);

}  // namespace fc::mavlink
