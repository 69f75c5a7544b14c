// SPDX-License-Identifier: MIT
#include "sim/cli/switch_windows.hpp"

#include <cctype>
#include <cmath>
#include <cstddef>
#include <stdexcept>

#include "sim/cli/command_registry.hpp"

namespace sim::cli {
namespace {

/// The whole of `text` as a double, or false (empty, trailing characters, out of range).
bool parse_seconds(const std::string& text, double& out) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front()))) return false;
  try {
    std::size_t used = 0;
    out = std::stod(text, &used);
    return used == text.size();
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

std::vector<hal::host::ScriptedRcInput::Window> parse_switch_windows(
    const std::vector<std::string>& specs) {
  // A window past this is past any flight (and its microseconds fit in 64 bits).
  constexpr double kMaxSeconds = 1e9;
  std::vector<hal::host::ScriptedRcInput::Window> out;
  for (const std::string& s : specs) {
    const auto colon = s.find(':');
    double on = 0.0;
    double off = 0.0;
    if (colon == std::string::npos || !parse_seconds(s.substr(0, colon), on) ||
        !parse_seconds(s.substr(colon + 1), off)) {
      throw CommandError{2, "--failure-switch '" + s + "': expected ON_S:OFF_S, e.g. 60:120"};
    }
    if (!(std::isfinite(on) && std::isfinite(off) && on >= 0.0 && off > on && off <= kMaxSeconds)) {
      throw CommandError{2, "--failure-switch '" + s + "': need 0 <= ON_S < OFF_S <= 1e9 s"};
    }
    out.push_back({static_cast<std::uint64_t>(std::llround(on * 1e6)),
                   static_cast<std::uint64_t>(std::llround(off * 1e6))});
  }
  return out;
}

}  // namespace sim::cli
