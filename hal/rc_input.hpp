// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <concepts>
#include <cstdint>

namespace hal {

/// One decoded RC frame. Which channel carries the failure switch is the flight application's
/// parameter FW_AF_RC_CHAN (1-based, 8 by default).
struct RcFrame {
  static constexpr std::size_t kMaxChannels = 18;
  std::uint64_t time_us = 0;                           ///< when the frame was received
  std::array<std::uint16_t, kMaxChannels> pulse_us{};  ///< 0 = channel absent
  std::uint8_t channel_count = 0;
};

/// Receiver input. `latest` returns false when no frame has ever arrived.
template <class T>
concept RcInput = requires(T& r, RcFrame& f) {
  { r.latest(f) } -> std::same_as<bool>;
};

}  // namespace hal
