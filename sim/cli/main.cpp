// SPDX-License-Identifier: MIT
// fwsim: the testbed's command-line tool. Subcommands register themselves (command_registry.hpp).
#include <fmt/core.h>

#include <algorithm>

#include "sim/cli/command_registry.hpp"

int main(int argc, char** argv) {
  CLI::App app{"fwsim: compound actuator failure testbed for fixed-wing autopilots"};
  app.require_subcommand(1);
  auto& cmds = sim::cli::commands();
  std::sort(cmds.begin(), cmds.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  for (const auto& c : cmds) {
    CLI::App* sub = app.add_subcommand(std::string(c.name), std::string(c.summary));
    c.setup(*sub);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const sim::cli::CommandError& e) {
    fmt::print(stderr, "fwsim: {}\n", e.message);
    return e.status;
  }
  return 0;
}
