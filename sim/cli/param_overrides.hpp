// SPDX-License-Identifier: MIT
#pragma once
#include <string>
#include <vector>

#include "shared/params/param_store.hpp"

namespace sim::cli {

/// Applies "NAME=VALUE" overrides, all or nothing. Throws CommandError{2, ...} naming the
/// offending assignment and the problem (unknown name, not a number, out of range [min, max]).
void apply_overrides(fc::ParamStore& store, const std::vector<std::string>& assignments);

}  // namespace sim::cli
