// SPDX-License-Identifier: MIT
#pragma once
#include <string>
#include <vector>

#include "hal/host/scripted_rc_input.hpp"

namespace sim::cli {

/// Parses the --failure-switch windows of `fwsim fly` and `fwsim hil`: each "ON_S:OFF_S" (seconds
/// of sim time, finite, 0 <= ON_S < OFF_S, nothing after the numbers) becomes one [on, off) window
/// in microseconds. Throws CommandError{2, ...} naming the option and the window.
std::vector<hal::host::ScriptedRcInput::Window> parse_switch_windows(
    const std::vector<std::string>& specs);

}  // namespace sim::cli
