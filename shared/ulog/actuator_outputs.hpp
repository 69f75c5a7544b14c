// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "shared/ulog/topic_format.hpp"

namespace fc::ulog {

/// actuator_outputs (PX4 v1.10): the PWM pulses the output driver sets, us, as PX4 logs them
/// (output[16], the first noutputs used). The normalised commands are in actuator_normalised.
struct ActuatorOutputs {
  static constexpr std::string_view kName = "actuator_outputs";
  static constexpr std::string_view kFormat =
      "actuator_outputs:uint64_t timestamp;uint32_t noutputs;float[16] output;";
  static constexpr std::size_t kSize = 76;
  static constexpr std::size_t kMaxOutputs = 16;

  std::uint64_t timestamp = 0;              ///< us
  std::uint32_t noutputs = 0;               ///< outputs in use
  std::array<float, kMaxOutputs> output{};  ///< pulse width, us; 0 past noutputs

  constexpr void serialize(FieldWriter& w) const { w.u64(timestamp).u32(noutputs).f32(output); }
};
static_assert(topic_consistent<ActuatorOutputs>());

}  // namespace fc::ulog
