// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "shared/ulog/topic_format.hpp"

namespace fc::ulog {

/// vehicle_attitude_setpoint (PX4 v1.10): what the position controller asks for. Fields in the
/// order PX4's logger writes them (sorted by type size, .msg order within a size); fw_control_yaw
/// and apply_flaps are left out (no runway take-off, no flaps).
struct VehicleAttitudeSetpoint {
  static constexpr std::string_view kName = "vehicle_attitude_setpoint";
  static constexpr std::string_view kFormat =
      "vehicle_attitude_setpoint:uint64_t timestamp;float roll_body;float pitch_body;"
      "float yaw_body;float yaw_sp_move_rate;float[4] q_d;float[3] thrust_body;bool q_d_valid;"
      "bool roll_reset_integral;bool pitch_reset_integral;bool yaw_reset_integral;";
  static constexpr std::size_t kSize = 56;

  std::uint64_t timestamp = 0;                       ///< us
  float roll_body = 0;                               ///< rad
  float pitch_body = 0;                              ///< rad
  float yaw_body = 0;                                ///< rad
  float yaw_sp_move_rate = 0;                        ///< rad/s, feed-forward yaw rate (none here)
  std::array<float, 4> q_d{1.0F, 0.0F, 0.0F, 0.0F};  ///< w, x, y, z of (roll, pitch, yaw)_body
  std::array<float, 3> thrust_body{};  ///< normalised thrust, body FRD (fixed-wing: x only, [0, 1])
  bool q_d_valid = false;
  bool roll_reset_integral = false;  ///< the attitude controller resets its roll integrator
  bool pitch_reset_integral = false;
  bool yaw_reset_integral = false;

  constexpr void serialize(FieldWriter& w) const {
    w.u64(timestamp)
        .f32(roll_body)
        .f32(pitch_body)
        .f32(yaw_body)
        .f32(yaw_sp_move_rate)
        .f32(q_d)
        .f32(thrust_body)
        .boolean(q_d_valid)
        .boolean(roll_reset_integral)
        .boolean(pitch_reset_integral)
        .boolean(yaw_reset_integral);
  }
};
static_assert(topic_consistent<VehicleAttitudeSetpoint>());

}  // namespace fc::ulog
