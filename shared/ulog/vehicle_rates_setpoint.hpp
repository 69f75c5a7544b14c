// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "shared/ulog/topic_format.hpp"

namespace fc::ulog {

/// vehicle_rates_setpoint (PX4 v1.10): the body rates the attitude loop asks of the rate loop.
struct VehicleRatesSetpoint {
  static constexpr std::string_view kName = "vehicle_rates_setpoint";
  static constexpr std::string_view kFormat =
      "vehicle_rates_setpoint:uint64_t timestamp;float roll;float pitch;float yaw;"
      "float[3] thrust_body;";
  static constexpr std::size_t kSize = 32;

  std::uint64_t timestamp = 0;         ///< us
  float roll = 0;                      ///< body rate, rad/s, FRD x
  float pitch = 0;                     ///< body rate, rad/s, FRD y
  float yaw = 0;                       ///< body rate, rad/s, FRD z
  std::array<float, 3> thrust_body{};  ///< normalised thrust, body FRD (fixed-wing: x only, [0, 1])

  constexpr void serialize(FieldWriter& w) const {
    w.u64(timestamp).f32(roll).f32(pitch).f32(yaw).f32(thrust_body);
  }
};
static_assert(topic_consistent<VehicleRatesSetpoint>());

}  // namespace fc::ulog
