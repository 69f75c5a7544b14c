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
#include "shared/failure/failure_table.hpp"
#include "shared/failure/sensor_failure_profile.hpp"
#include "sim/cli/command_registry.hpp"
#include "sim/cli/param_overrides.hpp"
#include "sim/failure/failure_analysis.hpp"
#include "sim/failure/failure_fit_command.hpp"
#include "sim/failure/failure_input_error.hpp"
#include "sim/failure/failure_model.hpp"

namespace sim::failure_cli {
namespace {

struct Options {
  FailureModelOptions model;
  std::string sensor_profile;              ///< the joint chain: a sensor failure profile
  std::vector<std::string> sensor_params;  ///< FW_AF_SNS_* etc. over it
  std::uint64_t simulate = 0;              ///< joint chain: sampler check over this many steps
  bool json = false;
};

[[noreturn]] void bad(const std::string& what) {
  throw sim::cli::CommandError{2, what};
}

/// The sampler check's bound: with some 1,500 edges and states checked at once (1,310 edges, 184
/// states by default), 5 sigma keeps a correct sampler's chance of one false alarm near 0.1 %.
constexpr double kSamplerSigma = 5.0;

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

std::string check_sensor_params(const fc::ParamStore& store) {
  const fc::SensorFailureConfigResult r = fc::load_sensor_failure_config(store, {});
  if (r.ok()) return {};
  return fmt::format("parameter {}: {}", r.param, fc::to_string(r.error));
}

std::string sensor_effect_text(const fc::SensorFailureConfig& c, std::size_t i) {
  const fc::SensorEffect e = c.injector.effect[i];
  const double m = static_cast<double>(c.injector.magnitude[i]);
  const std::string unit(fc::failure_params_detail::kSensorRows[i].unit);
  switch (e) {
    case fc::SensorEffect::Stuck:
      return "stuck: every sample the first after onset";
    case fc::SensorEffect::Drift:
      return fmt::format("drift: {:g} {} since onset, sign drawn at onset", m, unit);
    case fc::SensorEffect::Offset:
      return fmt::format("offset: +/- {:g} {} per axis, signs drawn at onset", m, unit);
    case fc::SensorEffect::Loss:
      return "loss: no sample";
    case fc::SensorEffect::Jump:
      return fmt::format("jump: +/- {:g} {} north and east, signs drawn at onset", m, unit);
  }
  return "?";
}

/// The joint chain over actuators and sensors (`--sensor-profile`): per-component stationary
/// failed fraction and mean failure length, per-state stationary and dwell.
void run_joint(const Options& o) {
  if (!o.model.table_file.empty())
    bad("--table: a table file is an actuator-only table; "
        "it cannot be combined with --sensor-profile");
  const FailureModel model = resolve_failure_model(o.model);
  if (model.config.table == fc::FailureTableKind::Paper2023) {
    bad("--sensor-profile: the joint chain is generated from the rules (FW_AF_TABLE 0), not the "
        "2023 module's table");
  }
  fc::ParamStore store(fc::kSensorFailureParams);
  const std::string profile = o.sensor_profile.empty() ? std::string("custom") : o.sensor_profile;
  if (!o.sensor_profile.empty()) {
    const fc::SensorFailureProfile* p = fc::find_sensor_failure_profile(o.sensor_profile);
    if (p == nullptr) {
      std::string names;
      for (const fc::SensorFailureProfile& q : fc::sensor_failure_profiles()) {
        names += names.empty() ? "" : ", ";
        names += q.name;
      }
      bad(fmt::format("--sensor-profile {}: unknown profile (known: {})", o.sensor_profile, names));
    }
    (void)store.set_all(p->params);
  }
  sim::cli::apply_overrides(store, o.sensor_params, check_sensor_params);
  const fc::SensorFailureConfigResult loaded = fc::load_sensor_failure_config(store, model.config);
  if (!loaded.ok()) bad(fmt::format("{}: {}", loaded.param, fc::to_string(loaded.error)));
  const fc::SensorFailureConfig& sc = loaded.config;
  if (!sc.joint) bad("FW_AF_SNS_EN is 0: the sensors are not in the chain (actuator-only chain)");
  auto table = std::make_unique<fc::JointFailureTable>();
  const fc::FailureTableCheck c = table->build(sc.rules);
  if (!c.ok() && c.error != fc::FailureTableError::Unreachable) {
    bad(fmt::format("joint rules: {}", fc::to_string(c.error)));
  }
  std::vector<std::string> warnings = model.warnings;
  if (!c.ok()) {
    warnings.push_back(fmt::format("state {} ({}) is unreachable from ground", c.state,
                                   component_mask_name(table->mask(c.state))));
  }
  JointChainAnalysis a;
  std::optional<SamplerCheck> sampled;
  try {
    a = analyse_joint_chain(*table, model.config.step_period_us);
    if (o.simulate > 0) sampled = check_joint_sampler(*table, model.config.seed, o.simulate);
  } catch (const FailureInputError& e) {
    bad(e.what());
  }
  const std::size_t n = table->size();
  if (o.json) {
    nlohmann::ordered_json j;
    j["profile"] = model.profile;
    j["sensor_profile"] = profile;
    j["rules"] = {{"max_order", sc.rules.max_order},
                  {"max_actuators", sc.rules.max_actuators},
                  {"p_loop_ppm", sc.rules.p_loop_ppm},
                  {"p_ground_ppm", sc.rules.p_ground_ppm},
                  {"sensor_weight_ppm", sc.rules.sensor_weight_ppm}};
    nlohmann::ordered_json eff;
    for (std::size_t k = 0; k < fc::kActuatorCount; ++k)
      eff[std::string(fc::kActuatorNames[k])] = effect_text(model.config, k);
    for (std::size_t k = 0; k < fc::kSensorCount; ++k)
      eff[std::string(fc::kSensorNames[k])] = sensor_effect_text(sc, k);
    j["effects"] = eff;
    j["step_period_s"] = a.step_period_s;
    j["warnings"] = warnings;
    nlohmann::ordered_json comps = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < fc::kComponentCount; ++k) {
      comps.push_back({{"name", fc::component_name(k)},
                       {"failed_fraction", a.failed_fraction[k]},
                       {"mean_failure_s", number_or_null(a.failure_dwell_s[k])}});
    }
    j["components"] = comps;
    j["states"] = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < n; ++i) {
      j["states"].push_back({{"index", i},
                             {"name", component_mask_name(table->mask(i))},
                             {"mask", table->mask(i)},
                             {"stationary", a.stationary[i]},
                             {"dwell_s", number_or_null(a.dwell_s[i])}});
    }
    if (sampled) {
      j["sampler_check"] = {{"steps", sampled->steps},
                            {"edges", sampled->edges},
                            {"off_edges", sampled->off_edges},
                            {"worst_edge_sigma", sampled->worst_edge_sigma},
                            {"worst_occupancy_sigma", sampled->worst_occupancy_sigma}};
    }
    fmt::print("{}\n", j.dump(2));
  } else {
    for (const auto& w : warnings) fmt::print(stderr, "fwsim failure: warning: {}\n", w);
    fmt::print("Failure profile: {} (actuators), {} (sensors)\n", model.profile, profile);
    fmt::print(
        "Joint chain over actuators and sensors: {} states (at most {} components, {} "
        "actuators, one attitude-critical sensor; p_loop {:g}, p_ground {:g}, sensor weight "
        "{:g} x an actuator's)\n",
        n, sc.rules.max_order, sc.rules.max_actuators, sc.rules.p_loop_ppm * 1e-6,
        sc.rules.p_ground_ppm * 1e-6, sc.rules.sensor_weight_ppm * 1e-6);
    fmt::print("Effects:\n");
    for (std::size_t k = 0; k < fc::kActuatorCount; ++k)
      fmt::print("  {:<6} {}\n", fc::kActuatorNames[k], effect_text(model.config, k));
    for (std::size_t k = 0; k < fc::kSensorCount; ++k)
      fmt::print("  {:<6} {}\n", fc::kSensorNames[k], sensor_effect_text(sc, k));
    fmt::print("Sensor parameters:\n");
    for (std::size_t i = 0; i < store.defs().size(); ++i) {
      fmt::print("  {:<18} {:g}\n", store.defs()[i].name, store.value(i));
    }
    fmt::print("\nPer component (stationary; step every {} s):\n{:<6} {:>15} {:>16}\n",
               a.step_period_s, "", "failed_fraction", "mean_failure_s");
    for (std::size_t k = 0; k < fc::kComponentCount; ++k) {
      fmt::print("{:<6} {:>15.6f} {:>16.4f}\n", fc::component_name(k), a.failed_fraction[k],
                 a.failure_dwell_s[k]);
    }
    fmt::print("\n{:>3}  {:<22} {:>5}  {:>10}  {:>9}\n", "#", "failed", "mask", "stationary",
               "dwell_s");
    for (std::size_t i = 0; i < n; ++i) {
      fmt::print("{:>3}  {:<22} {:>5}  {:>10.6f}  {:>9.4f}\n", i,
                 component_mask_name(table->mask(i)), table->mask(i), a.stationary[i],
                 a.dwell_s[i]);
    }
    fmt::print(
        "(the {} x {} transition matrix: --json prints the states; "
        "the weights follow the rules in shared/failure/README.md)\n",
        n, n);
    if (sampled) {
      fmt::print(
          "\nSampler check: {} steps of the joint chain (seed {}): worst edge {:.2f} sigma "
          "over {} edges, worst occupancy {:.2f} sigma over {} states, {} draws off the "
          "matrix\n",
          sampled->steps, model.config.seed, sampled->worst_edge_sigma, sampled->edges,
          sampled->worst_occupancy_sigma, n, sampled->off_edges);
    }
  }
  if (sampled && (sampled->off_edges != 0 || sampled->worst_edge_sigma > kSamplerSigma ||
                  sampled->worst_occupancy_sigma > kSamplerSigma)) {
    throw sim::cli::CommandError{
        1, fmt::format("sampler check failed (bound {} sigma)", kSamplerSigma)};
  }
}

void run(const Options& o) {
  if (!o.sensor_profile.empty() || !o.sensor_params.empty()) {
    run_joint(o);
    return;
  }
  if (o.simulate > 0) bad("--simulate: checks the joint chain; give --sensor-profile");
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
      sub.add_option("--sensor-profile", o->sensor_profile,
                     "Analyse the joint chain over actuators and sensors with this sensor "
                     "failure profile (joint, drift)");
      sub.add_option("--sensor-param", o->sensor_params,
                     "NAME=VALUE, a sensor failure parameter (FW_AF_SNS_*, FW_AF_MODE_GPS, ...) "
                     "over the sensor profile (repeatable)");
      sub.add_option("--simulate", o->simulate,
                     "Joint chain: also sample this many bare steps and check the counts against "
                     "the matrix (exit 1 beyond 5 sigma)");
      sub.add_flag("--json", o->json, "Print JSON instead of text");
      CLI::App* fit = add_fit_command(sub);
      sub.callback([o, fit] {
        if (!fit->parsed()) run(*o);
      });
    }}};

}  // namespace
}  // namespace sim::failure_cli
