// SPDX-License-Identifier: MIT
#pragma once
#include <CLI/CLI.hpp>

#include <functional>
#include <string_view>
#include <vector>

namespace sim::cli {

/// A subcommand of fwsim: `setup` adds options to `sub` and sets its callback.
struct Command {
  std::string_view name;
  std::string_view summary;
  std::function<void(CLI::App& sub)> setup;
};

std::vector<Command>& commands();

/// Put one of these at namespace scope in a *_command.cpp to add a subcommand.
struct CommandRegistrar {
  explicit CommandRegistrar(Command c) { commands().push_back(std::move(c)); }
};

/// Thrown from a command to exit with a message and a status (e.g. bad input = 2).
struct CommandError {
  int status;
  std::string message;
};

}  // namespace sim::cli
