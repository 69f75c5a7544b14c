// SPDX-License-Identifier: MIT
#pragma once
#include "shared/core/actuator.hpp"
#include "shared/failure/failure_chain.hpp"
#include "shared/failure/failure_component.hpp"

namespace fc {

/// One logged event of the failure system: the chain's transition and the stuck values then
/// applied (valid for the actuators in transition.mask).
struct FailureEvent {
  FailureEvent() = default;
  /// Member by member, so that std::optional::emplace builds it in place (clang 14 has no
  /// parenthesised aggregate initialisation).
  constexpr FailureEvent(const ChainTransition& t, const ActuatorCommands& h, ComponentMask c)
      : transition(t), held(h), components(c) {}

  ChainTransition transition{};
  ActuatorCommands held{};
  /// Every failed component after the transition: transition.mask's actuators, and with the
  /// joint chain the sensors in bits 5..10 (failure_component.hpp).
  ComponentMask components = 0;
};

}  // namespace fc
