// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "shared/ulog/topic_format.hpp"

namespace fc::ulog {

/// vehicle_global_position (PX4 v1.10 names and types, the fields the testbed has): the position
/// on the globe, what Flight Review draws on its map and plots as the altitude.
struct VehicleGlobalPosition {
  static constexpr std::string_view kName = "vehicle_global_position";
  static constexpr std::string_view kFormat =
      "vehicle_global_position:uint64_t timestamp;double lat;double lon;float alt;float vel_n;"
      "float vel_e;float vel_d;float yaw;";
  static constexpr std::size_t kSize = 44;

  std::uint64_t timestamp = 0;            ///< us
  double lat = 0;                         ///< deg
  double lon = 0;                         ///< deg
  float alt = 0;                          ///< m AMSL
  float vel_n = 0, vel_e = 0, vel_d = 0;  ///< ground velocity, m/s, NED
  float yaw = 0;                          ///< heading, rad from north

  constexpr void serialize(FieldWriter& w) const {
    w.u64(timestamp).f64(lat).f64(lon).f32(alt).f32(vel_n).f32(vel_e).f32(vel_d).f32(yaw);
  }
};
static_assert(topic_consistent<VehicleGlobalPosition>());

}  // namespace fc::ulog
