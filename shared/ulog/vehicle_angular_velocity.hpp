// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "shared/ulog/topic_format.hpp"

namespace fc::ulog {

/// vehicle_angular_velocity (PX4 v1.10): body rates, what Flight Review plots as the rates.
struct VehicleAngularVelocity {
  static constexpr std::string_view kName = "vehicle_angular_velocity";
  static constexpr std::string_view kFormat =
      "vehicle_angular_velocity:uint64_t timestamp;uint64_t timestamp_sample;float[3] xyz;";
  static constexpr std::size_t kSize = 28;

  std::uint64_t timestamp = 0;         ///< us
  std::uint64_t timestamp_sample = 0;  ///< us, when the rates were measured
  std::array<float, 3> xyz{};          ///< body rate, rad/s, FRD

  constexpr void serialize(FieldWriter& w) const {
    w.u64(timestamp).u64(timestamp_sample).f32(xyz);
  }
};
static_assert(topic_consistent<VehicleAngularVelocity>());

}  // namespace fc::ulog
