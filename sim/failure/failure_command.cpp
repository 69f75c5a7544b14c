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
#include "shared/failure/failure_table.hpp"
#include "sim/cli/command_registry.hpp"
#include "sim/failure/failure_analysis.hpp"
#include "sim/failure/failure_fit_command.hpp"
#include "sim/failure/failure_input_error.hpp"
#include "sim/failure/failure_model.hpp"

namespace sim::failure_cli {
namespace {

struct Options {
  FailureModelOptions model;
  bool json = false;
};

[[noreturn]] void bad(const std::string& what) {
  throw sim::cli::CommandError{2, what};
}

nlohmann::ordered_json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json();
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
  const FailureModel model = resolve_failure_model(o.model);
  const fc::ParamStore& store = model.store;
  const fc::FailureConfig& config = model.config;
  const std::string& profile = model.profile;
  const fc::FailureTable& table = model.table;
  const std::vector<std::string>& warnings = model.warnings;
  const std::uint32_t period_us = config.step_period_us;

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
    j["source"] = !o.model.table_file.empty() ? nlohmann::ordered_json{{"file", o.model.table_file}}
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
  if (!o.model.table_file.empty()) {
    fmt::print("\nFailure table: {} states from {}\n", n, o.model.table_file);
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
      sub.add_option("--failure-profile", o->model.profile,
                     "Named failure profile over the defaults (physical, lock, paper2023)");
      sub.add_option("--param", o->model.params,
                     "NAME=VALUE, a FW_AF_* parameter over the profile (repeatable)");
      sub.add_option("--table", o->model.table_file,
                     "User table + matrix, JSON (see sim/failure/README.md); replaces the rules");
      sub.add_flag("--allow-unreachable", o->model.allow_unreachable,
                   "Accept a table file with states unreachable from ground (still reported)");
      sub.add_flag("--json", o->json, "Print JSON instead of text");
      CLI::App* fit = add_fit_command(sub);
      sub.callback([o, fit] {
        if (!fit->parsed()) run(*o);
      });
    }}};

}  // namespace
}  // namespace sim::failure_cli
