// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "shared/ulog/topic_format.hpp"

namespace fc::ulog {

/// vehicle_local_position (PX4 v1.10 names and types, the fields the testbed has): local NED from
/// home, and home as the frame's global reference. Fields in the order PX4's logger writes them
/// (sorted by type size, .msg order within a size).
struct VehicleLocalPosition {
  static constexpr std::string_view kName = "vehicle_local_position";
  static constexpr std::string_view kFormat =
      "vehicle_local_position:uint64_t timestamp;uint64_t ref_timestamp;double ref_lat;"
      "double ref_lon;float x;float y;float z;float vx;float vy;float vz;float yaw;float ref_alt;"
      "bool xy_valid;bool z_valid;bool v_xy_valid;bool v_z_valid;bool xy_global;bool z_global;";
  static constexpr std::size_t kSize = 70;

  std::uint64_t timestamp = 0;      ///< us
  std::uint64_t ref_timestamp = 0;  ///< us, when the reference was set
  double ref_lat = 0;               ///< reference (home) latitude, deg
  double ref_lon = 0;               ///< reference (home) longitude, deg
  float x = 0, y = 0, z = 0;        ///< position, m, NED from the reference
  float vx = 0, vy = 0, vz = 0;     ///< velocity, m/s, NED
  float yaw = 0;                    ///< heading, rad from north
  float ref_alt = 0;                ///< reference altitude, m AMSL
  bool xy_valid = false, z_valid = false, v_xy_valid = false, v_z_valid = false;
  bool xy_global = false;  ///< ref_lat / ref_lon are valid: x, y map to the globe
  bool z_global = false;   ///< ref_alt is valid

  constexpr void serialize(FieldWriter& w) const {
    w.u64(timestamp)
        .u64(ref_timestamp)
        .f64(ref_lat)
        .f64(ref_lon)
        .f32(x)
        .f32(y)
        .f32(z)
        .f32(vx)
        .f32(vy)
        .f32(vz)
        .f32(yaw)
        .f32(ref_alt)
        .boolean(xy_valid)
        .boolean(z_valid)
        .boolean(v_xy_valid)
        .boolean(v_z_valid)
        .boolean(xy_global)
        .boolean(z_global);
  }
};
static_assert(topic_consistent<VehicleLocalPosition>());

}  // namespace fc::ulog
