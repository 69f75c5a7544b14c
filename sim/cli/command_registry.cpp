// SPDX-License-Identifier: MIT
#include "sim/cli/command_registry.hpp"

namespace sim::cli {

std::vector<Command>& commands() {
  static std::vector<Command> registry;
  return registry;
}

}  // namespace sim::cli
