// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "shared/ulog/topic_format.hpp"

namespace fc::ulog {

/// vehicle_attitude_setpoint (PX4 v1.10 field names): what the position controller asks for.
struct VehicleAttitudeSetpoint {
  static constexpr std::string_view kName = "vehicle_attitude_setpoint";
  static constexpr std::string_view kFormat =
      "vehicle_attitude_setpoint:uint64_t timestamp;float roll_body;float pitch_body;float "
      "yaw_body;"
      "float[3] thrust_body;";
  static constexpr std::size_t kSize = 32;

  std::uint64_t timestamp = 0;         ///< us
  float roll_body = 0;                 ///< rad
  float pitch_body = 0;                ///< rad
  float yaw_body = 0;                  ///< rad
  std::array<float, 3> thrust_body{};  ///< normalised thrust, body FRD (fixed-wing: x only, [0, 1])

  constexpr void serialize(FieldWriter& w) const {
    w.u64(timestamp).f32(roll_body).f32(pitch_body).f32(yaw_body).f32(thrust_body);
  }
};
static_assert(topic_consistent<VehicleAttitudeSetpoint>());

}  // namespace fc::ulog
