// SPDX-License-Identifier: MIT
// `fwsim failure`: the compound failure chain's table, matrix, stationary distribution, mean dwell
// times and per-actuator failed fractions, as text or JSON.
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <memory>
#include <string>

#include "shared/failure/failure_table.hpp"
#include "sim/cli/command_registry.hpp"
#include "sim/failure/failure_analysis.hpp"
#include "sim/failure/failure_input_error.hpp"
#include "sim/failure/failure_table_file.hpp"

namespace sim::failure_cli {
namespace {

struct Options {
  int max_order = 3;
  double p_loop = 0.3;
  double p_ground = 0.4;
  double freq_hz = 1.0;
  std::string table_file;
  bool allow_unreachable = false;
  bool json = false;
};

[[noreturn]] void bad(const std::string& what) {
  throw sim::cli::CommandError{2, what};
}

std::uint32_t to_ppm(double p, const char* option) {
  if (!std::isfinite(p) || p < 0.0 || p > 1.0)
    bad(fmt::format("{} {}: must be in [0, 1]", option, p));
  return static_cast<std::uint32_t>(std::llround(p * 1e6));
}

nlohmann::ordered_json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json();
}

void run(const Options& o) {
  fc::FailureTable table;
  std::vector<std::string> warnings;
  if (!(o.freq_hz >= 0.01 && o.freq_hz <= 100.0)) {
    bad(fmt::format("--freq {}: must be in [0.01, 100] Hz", o.freq_hz));
  }
  const auto period_us = static_cast<std::uint32_t>(std::llround(1e6 / o.freq_hz));
  if (!o.table_file.empty()) {
    try {
      LoadedFailureTable loaded = load_failure_table_file(o.table_file, o.allow_unreachable);
      table = loaded.table;
      warnings = std::move(loaded.warnings);
    } catch (const FailureInputError& e) {
      bad(e.what());
    }
  } else {
    if (o.max_order < 1 || o.max_order > 5)
      bad(fmt::format("--max-order {}: must be 1..5", o.max_order));
    const std::uint32_t loop = to_ppm(o.p_loop, "--p-loop");
    const std::uint32_t ground = to_ppm(o.p_ground, "--p-ground");
    if (loop + ground > fc::kPpmOne) {
      bad(fmt::format("--p-loop {} + --p-ground {} exceeds 1", o.p_loop, o.p_ground));
    }
    const fc::FailureTableCheck c =
        table.build_default(static_cast<std::uint8_t>(o.max_order), loop, ground);
    if (!c.ok() && c.error != fc::FailureTableError::Unreachable) {
      bad(fmt::format("failure rules: {}", fc::to_string(c.error)));
    }
    if (!c.ok())
      warnings.push_back(fmt::format("state {} ({}) is unreachable from ground", c.state,
                                     mask_name(table.mask(c.state))));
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
    j["source"] = o.table_file.empty() ? nlohmann::ordered_json{{"rules",
                                                                 {{"max_order", o.max_order},
                                                                  {"p_loop", o.p_loop},
                                                                  {"p_ground", o.p_ground}}}}
                                       : nlohmann::ordered_json{{"file", o.table_file}};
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
  if (o.table_file.empty()) {
    fmt::print("Failure table: {} states from the rules (max order {}, p_loop {}, p_ground {})\n",
               n, o.max_order, o.p_loop, o.p_ground);
  } else {
    fmt::print("Failure table: {} states from {}\n", n, o.table_file);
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
      sub.add_option("--max-order", o->max_order, "Most actuators failed at once (1..5)")
          ->capture_default_str();
      sub.add_option("--p-loop", o->p_loop, "Probability of staying in a state at a step")
          ->capture_default_str();
      sub.add_option("--p-ground", o->p_ground, "Probability of returning to ground at a step")
          ->capture_default_str();
      sub.add_option("--freq", o->freq_hz, "Chain step rate, Hz (FW_AF_TRANS_FREQ)")
          ->capture_default_str();
      sub.add_option("--table", o->table_file,
                     "User table + matrix, JSON (see sim/failure/README.md); replaces the rules");
      sub.add_flag("--allow-unreachable", o->allow_unreachable,
                   "Accept a table file with states unreachable from ground (still reported)");
      sub.add_flag("--json", o->json, "Print JSON instead of text");
      sub.callback([o] { run(*o); });
    }}};

}  // namespace
}  // namespace sim::failure_cli
