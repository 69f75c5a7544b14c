// SPDX-License-Identifier: MIT
#pragma once
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "shared/params/param_store.hpp"

namespace sim::cli {

/// One parsed, range-checked "NAME=VALUE" of the flight application's parameter table.
struct ParamSetting {
  std::string name;
  float value = 0.0F;
  double given = 0.0;  ///< the number as written (checked in double): what a design records
  bool operator==(const ParamSetting&) const = default;
};

/// Empty if `value` is a valid value of the parameter `name` of `defs`, else the problem in words
/// with bounds as a user reads them: "unknown parameter", "16777217 out of range [0, 16777215]",
/// "1e+50 out of range [0.1, 2.9] s", "0.5 is not an integer". The check is made in double, so a
/// value beyond the float range or one that rounds onto a bound is still reported as given.
std::string check_param_value(std::span<const fc::ParamDef> defs, std::string_view name,
                              double value);

/// Parses "NAME=VALUE" and checks it as check_param_value does. Throws CommandError{2, ...} naming
/// `what` (the option or file, e.g. "--param") and the assignment.
ParamSetting parse_param(std::span<const fc::ParamDef> defs, std::string_view assignment,
                         std::string_view what);

/// Empty if the flight application can start with these parameters (the checks across parameters,
/// e.g. FW_AF_LB_PROB + FW_AF_GS_PROB <= 1), else "parameter NAME: problem".
std::string check_app_params(const fc::ParamStore& store);

/// A check across the parameters of a store: empty, or "parameter NAME: problem".
using ParamSetCheck = std::string (*)(const fc::ParamStore&);

/// Applies "NAME=VALUE" overrides, all or nothing, then checks the whole set with `check` (by
/// default as the flight application will; a store of one module's table passes that module's
/// check). Throws CommandError{2, ...} naming the offending assignment and the problem; on any
/// error nothing was changed.
void apply_overrides(fc::ParamStore& store, const std::vector<std::string>& assignments,
                     ParamSetCheck check = check_app_params);

/// Formats a parameter value as a user reads it: integers of Int32 parameters exactly, floats in
/// the shortest form that reads back.
std::string format_param_value(const fc::ParamDef& d, double value);

}  // namespace sim::cli
