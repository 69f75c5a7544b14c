// SPDX-License-Identifier: MIT
#pragma once
#include <CLI/CLI.hpp>

namespace sim::failure_cli {

/// Adds `fit` under `fwsim failure`; returns it (the parent skips its own output when it ran).
CLI::App* add_fit_command(CLI::App& failure);

}  // namespace sim::failure_cli
