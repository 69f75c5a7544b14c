// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "shared/ulog/topic_format.hpp"

namespace fc::ulog {

/// estimator_status (PX4 v1.10 names and types, the fields the onboard estimator has).
/// `states` in EKF2's order: quaternion (w, x, y, z), velocity NED, position NED, gyro bias,
/// accelerometer bias, earth field NED, body field, wind NE; the biases in rad/s and m/s^2 (EKF2
/// logs per-step delta units). `covariances`: the diagonal; this filter's attitude error is a
/// 3-element rotation vector, so elements 0-2 are its variances (rad^2) and element 3 is 0, and
/// from element 4 on every variance sits at its EKF2 state's index. Test ratios as EKF2's
/// (sqrt(innov^2 / (gate^2 S)), 1.0 = at the gate); the flag words at EKF2's bit positions.
struct EstimatorStatus {
  static constexpr std::string_view kName = "estimator_status";
  static constexpr std::string_view kFormat =
      "estimator_status:uint64_t timestamp;float[24] states;float[24] covariances;"
      "uint32_t control_mode_flags;float mag_test_ratio;float vel_test_ratio;"
      "float pos_test_ratio;float hgt_test_ratio;float tas_test_ratio;"
      "uint16_t filter_fault_flags;uint16_t innovation_check_flags;uint8_t n_states;";
  static constexpr std::size_t kSize = 229;

  std::uint64_t timestamp = 0;  ///< us
  std::array<float, 24> states{};
  std::array<float, 24> covariances{};
  std::uint32_t control_mode_flags = 0;
  float mag_test_ratio = 0;
  float vel_test_ratio = 0;
  float pos_test_ratio = 0;
  float hgt_test_ratio = 0;
  float tas_test_ratio = 0;
  std::uint16_t filter_fault_flags = 0;
  std::uint16_t innovation_check_flags = 0;
  std::uint8_t n_states = 24;

  constexpr void serialize(FieldWriter& w) const {
    w.u64(timestamp)
        .f32(states)
        .f32(covariances)
        .u32(control_mode_flags)
        .f32(mag_test_ratio)
        .f32(vel_test_ratio)
        .f32(pos_test_ratio)
        .f32(hgt_test_ratio)
        .f32(tas_test_ratio)
        .u16(filter_fault_flags)
        .u16(innovation_check_flags)
        .u8(n_states);
  }
};
static_assert(topic_consistent<EstimatorStatus>());

}  // namespace fc::ulog
