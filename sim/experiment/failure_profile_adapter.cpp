// SPDX-License-Identifier: MIT
#include "sim/experiment/failure_profile_adapter.hpp"

#include <array>

#include "shared/core/actuator.hpp"

namespace sim::experiment {

namespace {
// Until the failure library's profile table (fc::failure_profiles()) is part of this tree, the
// one profile it has today: every actuator locks in place (FW_AF_MODE_<ACT> = hold), which is
// also the parameter default.
FailureProfileView lock_profile() {
  FailureProfileView p{
      "lock", "every failed actuator stays where it was at onset (lock-in-place)", {}};
  for (const std::string_view a : fc::kActuatorNames)
    p.params.emplace_back("FW_AF_MODE_" + std::string(a), 0.0);
  return p;
}
}  // namespace

std::optional<FailureProfileView> find_profile(std::string_view name) {
  if (name == "lock") return lock_profile();
  return std::nullopt;
}

std::vector<std::string> profile_names() {
  return {"lock"};
}

}  // namespace sim::experiment
