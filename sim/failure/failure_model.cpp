// SPDX-License-Identifier: MIT
#include "sim/failure/failure_model.hpp"

#include <fmt/core.h>

#include <memory>

#include "shared/failure/failure_params.hpp"
#include "shared/failure/failure_profile.hpp"
#include "shared/failure/failure_system.hpp"
#include "sim/cli/command_registry.hpp"
#include "sim/cli/param_overrides.hpp"
#include "sim/failure/failure_analysis.hpp"
#include "sim/failure/failure_input_error.hpp"
#include "sim/failure/failure_table_file.hpp"

namespace sim {
namespace {

[[noreturn]] void bad(const std::string& what) {
  throw sim::cli::CommandError{2, what};
}

/// The profile whose every value the store holds, or "custom".
std::string profile_in_force(const fc::ParamStore& store) {
  for (const fc::FailureProfile& p : fc::failure_profiles()) {
    bool all = true;
    for (const fc::ParamAssignment& a : p.params) all = all && store.get(a.name) == a.value;
    if (all) return std::string(p.name);
  }
  return "custom";
}

/// The failure module's own check across its parameters (a store of kFailureParams only).
std::string check_failure_params(const fc::ParamStore& store) {
  const fc::FailureConfigResult r = fc::load_failure_config(store);
  if (r.ok()) return {};
  return fmt::format("parameter {}: {}", r.param, fc::to_string(r.error));
}

}  // namespace

FailureModel resolve_failure_model(const FailureModelOptions& o) {
  fc::ParamStore store(fc::kFailureParams);
  if (!o.profile.empty()) {
    const fc::FailureProfile* p = fc::find_failure_profile(o.profile);
    if (p == nullptr) {
      std::string names;
      for (const fc::FailureProfile& q : fc::failure_profiles()) {
        names += names.empty() ? "" : ", ";
        names += q.name;
      }
      bad(fmt::format("--failure-profile {}: unknown profile (known: {})", o.profile, names));
    }
    (void)store.set_all(p->params);  // profiles hold in-range values (checked by a unit test)
  }
  sim::cli::apply_overrides(store, o.params, check_failure_params);
  const fc::FailureConfigResult loaded = fc::load_failure_config(store);
  if (!loaded.ok()) bad(fmt::format("{}: {}", loaded.param, fc::to_string(loaded.error)));

  FailureModel m{store, loaded.config, fc::FailureTable{}, profile_in_force(store), {}};
  if (!o.table_file.empty()) {
    try {
      LoadedFailureTable t = load_failure_table_file(o.table_file, o.allow_unreachable);
      m.table = t.table;
      m.warnings = std::move(t.warnings);
    } catch (const FailureInputError& e) {
      bad(e.what());
    }
    return m;
  }
  // The table the flight code flies: FailureSystem builds it from the same configuration.
  auto system = std::make_unique<fc::FailureSystem>();
  const fc::FailureTableCheck c = system->configure(m.config);
  if (!c.ok() && c.error != fc::FailureTableError::Unreachable) {
    bad(fmt::format("failure {}: {}",
                    m.config.table == fc::FailureTableKind::Paper2023 ? "table" : "rules",
                    fc::to_string(c.error)));
  }
  m.table = system->table();
  if (!c.ok()) {
    m.warnings.push_back(fmt::format("state {} ({}) is unreachable from ground", c.state,
                                     mask_name(m.table.mask(c.state))));
  }
  return m;
}

}  // namespace sim
