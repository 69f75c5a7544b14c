// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "shared/ulog/topic_format.hpp"

namespace fc::ulog {

/// sensor_combined (PX4 v1.10): one IMU sample, gyro and accelerometer, in PX4's fields and order.
struct SensorCombined {
  static constexpr std::string_view kName = "sensor_combined";
  static constexpr std::string_view kFormat =
      "sensor_combined:uint64_t timestamp;float[3] gyro_rad;uint32_t gyro_integral_dt;"
      "int32_t accelerometer_timestamp_relative;float[3] accelerometer_m_s2;"
      "uint32_t accelerometer_integral_dt;";
  static constexpr std::size_t kSize = 44;

  std::uint64_t timestamp = 0;                        ///< us, of the gyro sample
  std::array<float, 3> gyro_rad{};                    ///< rad/s, FRD
  std::uint32_t gyro_integral_dt = 0;                 ///< us the gyro sample spans
  std::int32_t accelerometer_timestamp_relative = 0;  ///< us, accel time - timestamp
  std::array<float, 3> accelerometer_m_s2{};          ///< specific force, m/s^2, FRD
  std::uint32_t accelerometer_integral_dt = 0;        ///< us the accel sample spans

  constexpr void serialize(FieldWriter& w) const {
    w.u64(timestamp)
        .f32(gyro_rad)
        .u32(gyro_integral_dt)
        .i32(accelerometer_timestamp_relative)
        .f32(accelerometer_m_s2)
        .u32(accelerometer_integral_dt);
  }
};
static_assert(topic_consistent<SensorCombined>());

}  // namespace fc::ulog
