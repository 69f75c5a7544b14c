// SPDX-License-Identifier: MIT
#include "sim/experiment/failure_profile_adapter.hpp"

#include "shared/failure/failure_profile.hpp"

namespace sim::experiment {

std::optional<FailureProfileView> find_profile(std::string_view name) {
  const fc::FailureProfile* p = fc::find_failure_profile(name);
  if (p == nullptr) return std::nullopt;
  FailureProfileView v{std::string(p->name), std::string(p->summary), {}};
  for (const fc::ParamAssignment& a : p->params)
    v.params.emplace_back(std::string(a.name), a.value);
  return v;
}

std::vector<std::string> profile_names() {
  std::vector<std::string> names;
  for (const fc::FailureProfile& p : fc::failure_profiles()) names.emplace_back(p.name);
  return names;
}

}  // namespace sim::experiment
