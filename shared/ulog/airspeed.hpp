// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "shared/ulog/topic_format.hpp"

namespace fc::ulog {

/// airspeed (PX4 v1.10 field names).
struct Airspeed {
  static constexpr std::string_view kName = "airspeed";
  static constexpr std::string_view kFormat =
      "airspeed:uint64_t timestamp;float indicated_airspeed_m_s;float true_airspeed_m_s;"
      "float air_temperature_celsius;float confidence;";
  static constexpr std::size_t kSize = 24;

  std::uint64_t timestamp = 0;        ///< us
  float indicated_airspeed_m_s = 0;   ///< m/s
  float true_airspeed_m_s = 0;        ///< m/s
  float air_temperature_celsius = 0;  ///< degC
  float confidence = 0;               ///< [0, 1]; 0 when the sensor is invalid

  constexpr void serialize(FieldWriter& w) const {
    w.u64(timestamp)
        .f32(indicated_airspeed_m_s)
        .f32(true_airspeed_m_s)
        .f32(air_temperature_celsius)
        .f32(confidence);
  }
};
static_assert(topic_consistent<Airspeed>());

}  // namespace fc::ulog
