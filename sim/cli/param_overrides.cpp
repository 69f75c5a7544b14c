// SPDX-License-Identifier: MIT
#include "sim/cli/param_overrides.hpp"

#include <fmt/core.h>

#include <charconv>

#include "sim/cli/command_registry.hpp"

namespace sim::cli {

void apply_overrides(fc::ParamStore& store, const std::vector<std::string>& assignments) {
  std::vector<fc::ParamAssignment> batch;
  batch.reserve(assignments.size());
  for (const std::string& a : assignments) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw CommandError{2, fmt::format("parameter override '{}': expected NAME=VALUE", a)};
    }
    const std::string_view name(a.data(), eq);
    const std::string_view text(a.data() + eq + 1, a.size() - eq - 1);
    float v = 0.0F;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc{} || ptr != text.data() + text.size()) {
      throw CommandError{2, fmt::format("parameter override '{}': '{}' is not a number", a, text)};
    }
    batch.push_back({name, v});
  }
  const fc::ParamBatchResult r = store.set_all(batch);
  if (r.error == fc::ParamError::None) return;
  const fc::ParamAssignment& bad = batch[r.index];
  std::string detail;
  if (const auto i = store.find(bad.name); i && r.error == fc::ParamError::OutOfRange) {
    const fc::ParamDef& d = store.defs()[*i];
    detail = fmt::format(" [{:g}, {:g}]", d.min, d.max);
  }
  throw CommandError{2, fmt::format("parameter {} = {:g}: {}{}; nothing was changed", bad.name,
                                    bad.value, fc::to_string(r.error), detail)};
}

}  // namespace sim::cli
