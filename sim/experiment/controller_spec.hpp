// SPDX-License-Identifier: MIT
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sim::experiment {

/// One controller of the ensemble: a name for files and tables, and the parameters that make it.
struct ControllerSpec {
  std::string name;                                   ///< file-safe: "pid", "rcac0.5", "rcac1"
  std::string label;                                  ///< for figures: "PX4 PID", "RCAC alpha=0.5"
  std::vector<std::pair<std::string, float>> params;  ///< set on top of the PX4 v1.10 defaults
};

/// "pid" (PX4 v1.10 PID, FW_RCAC_EN = 0) or "rcac<alpha>" with 0 < alpha <= 1 (FW_RCAC_EN = 1 and
/// each rate channel's FW_RCAC_{PR,RR,YR}_ALF = alpha), e.g. "rcac0.5", "rcac1". Empty for any
/// other name.
std::optional<ControllerSpec> controller_by_name(std::string_view name);

/// The paper's three: PX4 PID, RCAC alpha = 0.5, RCAC alpha = 1.
std::vector<std::string> default_controller_names();

}  // namespace sim::experiment
