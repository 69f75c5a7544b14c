// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "shared/core/actuator.hpp"
#include "shared/ulog/topic_format.hpp"

namespace fc::ulog {

/// actuator_outputs: the five physical actuator commands (fc::Actuator order). Logged twice, as
/// PX4 logs several output groups: multi_id 0 before the failure injector, 1 after it.
struct ActuatorOutputs {
  static constexpr std::string_view kName = "actuator_outputs";
  static constexpr std::string_view kFormat =
      "actuator_outputs:uint64_t timestamp;uint32_t noutputs;float[5] output;";
  static constexpr std::size_t kSize = 32;

  /// multi_id of each instance.
  static constexpr std::uint8_t kCommanded = 0;  ///< what the controller asked for
  static constexpr std::uint8_t kApplied = 1;    ///< what the airframe got, after the injector

  std::uint64_t timestamp = 0;  ///< us
  std::uint32_t noutputs = static_cast<std::uint32_t>(kActuatorCount);
  std::array<float, kActuatorCount> output{};  ///< surfaces [-1, 1], THR [0, 1]

  constexpr void serialize(FieldWriter& w) const { w.u64(timestamp).u32(noutputs).f32(output); }
};
static_assert(topic_consistent<ActuatorOutputs>());

}  // namespace fc::ulog
