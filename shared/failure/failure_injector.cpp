// SPDX-License-Identifier: MIT
// Float copies only, no float arithmetic or comparison (part of the Cortex-M3 no-float proof).
#include "shared/failure/failure_injector.hpp"

namespace fc {

void FailureInjector::configure(const std::array<FailureEffect, kActuatorCount>& effect,
                                const std::array<float, kActuatorCount>& value) {
  effect_ = effect;
  value_ = value;
  mask_ = 0;  // a new configuration starts from pass-through; failures capture again at onset
}

ActuatorCommands FailureInjector::apply(const ActuatorCommands& commanded, std::uint8_t mask) {
  const auto onset = static_cast<std::uint8_t>(mask & ~mask_);
  mask_ = mask;
  ActuatorCommands out = commanded;
  for (std::size_t i = 0; i < kActuatorCount; ++i) {
    const auto bit = static_cast<std::uint8_t>(1U << i);
    if ((onset & bit) != 0U) {
      switch (effect_[i]) {
        case FailureEffect::Hold:
          held_.value[i] = commanded.value[i];
          break;
        case FailureEffect::Zero:
          held_.value[i] = 0.0F;
          break;
        case FailureEffect::Value:
          held_.value[i] = value_[i];
          break;
      }
    }
    if ((mask & bit) != 0U) out.value[i] = held_.value[i];
  }
  return out;
}

}  // namespace fc
