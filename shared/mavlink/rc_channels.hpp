// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>

#include "shared/mavlink/message.hpp"

namespace fc::mavlink {

/// RC_CHANNELS (#65): eighteen RC channels as pulse widths (what PX4's SITL reads; the failure
/// switch is channel 8, i.e. chan_raw[7]).
struct RcChannels {
  static constexpr std::uint32_t kId = 65;
  static constexpr std::uint8_t kCrcExtra = 118;
  static constexpr std::size_t kBaseLength = 42;
  static constexpr std::size_t kLength = 42;
  static constexpr std::size_t kChannels = 18;

  std::uint32_t time_boot_ms = 0;                   ///< ms
  std::array<std::uint16_t, kChannels> chan_raw{};  ///< chan1_raw..chan18_raw, us (65535 unused)
  std::uint8_t chancount = 0;
  std::uint8_t rssi = 255;  ///< 0..254, 255 unknown

  /// The fields in wire order, for encoding and decoding alike (message.hpp).
  static constexpr void fields(auto& m, auto& io) {
    io(m.time_boot_ms, m.chan_raw, m.chancount, m.rssi);
  }
};
static_assert(Message<RcChannels> && encoded_length<RcChannels>() == RcChannels::kLength);

}  // namespace fc::mavlink
