// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>

#include "shared/core/actuator.hpp"
#include "shared/failure/failure_effect.hpp"

namespace fc {

/// Applies a failure mask to the physical actuator commands after the mixer. A failed actuator is
/// replaced by its stuck value, captured at onset (the tick its bit turns on): the commanded value
/// for Hold, 0 for Zero, the configured value for Value. Actuators that stay failed across a change
/// of state keep their stuck value. Only copies floats, never computes with them: the decision code
/// must link no float helper (checked on Cortex-M3).
class FailureInjector {
 public:
  /// `value` must already be in range (the parameter bounds do it); the injector never clamps.
  void configure(const std::array<FailureEffect, kActuatorCount>& effect,
                 const std::array<float, kActuatorCount>& value);

  ActuatorCommands apply(const ActuatorCommands& commanded, std::uint8_t mask);

  /// Stuck values; meaningful for the actuators in mask().
  const ActuatorCommands& held() const { return held_; }
  std::uint8_t mask() const { return mask_; }
  FailureEffect effect(Actuator a) const { return effect_[index_of(a)]; }

 private:
  std::array<FailureEffect, kActuatorCount> effect_{};  // all Hold
  std::array<float, kActuatorCount> value_{};
  ActuatorCommands held_{};
  std::uint8_t mask_ = 0;
};

}  // namespace fc
