// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "shared/ulog/topic_format.hpp"

namespace fc::ulog {

/// vehicle_local_position (PX4 field names, the subset the testbed has): local NED from home.
struct VehicleLocalPosition {
  static constexpr std::string_view kName = "vehicle_local_position";
  static constexpr std::string_view kFormat =
      "vehicle_local_position:uint64_t timestamp;float x;float y;float z;float vx;float vy;float "
      "vz;";
  static constexpr std::size_t kSize = 32;

  std::uint64_t timestamp = 0;   ///< us
  float x = 0, y = 0, z = 0;     ///< position, m, NED from home
  float vx = 0, vy = 0, vz = 0;  ///< velocity, m/s, NED

  constexpr void serialize(FieldWriter& w) const {
    w.u64(timestamp).f32(x).f32(y).f32(z).f32(vx).f32(vy).f32(vz);
  }
};
static_assert(topic_consistent<VehicleLocalPosition>());

}  // namespace fc::ulog
