// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "shared/core/actuator.hpp"
#include "shared/ulog/topic_format.hpp"

namespace fc::ulog {

/// actuator_normalised (testbed topic, not in PX4): the five physical actuator commands, normalised
/// (fc::Actuator order; surfaces [-1, 1], THR [0, 1]), as the mixer asked for them and as the
/// airframe got them after the failure injector.
struct ActuatorNormalised {
  static constexpr std::string_view kName = "actuator_normalised";
  static constexpr std::string_view kFormat =
      "actuator_normalised:uint64_t timestamp;float[5] commanded;float[5] applied;";
  static constexpr std::size_t kSize = 48;

  std::uint64_t timestamp = 0;                    ///< us
  std::array<float, kActuatorCount> commanded{};  ///< mixer output, before the injector
  std::array<float, kActuatorCount> applied{};    ///< after the injector: what the airframe got

  constexpr void serialize(FieldWriter& w) const { w.u64(timestamp).f32(commanded).f32(applied); }
};
static_assert(topic_consistent<ActuatorNormalised>());

}  // namespace fc::ulog
