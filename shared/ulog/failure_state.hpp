// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "shared/core/actuator.hpp"
#include "shared/ulog/topic_format.hpp"

namespace fc::ulog {

/// failure_state: the Markov failure chain and the injector (testbed topic, not in PX4).
struct FailureState {
  static constexpr std::string_view kName = "failure_state";
  static constexpr std::string_view kFormat =
      "failure_state:uint64_t timestamp;uint32_t transitions;float[5] held_value;uint8_t "
      "state_index;"
      "uint8_t failed_mask;uint16_t failed_components;";
  static constexpr std::size_t kSize = 36;

  std::uint64_t timestamp = 0;                     ///< us
  std::uint32_t transitions = 0;                   ///< chain transitions since launch
  std::array<float, kActuatorCount> held_value{};  ///< value a failed actuator is held at
  std::uint8_t state_index = 0;                    ///< chain state
  std::uint8_t failed_mask = 0;                    ///< bit i = actuator i failed (fc::bit_of)
  /// Every failed component: the actuators as failed_mask, then GPS, ARSP, BARO, MAG, GYRO, ACC in
  /// bits 5..10 (fc::component_name; sensors fail only with the joint chain, FW_AF_SNS_EN)
  std::uint16_t failed_components = 0;

  constexpr void serialize(FieldWriter& w) const {
    w.u64(timestamp)
        .u32(transitions)
        .f32(held_value)
        .u8(state_index)
        .u8(failed_mask)
        .u16(failed_components);
  }
};
static_assert(topic_consistent<FailureState>());

}  // namespace fc::ulog
