// SPDX-License-Identifier: MIT
#pragma once
#include "shared/core/actuator.hpp"
#include "shared/failure/failure_chain.hpp"

namespace fc {

/// One logged event of the failure system: the chain's transition and the stuck values then
/// applied (valid for the actuators in transition.mask).
struct FailureEvent {
  ChainTransition transition{};
  ActuatorCommands held{};
};

}  // namespace fc
