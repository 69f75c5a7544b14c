// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>

#include "shared/mavlink/message.hpp"

namespace fc::mavlink {

/// HIL_RC_INPUTS_RAW (#92): twelve RC channels as pulse widths (the devguide's HIL RC message).
struct HilRcInputsRaw {
  static constexpr std::uint32_t kId = 92;
  static constexpr std::uint8_t kCrcExtra = 54;
  static constexpr std::size_t kBaseLength = 33;
  static constexpr std::size_t kLength = 33;
  static constexpr std::size_t kChannels = 12;

  std::uint64_t time_usec = 0;                      ///< us
  std::array<std::uint16_t, kChannels> chan_raw{};  ///< chan1_raw..chan12_raw, us (0 unused)
  std::uint8_t rssi = 255;                          ///< 0..254, 255 unknown

  /// The fields in wire order, for encoding and decoding alike (message.hpp).
  static constexpr void fields(auto& m, auto& io) { io(m.time_usec, m.chan_raw, m.rssi); }
};
static_assert(Message<HilRcInputsRaw> &&
              encoded_length<HilRcInputsRaw>() == HilRcInputsRaw::kLength);

}  // namespace fc::mavlink
