// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "shared/ulog/topic_format.hpp"

namespace fc::ulog {

/// vehicle_attitude (PX4 v1.10): the attitude quaternion. v1.10 carries the body rates in
/// vehicle_angular_velocity; delta_q_reset and quat_reset_counter are left out (no estimator
/// resets here).
struct VehicleAttitude {
  static constexpr std::string_view kName = "vehicle_attitude";
  static constexpr std::string_view kFormat = "vehicle_attitude:uint64_t timestamp;float[4] q;";
  static constexpr std::size_t kSize = 24;

  std::uint64_t timestamp = 0;                     ///< us
  std::array<float, 4> q{1.0F, 0.0F, 0.0F, 0.0F};  ///< w, x, y, z; rotates FRD to NED

  constexpr void serialize(FieldWriter& w) const { w.u64(timestamp).f32(q); }
};
static_assert(topic_consistent<VehicleAttitude>());

}  // namespace fc::ulog
