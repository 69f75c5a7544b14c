// SPDX-License-Identifier: MIT
#pragma once
#include <string>
#include <vector>

#include "shared/failure/failure_config.hpp"
#include "shared/failure/failure_table.hpp"
#include "shared/params/param_store.hpp"

namespace sim {

/// What `fwsim failure` and `fwsim failure fit` are told about the failure model.
struct FailureModelOptions {
  std::string profile;              ///< empty: the FW_AF_* defaults (the "physical" profile)
  std::vector<std::string> params;  ///< NAME=VALUE over the profile
  std::string table_file;           ///< a user table instead of the configured one
  bool allow_unreachable = false;
};

/// The failure model in force: the parameters (the FW_AF_* table's defaults, the profile, the
/// overrides, checked by the failure module's own rules), the configuration the flight code loads
/// from them (fc::load_failure_config: the same integer probabilities), and the table the flight
/// code flies (fc::FailureSystem::configure builds it), or the user's table file.
struct FailureModel {
  fc::ParamStore store;
  fc::FailureConfig config;
  fc::FailureTable table;
  std::string profile;  ///< the profile whose every value holds, or "custom"
  std::vector<std::string> warnings;
};

/// Throws sim::cli::CommandError{2, ...} naming the option and the problem.
FailureModel resolve_failure_model(const FailureModelOptions& o);

}  // namespace sim
