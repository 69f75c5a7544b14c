// SPDX-License-Identifier: MIT
#include "sim/experiment/failure_profile_adapter.hpp"

#include "shared/failure/failure_profile.hpp"
#include "shared/failure/sensor_failure_profile.hpp"

namespace sim::experiment {

std::optional<FailureProfileView> find_profile(std::string_view name) {
  // A sensor profile (the joint chain, FW_AF_SNS_*) flies over the default actuator parameters.
  if (const fc::SensorFailureProfile* sp = fc::find_sensor_failure_profile(name)) {
    FailureProfileView v{std::string(sp->name), std::string(sp->summary), {}};
    for (const fc::ParamAssignment& a : sp->params)
      v.params.emplace_back(std::string(a.name), a.value);
    return v;
  }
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
  for (const fc::SensorFailureProfile& p : fc::sensor_failure_profiles())
    names.emplace_back(p.name);
  return names;
}

}  // namespace sim::experiment
