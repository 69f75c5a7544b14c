// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "shared/ulog/topic_format.hpp"

namespace fc::ulog {

/// vehicle_attitude (PX4 v1.10 field names): attitude and body rates.
/// Fields are sorted by size as PX4's message generator sorts them, so the packed layout needs no
/// padding fields (PX4 also drops trailing padding from logged data).
struct VehicleAttitude {
  static constexpr std::string_view kName = "vehicle_attitude";
  static constexpr std::string_view kFormat =
      "vehicle_attitude:uint64_t timestamp;float rollspeed;float pitchspeed;float "
      "yawspeed;float[4] q;";
  static constexpr std::size_t kSize = 36;

  std::uint64_t timestamp = 0;                     ///< us
  float rollspeed = 0;                             ///< body rate, rad/s, FRD x
  float pitchspeed = 0;                            ///< body rate, rad/s, FRD y
  float yawspeed = 0;                              ///< body rate, rad/s, FRD z
  std::array<float, 4> q{1.0F, 0.0F, 0.0F, 0.0F};  ///< w, x, y, z; rotates FRD to NED

  constexpr void serialize(FieldWriter& w) const {
    w.u64(timestamp).f32(rollspeed).f32(pitchspeed).f32(yawspeed).f32(q);
  }
};
static_assert(topic_consistent<VehicleAttitude>());

}  // namespace fc::ulog
