// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace fc {

/// The five RCAC channels. Angle channels add u to the Euler-rate setpoint (rad/s); rate
/// channels add u to the normalised rate-loop output. Order matches kRcacParams.
enum class RcacAxis : std::uint8_t { PitchAngle, RollAngle, PitchRate, RollRate, YawRate };

inline constexpr std::size_t kRcacAxisCount = 5;
inline constexpr std::array<std::string_view, kRcacAxisCount> kRcacAxisNames{
    "pitch_angle", "roll_angle", "pitch_rate", "roll_rate", "yaw_rate"};

constexpr std::size_t index_of(RcacAxis a) {
  return static_cast<std::size_t>(a);
}

}  // namespace fc
