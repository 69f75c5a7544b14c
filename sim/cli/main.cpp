// SPDX-License-Identifier: MIT
// fwsim: the testbed's command-line tool. Subcommands register themselves (command_registry.hpp).
#include <fmt/core.h>

#include <algorithm>
#include <cstdio>
#include <exception>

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
  int status = 0;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const sim::cli::CommandError& e) {
    fmt::print(stderr, "fwsim: {}\n", e.message);
    status = e.status;
  } catch (const std::exception& e) {
    // A failure no command turned into its own message (an output file, a worker): still an
    // error with a message, never an abort.
    fmt::print(stderr, "fwsim: error: {}\n", e.what());
    status = 1;
  }
  // What went to stdout counts as output too (e.g. `fwsim fly > /dev/full`).
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
    fmt::print(stderr, "fwsim: standard output: write error\n");
    if (status == 0) status = 1;
  }
  return status;
}
