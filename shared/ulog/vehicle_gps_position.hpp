// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "shared/ulog/topic_format.hpp"

namespace fc::ulog {

/// vehicle_gps_position (PX4 v1.10 names and types, the fields a simulated receiver has): one GPS
/// fix, in PX4's integer units. Fields in the order PX4's logger writes them (sorted by type
/// size, .msg order within a size).
struct VehicleGpsPosition {
  static constexpr std::string_view kName = "vehicle_gps_position";
  static constexpr std::string_view kFormat =
      "vehicle_gps_position:uint64_t timestamp;int32_t lat;int32_t lon;int32_t alt;"
      "float s_variance_m_s;float eph;float epv;float vel_m_s;float vel_n_m_s;float vel_e_m_s;"
      "float vel_d_m_s;float cog_rad;uint8_t fix_type;bool vel_ned_valid;uint8_t satellites_used;";
  static constexpr std::size_t kSize = 55;

  std::uint64_t timestamp = 0;                        ///< us
  std::int32_t lat = 0;                               ///< deg * 1e7
  std::int32_t lon = 0;                               ///< deg * 1e7
  std::int32_t alt = 0;                               ///< mm AMSL
  float s_variance_m_s = 0;                           ///< speed accuracy, m/s
  float eph = 0;                                      ///< horizontal position accuracy, m
  float epv = 0;                                      ///< vertical position accuracy, m
  float vel_m_s = 0;                                  ///< ground speed, m/s
  float vel_n_m_s = 0, vel_e_m_s = 0, vel_d_m_s = 0;  ///< m/s, NED
  float cog_rad = 0;                                  ///< course over ground, rad from north
  std::uint8_t fix_type = 0;                          ///< 3 = 3D fix
  bool vel_ned_valid = false;
  std::uint8_t satellites_used = 0;

  constexpr void serialize(FieldWriter& w) const {
    w.u64(timestamp)
        .i32(lat)
        .i32(lon)
        .i32(alt)
        .f32(s_variance_m_s)
        .f32(eph)
        .f32(epv)
        .f32(vel_m_s)
        .f32(vel_n_m_s)
        .f32(vel_e_m_s)
        .f32(vel_d_m_s)
        .f32(cog_rad)
        .u8(fix_type)
        .boolean(vel_ned_valid)
        .u8(satellites_used);
  }
};
static_assert(topic_consistent<VehicleGpsPosition>());

}  // namespace fc::ulog
