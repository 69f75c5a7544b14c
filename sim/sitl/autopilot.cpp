// SPDX-License-Identifier: MIT
#include "sim/sitl/autopilot.hpp"

#include <stdexcept>

namespace sim::sitl {

fc::ActuatorCommands Autopilot::tick(std::uint64_t, const fw::SensorInput&, const hal::RcFrame&) {
  throw std::logic_error("this autopilot has no estimator: it flies on the state only");
}

}  // namespace sim::sitl
