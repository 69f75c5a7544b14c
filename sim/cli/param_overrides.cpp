// SPDX-License-Identifier: MIT
#include "sim/cli/param_overrides.hpp"

#include <fmt/core.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "firmware/app/app_config.hpp"
#include "sim/cli/command_registry.hpp"

namespace sim::cli {

namespace {
const fc::ParamDef* find_def(std::span<const fc::ParamDef> defs, std::string_view name) {
  for (const fc::ParamDef& d : defs) {
    if (d.name == name) return &d;
  }
  return nullptr;
}
}  // namespace

std::string format_param_value(const fc::ParamDef& d, double value) {
  if (d.type == fc::ParamType::Int32 && std::nearbyint(value) == value && std::fabs(value) < 1e15) {
    return fmt::format("{}", static_cast<long long>(value));
  }
  // Bounds are floats: print the float's shortest form, so 0.1F reads "0.1", not 0.100000001.
  if (std::isfinite(value) && static_cast<double>(static_cast<float>(value)) == value) {
    return fmt::format("{}", static_cast<float>(value));
  }
  return fmt::format("{}", value);
}

std::string check_param_value(std::span<const fc::ParamDef> defs, std::string_view name,
                              double value) {
  const fc::ParamDef* d = find_def(defs, name);
  if (d == nullptr) return "unknown parameter (see `fwsim params`)";
  if (!std::isfinite(value)) return "not a finite number";
  const std::string unit = d->unit.empty() ? std::string() : " " + std::string(d->unit);
  // The store holds floats: compare the float the value becomes (so "0.1" meets a bound of 0.1F),
  // but only once it fits a float at all (1e50 does not).
  const bool fits = std::fabs(value) <= static_cast<double>(std::numeric_limits<float>::max());
  const float as_float = fits ? static_cast<float>(value) : 0.0F;
  if (!fits || as_float < d->min || as_float > d->max) {
    return fmt::format("{} out of range [{}, {}]{}", format_param_value(*d, value),
                       format_param_value(*d, static_cast<double>(d->min)),
                       format_param_value(*d, static_cast<double>(d->max)), unit);
  }
  if (d->type == fc::ParamType::Int32 && std::nearbyint(value) != value) {
    return fmt::format("{} is not an integer", format_param_value(*d, value));
  }
  return {};
}

ParamSetting parse_param(std::span<const fc::ParamDef> defs, std::string_view a,
                         std::string_view what) {
  const auto eq = a.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw CommandError{2, fmt::format("{} '{}': expected NAME=VALUE, e.g. FW_RR_P=0.05", what, a)};
  }
  const std::string_view name = a.substr(0, eq);
  const std::string_view text = a.substr(eq + 1);
  double v = 0.0;
  const char* b = text.data();
  const char* e = b + text.size();
  if (b != e && *b == '+') ++b;  // from_chars takes no '+'
  const auto [ptr, ec] = std::from_chars(b, e, v);
  if (text.empty() || ptr != e || (ec != std::errc{} && ec != std::errc::result_out_of_range)) {
    throw CommandError{2, fmt::format("{} '{}': '{}' is not a number", what, a, text)};
  }
  if (ec == std::errc::result_out_of_range) {
    // Beyond the double range (1e400) or below its smallest magnitude: say so, with the bounds.
    // strtod says which: +-HUGE_VAL for an overflow, a (sub)normal or 0 for an underflow.
    v = std::strtod(std::string(text).c_str(), nullptr);
    if (std::isinf(v)) {
      const fc::ParamDef* d = find_def(defs, name);
      if (d == nullptr)
        throw CommandError{2,
                           fmt::format("{} '{}': unknown parameter (see `fwsim params`)", what, a)};
      const std::string unit = d->unit.empty() ? std::string() : " " + std::string(d->unit);
      throw CommandError{2, fmt::format("{} '{}': {} out of range [{}, {}]{}", what, a, text,
                                        format_param_value(*d, static_cast<double>(d->min)),
                                        format_param_value(*d, static_cast<double>(d->max)), unit)};
    }
  }
  if (const std::string bad = check_param_value(defs, name, v); !bad.empty()) {
    throw CommandError{2, fmt::format("{} '{}': {}", what, a, bad)};
  }
  return ParamSetting{std::string(name), static_cast<float>(v), v};
}

std::string check_app_params(const fc::ParamStore& store) {
  const fw::AppConfigResult cfg = fw::load_app_config(store);
  if (cfg.ok()) return {};
  return fmt::format("parameter {}: {}", cfg.param, cfg.reason);
}

void apply_overrides(fc::ParamStore& store, const std::vector<std::string>& assignments,
                     ParamSetCheck check) {
  std::vector<ParamSetting> parsed;
  parsed.reserve(assignments.size());
  for (const std::string& a : assignments)
    parsed.push_back(parse_param(store.defs(), a, "--param"));
  fc::ParamStore trial = store;
  for (const ParamSetting& p : parsed) {
    const fc::ParamError e = trial.set(p.name, p.value);
    if (e != fc::ParamError::None) {  // parse_param checked it: only a table mismatch gets here
      throw CommandError{2, fmt::format("--param {}: {}", p.name, fc::to_string(e))};
    }
  }
  if (const std::string bad = check(trial); !bad.empty()) {
    throw CommandError{2, fmt::format("--param: {}; nothing was changed", bad)};
  }
  store = trial;
}

}  // namespace sim::cli
