// SPDX-License-Identifier: MIT
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/experiment/experiment_design.hpp"

namespace sim::experiment {

/// A named failure profile as the experiment uses it: parameter values applied on top of the
/// defaults in a failure condition. The one place that reads the failure library's profiles.
struct FailureProfileView {
  std::string name;
  std::string summary;
  ParamList params;
};

std::optional<FailureProfileView> find_profile(std::string_view name);
/// Every profile name, for error messages.
std::vector<std::string> profile_names();

}  // namespace sim::experiment
