// SPDX-License-Identifier: MIT
// `fwsim failure`: the compound failure chain's table, matrix, stationary distribution, mean dwell
// times and per-actuator failed fractions, as text or JSON.
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "shared/failure/failure_config.hpp"
#include "shared/failure/failure_params.hpp"
#include "shared/failure/failure_profile.hpp"
#include "shared/failure/failure_system.hpp"
#include "shared/failure/failure_table.hpp"
#include "sim/cli/command_registry.hpp"
#include "sim/cli/param_overrides.hpp"
#include "sim/failure/failure_analysis.hpp"
#include "sim/failure/failure_input_error.hpp"
#include "sim/failure/failure_table_file.hpp"

namespace sim::failure_cli {
namespace {

struct Options {
  std::string profile;              // empty: the defaults (the "physical" profile)
  std::vector<std::string> params;  // NAME=VALUE over the profile
  std::string table_file;
  bool allow_unreachable = false;
  bool json = false;
};

[[noreturn]] void bad(const std::string& what) {
  throw sim::cli::CommandError{2, what};
}

nlohmann::ordered_json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json();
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

fc::ParamStore failure_params(const Options& o) {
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
  return store;
}

/// "hard-over (sign drawn at onset)" etc. for index k.
std::string effect_text(const fc::FailureConfig& c, std::size_t k) {
  const fc::FailureEffect e = c.effect[k];
  const std::string name(fc::to_string(e));
  switch (e) {
    case fc::FailureEffect::Hold:
      return name + ": stuck at the command at onset";
    case fc::FailureEffect::Zero:
      return name + (k == fc::index_of(fc::Actuator::Thr) ? ": 0 (motor off)" : ": 0 (neutral)");
    case fc::FailureEffect::Value:
      return fmt::format("{}: stuck at {:g}", name, c.value[k]);
    case fc::FailureEffect::HardOver:
      return name + (k == fc::index_of(fc::Actuator::Thr)
                         ? ": 1 or 0, drawn at onset"
                         : ": +1 or -1 (travel limit), sign drawn at onset");
    case fc::FailureEffect::Random:
      return fmt::format("{}: uniform within +/- {:g} of half travel, drawn at onset", name,
                         static_cast<double>(c.stuck_frac_q16) / 65536.0);
    case fc::FailureEffect::Loe:
      return fmt::format("{}: output = {:g} x command", name, c.loe_k);
  }
  return name;
}

void run(const Options& o) {
  const fc::ParamStore store = failure_params(o);
  const fc::FailureConfigResult loaded_config = fc::load_failure_config(store);
  if (!loaded_config.ok()) {
    bad(fmt::format("{}: {}", loaded_config.param, fc::to_string(loaded_config.error)));
  }
  const fc::FailureConfig& config = loaded_config.config;
  const std::string profile = profile_in_force(store);
  fc::FailureTable table;
  std::vector<std::string> warnings;
  const std::uint32_t period_us = config.step_period_us;
  const auto warn_unreachable = [&](const fc::FailureTableCheck& c) {
    if (!c.ok())
      warnings.push_back(fmt::format("state {} ({}) is unreachable from ground", c.state,
                                     mask_name(table.mask(c.state))));
  };
  if (!o.table_file.empty()) {
    try {
      LoadedFailureTable loaded = load_failure_table_file(o.table_file, o.allow_unreachable);
      table = loaded.table;
      warnings = std::move(loaded.warnings);
    } catch (const FailureInputError& e) {
      bad(e.what());
    }
  } else if (config.table == fc::FailureTableKind::Paper2023) {
    const fc::FailureTableCheck c = table.build_paper2023(config.p_loop_ppm, config.p_ground_ppm);
    if (!c.ok() && c.error != fc::FailureTableError::Unreachable) {
      bad(fmt::format("failure table: {}", fc::to_string(c.error)));
    }
    warn_unreachable(c);
  } else {
    const fc::FailureTableCheck c =
        table.build_default(config.max_order, config.p_loop_ppm, config.p_ground_ppm);
    if (!c.ok() && c.error != fc::FailureTableError::Unreachable) {
      bad(fmt::format("failure rules: {}", fc::to_string(c.error)));
    }
    warn_unreachable(c);
  }

  ChainAnalysis a;
  try {
    a = analyse_chain(table, period_us);
  } catch (const FailureInputError& e) {
    bad(e.what());
  }
  const std::size_t n = table.size();

  if (o.json) {
    nlohmann::ordered_json j;
    j["profile"] = profile;
    j["injection_point"] = fc::to_string(config.inject);
    j["source"] = !o.table_file.empty() ? nlohmann::ordered_json{{"file", o.table_file}}
                  : config.table == fc::FailureTableKind::Paper2023
                      ? nlohmann::ordered_json{{"paper2023",
                                                {{"p_loop", store.get("FW_AF_LB_PROB")},
                                                 {"p_ground", store.get("FW_AF_GS_PROB")}}}}
                      : nlohmann::ordered_json{{"rules",
                                                {{"max_order", config.max_order},
                                                 {"p_loop", store.get("FW_AF_LB_PROB")},
                                                 {"p_ground", store.get("FW_AF_GS_PROB")}}}};
    nlohmann::ordered_json effects;
    for (std::size_t k = 0; k < fc::kActuatorCount; ++k)
      effects[std::string(fc::kActuatorNames[k])] = effect_text(config, k);
    j["effects"] = effects;
    nlohmann::ordered_json params;
    for (std::size_t i = 0; i < store.defs().size(); ++i)
      params[std::string(store.defs()[i].name)] = store.value(i);
    j["params"] = params;
    j["actuators"] = fc::kActuatorNames;
    j["step_period_s"] = a.step_period_s;
    j["warnings"] = warnings;
    j["states"] = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < n; ++i) {
      nlohmann::ordered_json acts = nlohmann::ordered_json::array();
      for (std::size_t k = 0; k < fc::kActuatorCount; ++k) {
        if ((table.mask(i) >> k) & 1U) acts.push_back(fc::kActuatorNames[k]);
      }
      std::vector<std::uint64_t> w(n);
      for (std::size_t c = 0; c < n; ++c) w[c] = table.weight(i, c);
      j["states"].push_back({{"index", i},
                             {"name", mask_name(table.mask(i))},
                             {"actuators", acts},
                             {"mask", table.mask(i)},
                             {"reachable", ((a.reachable >> i) & 1U) != 0},
                             {"stationary", a.stationary[i]},
                             {"dwell_s", number_or_null(a.dwell_s[i])},
                             {"weights_2e32", w}});
    }
    nlohmann::ordered_json m = nlohmann::ordered_json::array();
    for (std::size_t r = 0; r < n; ++r) {
      nlohmann::ordered_json row = nlohmann::ordered_json::array();
      for (std::size_t c = 0; c < n; ++c) row.push_back(a.matrix(r, c));
      m.push_back(row);
    }
    j["matrix"] = m;
    nlohmann::ordered_json ff;
    for (std::size_t k = 0; k < fc::kActuatorCount; ++k)
      ff[std::string(fc::kActuatorNames[k])] = a.failed_fraction[k];
    j["failed_fraction"] = ff;
    fmt::print("{}\n", j.dump(2));
    return;
  }

  for (const auto& w : warnings) fmt::print(stderr, "fwsim failure: warning: {}\n", w);
  fmt::print("Failure profile: {}\n", profile);
  fmt::print("Injection point: {}\n", config.inject == fc::FailureInjectionPoint::Actuator
                                          ? "actuator (after the mixer)"
                                          : "channel (roll, pitch, yaw, throttle, flaps before "
                                            "the mixer; mask bit i = channel i)");
  fmt::print("Effect per {}:\n", config.inject == fc::FailureInjectionPoint::Actuator
                                     ? "actuator"
                                     : "mask bit (channel)");
  constexpr std::array<const char*, fc::kActuatorCount> kChannel{"roll", "pitch", "yaw", "throttle",
                                                                 "flaps (none)"};
  for (std::size_t k = 0; k < fc::kActuatorCount; ++k) {
    fmt::print("  {:<6}{} {}\n", fc::kActuatorNames[k],
               config.inject == fc::FailureInjectionPoint::Channel
                   ? fmt::format(" -> {:<12}", kChannel[k])
                   : std::string(),
               effect_text(config, k));
  }
  fmt::print("Parameters:\n");
  for (std::size_t i = 0; i < store.defs().size(); ++i) {
    fmt::print("  {:<18} {:g}\n", store.defs()[i].name, store.value(i));
  }
  if (!o.table_file.empty()) {
    fmt::print("\nFailure table: {} states from {}\n", n, o.table_file);
  } else if (config.table == fc::FailureTableKind::Paper2023) {
    fmt::print("\nFailure table: the 2023 module's {} states (p_loop {}, p_ground {})\n", n,
               store.get("FW_AF_LB_PROB"), store.get("FW_AF_GS_PROB"));
  } else {
    fmt::print("\nFailure table: {} states from the rules (max order {}, p_loop {}, p_ground {})\n",
               n, config.max_order, store.get("FW_AF_LB_PROB"), store.get("FW_AF_GS_PROB"));
  }
  fmt::print("\n{:>3}  {:<16} {:>5}  {:>10}  {:>9}\n", "#", "failed", "mask", "stationary",
             "dwell_s");
  for (std::size_t i = 0; i < n; ++i) {
    fmt::print("{:>3}  {:<16} {:>5}  {:>10.6f}  {:>9.4f}{}\n", i, mask_name(table.mask(i)),
               table.mask(i), a.stationary[i], a.dwell_s[i],
               ((a.reachable >> i) & 1U) ? "" : "  (unreachable)");
  }
  fmt::print("\nTransition matrix (row = from, column = to; step every {} s):\n     ",
             a.step_period_s);
  for (std::size_t c = 0; c < n; ++c) fmt::print(" {:>6}", c);
  fmt::print("\n");
  for (std::size_t r = 0; r < n; ++r) {
    fmt::print("{:>4} ", r);
    for (std::size_t c = 0; c < n; ++c) {
      if (a.matrix(r, c) == 0.0) {
        fmt::print(" {:>6}", ".");
      } else {
        fmt::print(" {:>6.4f}", a.matrix(r, c));
      }
    }
    fmt::print("\n");
  }
  fmt::print("\nFraction of time each actuator is failed (stationary):\n");
  for (std::size_t k = 0; k < fc::kActuatorCount; ++k) {
    fmt::print("  {:<6} {:.6f}\n", fc::kActuatorNames[k], a.failed_fraction[k]);
  }
}

const sim::cli::CommandRegistrar kRegistrar{sim::cli::Command{
    "failure",
    "Compound failure chain: table, matrix, stationary distribution, dwell, failed fractions",
    [](CLI::App& sub) {
      auto o = std::make_shared<Options>();
      sub.add_option("--failure-profile", o->profile,
                     "Named failure profile over the defaults (physical, lock, paper2023)");
      sub.add_option("--param", o->params,
                     "NAME=VALUE, a FW_AF_* parameter over the profile (repeatable)");
      sub.add_option("--table", o->table_file,
                     "User table + matrix, JSON (see sim/failure/README.md); replaces the rules");
      sub.add_flag("--allow-unreachable", o->allow_unreachable,
                   "Accept a table file with states unreachable from ground (still reported)");
      sub.add_flag("--json", o->json, "Print JSON instead of text");
      sub.callback([o] { run(*o); });
    }}};

}  // namespace
}  // namespace sim::failure_cli
