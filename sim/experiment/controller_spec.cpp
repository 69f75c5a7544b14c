// SPDX-License-Identifier: MIT
#include "sim/experiment/controller_spec.hpp"

#include <fmt/core.h>

#include <array>
#include <charconv>
#include <cmath>

namespace sim::experiment {

namespace {
// The RCAC channels with an alpha: the three rate loops (shared/rcac/rcac_params.hpp).
constexpr std::array<std::string_view, 3> kRcacChannels{"PR", "RR", "YR"};
}  // namespace

std::optional<ControllerSpec> controller_by_name(std::string_view name) {
  if (name == "pid") return ControllerSpec{"pid", "PX4 PID", {{"FW_RCAC_EN", 0.0F}}};
  constexpr std::string_view kRcac = "rcac";
  if (name.substr(0, kRcac.size()) != kRcac || name.size() == kRcac.size()) return std::nullopt;
  const std::string_view digits = name.substr(kRcac.size());
  float alpha = 0.0F;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), alpha);
  if (ec != std::errc{} || end != digits.data() + digits.size()) return std::nullopt;
  if (!(std::isfinite(alpha) && alpha > 0.0F && alpha <= 1.0F)) return std::nullopt;
  ControllerSpec c{
      std::string(name), fmt::format("RCAC \u03b1={:g}", alpha), {{"FW_RCAC_EN", 1.0F}}};
  for (const std::string_view ch : kRcacChannels)
    c.params.emplace_back(fmt::format("FW_RCAC_{}_ALF", ch), alpha);
  return c;
}

std::vector<std::string> default_controller_names() {
  return {"pid", "rcac0.5", "rcac1"};
}

}  // namespace sim::experiment
