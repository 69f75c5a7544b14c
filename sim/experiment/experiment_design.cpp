// SPDX-License-Identifier: MIT
#include "sim/experiment/experiment_design.hpp"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <charconv>
#include <cmath>
#include <map>
#include <stdexcept>

#include "firmware/app/param_table.hpp"
#include "sim/cli/param_overrides.hpp"
#include "sim/experiment/controller_spec.hpp"
#include "sim/experiment/failure_profile_adapter.hpp"
#include "sim/experiment/json_field.hpp"
#include "sim/sitl/environment_limits.hpp"
#include "sim/sitl/flight_app_autopilot.hpp"

namespace sim::experiment {

std::vector<ConditionDef> default_conditions() {
  return {ConditionDef{"clean", false, "", {}, ""}, ConditionDef{"failure", true, "", {}, ""}};
}

std::vector<ControllerDef> builtin_controllers(const std::vector<std::string>& names) {
  std::vector<ControllerDef> out;
  for (const std::string& n : names) out.push_back(ControllerDef{n, "", {}});
  return out;
}

ParamList canonical_params(const ParamList& l) {
  std::map<std::string, double> m;
  for (const auto& [n, v] : l) m[n] = v;
  return ParamList(m.begin(), m.end());
}

ExperimentDesign default_design(bool quick) {
  ExperimentDesign d;
  d.controllers = builtin_controllers(default_controller_names());
  d.conditions = default_conditions();
  if (quick) {
    d.seed_count = 1;
    d.plan = "rect";
    d.duration_s = 240.0;
    d.failure_on_s = 40.0;
  }
  return d;
}

namespace {

std::string value_text(double v) {
  return fmt::format("{}", v);
}

const SweepDef* sweep_applies(const SweepDef& s, const std::string& controller) {
  if (s.controllers.empty()) return &s;
  for (const std::string& c : s.controllers) {
    if (c == controller) return &s;
  }
  return nullptr;
}

bool file_safe(std::string_view name) {
  if (name.empty()) return false;
  for (const char ch : name) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                    (ch >= '0' && ch <= '9') || ch == '.' || ch == '-';
    if (!ok) return false;
  }
  return true;
}

}  // namespace

std::vector<ResolvedController> resolve_controllers(const ExperimentDesign& d) {
  std::vector<ResolvedController> out;
  for (const ControllerDef& c : d.controllers) {
    const std::optional<ControllerSpec> base = controller_by_name(c.base.empty() ? c.name : c.base);
    if (!base) continue;  // validate() reports it
    ResolvedController r{c.name, c.base.empty() ? base->label : c.name, {}};
    for (const auto& [name, value] : base->params)
      r.params.emplace_back(name, static_cast<double>(value));
    for (const auto& p : c.params) r.params.push_back(p);
    std::vector<ResolvedController> variants{r};
    for (const SweepDef& s : d.sweeps) {
      if (!sweep_applies(s, c.name)) continue;
      std::vector<ResolvedController> next;
      for (const ResolvedController& v : variants) {
        for (const double x : s.values) {
          ResolvedController w = v;
          w.name += fmt::format("+{}={}", s.param, value_text(x));
          w.label += fmt::format(" {}={}", s.param, value_text(x));
          w.params.emplace_back(s.param, x);
          next.push_back(std::move(w));
        }
      }
      variants = std::move(next);
    }
    for (ResolvedController& v : variants) out.push_back(std::move(v));
  }
  return out;
}

std::size_t reference_index(const ExperimentDesign& d, const std::vector<ResolvedController>& rc) {
  const std::string want = d.reference.empty() ? "pid" : d.reference;
  for (std::size_t i = 0; i < rc.size(); ++i) {
    if (rc[i].name == want) return i;
  }
  return 0;
}

std::optional<std::size_t> clean_condition(const ExperimentDesign& d) {
  for (std::size_t k = 0; k < d.conditions.size(); ++k) {
    if (!d.conditions[k].failure) return k;
  }
  return std::nullopt;
}

ParamList flight_params(const ExperimentDesign& d, const ResolvedController& c, std::size_t k) {
  ParamList out = d.params;
  out.insert(out.end(), c.params.begin(), c.params.end());
  const ConditionDef& cond = d.conditions.at(k);
  if (!cond.profile.empty()) {
    if (const std::optional<FailureProfileView> p = find_profile(cond.profile)) {
      out.insert(out.end(), p->params.begin(), p->params.end());
    }
  }
  out.insert(out.end(), cond.params.begin(), cond.params.end());
  return out;
}

namespace {

std::string check_params(const ParamList& l, std::string_view where) {
  for (const auto& [name, value] : l) {
    if (name == "FW_AF_SEED") {
      return fmt::format(
          "{}: FW_AF_SEED is derived from each flight's seed (set the seeds instead)", where);
    }
    if (const std::string bad = cli::check_param_value(fw::kParamTable, name, value);
        !bad.empty()) {
      return fmt::format("{}: {} = {}: {}", where, name, value_text(value), bad);
    }
  }
  return {};
}

}  // namespace

std::string validate(const ExperimentDesign& d) {
  if (d.controllers.empty()) return "controllers: none given";
  for (std::size_t i = 0; i < d.controllers.size(); ++i) {
    const ControllerDef& c = d.controllers[i];
    if (c.base.empty() && !controller_by_name(c.name)) {
      return fmt::format(
          "controllers: unknown controller '{}' (pid, or rcac<alpha> with 0 < alpha <= 1, e.g. "
          "rcac0.5; "
          "or give a named controller a base)",
          c.name);
    }
    if (!c.base.empty() && !controller_by_name(c.base)) {
      return fmt::format(
          "controller '{}': unknown base '{}' (pid, or rcac<alpha> with 0 < alpha <= 1)", c.name,
          c.base);
    }
    if (!file_safe(c.name)) {
      return fmt::format("controller '{}': a name is letters, digits, '.' and '-' (it names files)",
                         c.name);
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (d.controllers[j].name == c.name)
        return fmt::format("controllers: '{}' given twice", c.name);
    }
    if (std::string bad = check_params(c.params, fmt::format("controller '{}'", c.name));
        !bad.empty())
      return bad;
  }
  if (d.conditions.empty()) return "conditions: none given";
  for (std::size_t i = 0; i < d.conditions.size(); ++i) {
    const ConditionDef& c = d.conditions[i];
    if (!file_safe(c.name)) {
      return fmt::format("condition '{}': a name is letters, digits, '.' and '-' (it names files)",
                         c.name);
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (d.conditions[j].name == c.name)
        return fmt::format("conditions: '{}' given twice", c.name);
    }
    if (!c.profile.empty() && !find_profile(c.profile)) {
      return fmt::format("condition '{}': unknown failure profile '{}' (known: {})", c.name,
                         c.profile, fmt::join(profile_names(), ", "));
    }
    if (!c.failure_table.empty() && !c.failure) {
      return fmt::format(
          "condition '{}': a failure table needs the failure switch (failure = true)", c.name);
    }
    if (!c.profile.empty() && !c.failure) {
      return fmt::format(
          "condition '{}': a failure profile needs the failure switch (failure = true)", c.name);
    }
    if (std::string bad = check_params(c.params, fmt::format("condition '{}'", c.name));
        !bad.empty())
      return bad;
  }
  if (std::string bad = check_params(d.params, "param"); !bad.empty()) return bad;
  for (const SweepDef& s : d.sweeps) {
    if (s.values.empty()) return fmt::format("sweep of '{}': no values", s.param);
    for (std::size_t i = 0; i < s.values.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (s.values[i] == s.values[j])
          return fmt::format("sweep of '{}': {} given twice", s.param, value_text(s.values[i]));
      }
    }
    for (const double v : s.values) {
      if (std::string bad = check_params({{s.param, v}}, "sweep"); !bad.empty()) return bad;
    }
    for (const std::string& c : s.controllers) {
      bool found = false;
      for (const ControllerDef& k : d.controllers) found = found || k.name == c;
      if (!found) return fmt::format("sweep of '{}': unknown controller '{}'", s.param, c);
    }
  }
  if (d.seed_count == 0) return "seeds: need at least one";
  if (d.seed_count > kMaxSeeds)
    return fmt::format("seeds: {} is more than {}", d.seed_count, kMaxSeeds);
  const std::vector<ResolvedController> rc = resolve_controllers(d);
  for (std::size_t i = 0; i < rc.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (rc[i].name == rc[j].name)
        return fmt::format("controllers: configuration '{}' twice", rc[i].name);
    }
  }
  const double flights =
      static_cast<double>(rc.size()) * static_cast<double>(d.conditions.size()) * d.seed_count;
  if (flights > static_cast<double>(kMaxFlights)) {
    return fmt::format(
        "seeds: {} configurations x {} conditions x {} seeds = {:.0f} flights, more than {}",
        rc.size(), d.conditions.size(), d.seed_count, flights, kMaxFlights);
  }
  if (d.first_seed > UINT64_MAX - d.seed_count)
    return "first-seed: first seed + seeds overflows 64 bits";
  if (!d.reference.empty()) {
    bool found = false;
    for (const ResolvedController& r : rc) found = found || r.name == d.reference;
    if (!found) return fmt::format("reference: '{}' is not one of the configurations", d.reference);
  }
  if (d.plan.empty()) return "plan: empty";
  if (!(std::isfinite(d.duration_s) && d.duration_s > 0.0 && d.duration_s <= 86400.0)) {
    return "duration: must be in (0, 86400] s";
  }
  if (!(std::isfinite(d.failure_on_s) && d.failure_on_s >= 0.0 && d.failure_on_s < d.duration_s)) {
    return "failure-on: must be in [0, duration) s";
  }
  if (!(std::isfinite(d.wind_north_m_s) && std::isfinite(d.wind_east_m_s) &&
        std::hypot(d.wind_north_m_s, d.wind_east_m_s) <= sitl::kMaxWind_m_s)) {
    return fmt::format("wind: {} {} m/s: the speed must be at most {} m/s (FW_AIRSPD_MAX)",
                       d.wind_north_m_s, d.wind_east_m_s, sitl::kMaxWind_m_s);
  }
  if (!(std::isfinite(d.turbulence_w20_m_s) && d.turbulence_w20_m_s >= 0.0 &&
        d.turbulence_w20_m_s <= sitl::kMaxTurbulenceW20_m_s)) {
    return fmt::format("turbulence: {} m/s: W20 must be in [0, {}] m/s (severe)",
                       d.turbulence_w20_m_s, sitl::kMaxTurbulenceW20_m_s);
  }
  if (!(std::isfinite(d.track_rate_hz) && d.track_rate_hz > 0.0 && d.track_rate_hz <= 50.0)) {
    return "track-rate: must be in (0, 50] Hz";
  }
  if (!(std::isfinite(d.ulog_rate_hz) && d.ulog_rate_hz > 0.0 && d.ulog_rate_hz <= 250.0)) {
    return "ulog-rate: must be in (0, 250] Hz";
  }
  // Every configuration in every condition as the flight application will load it.
  for (const ResolvedController& c : rc) {
    for (std::size_t k = 0; k < d.conditions.size(); ++k) {
      fc::ParamStore store{fw::kParamTable};
      store.set_all(sitl::sitl_param_overrides());
      for (const auto& [name, value] : flight_params(d, c, k))
        store.set(name, static_cast<float>(value));
      if (const std::string bad = cli::check_app_params(store); !bad.empty()) {
        return fmt::format("controller '{}' in condition '{}': {}", c.name, d.conditions[k].name,
                           bad);
      }
    }
  }
  return {};
}

namespace {

nlohmann::json params_json(const ParamList& l) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& [n, v] : l) j.push_back({n, v});
  return j;
}

ParamList params_from(const nlohmann::json& j) {
  ParamList l;
  for (const auto& e : j) l.emplace_back(e.at(0).get<std::string>(), e.at(1).get<double>());
  return l;
}

}  // namespace

nlohmann::json to_json(const ExperimentDesign& d) {
  nlohmann::json controllers = nlohmann::json::array();
  for (const ControllerDef& c : d.controllers) {
    controllers.push_back({{"name", c.name}, {"base", c.base}, {"params", params_json(c.params)}});
  }
  nlohmann::json conditions = nlohmann::json::array();
  for (const ConditionDef& c : d.conditions) {
    nlohmann::json cj{{"name", c.name},
                      {"failure", c.failure},
                      {"profile", c.profile},
                      {"params", params_json(c.params)}};
    // Only when set: designs without tables keep their stored form (and design_hash).
    if (!c.failure_table.empty()) cj["failure_table"] = c.failure_table;
    conditions.push_back(std::move(cj));
  }
  nlohmann::json sweeps = nlohmann::json::array();
  for (const SweepDef& s : d.sweeps) {
    sweeps.push_back({{"param", s.param}, {"values", s.values}, {"controllers", s.controllers}});
  }
  return nlohmann::json{{"controllers", controllers},
                        {"conditions", conditions},
                        {"params", params_json(d.params)},
                        {"sweeps", sweeps},
                        {"reference", d.reference},
                        {"first_seed", d.first_seed},
                        {"seed_count", d.seed_count},
                        {"plan", d.plan},
                        {"duration_s", d.duration_s},
                        {"failure_on_s", d.failure_on_s},
                        {"wind_north_m_s", d.wind_north_m_s},
                        {"wind_east_m_s", d.wind_east_m_s},
                        {"turbulence_w20_m_s", d.turbulence_w20_m_s},
                        {"track_rate_hz", d.track_rate_hz},
                        {"ulog_rate_hz", d.ulog_rate_hz}};
}

ExperimentDesign design_from_json(const nlohmann::json& j) {
  if (!j.is_object()) throw std::invalid_argument("design: not a JSON object");
  ExperimentDesign d;
  const char* field = "controllers";
  try {
    for (const auto& c : j.at("controllers")) {
      d.controllers.push_back({c.at("name").get<std::string>(), c.at("base").get<std::string>(),
                               params_from(c.at("params"))});
    }
    field = "conditions";
    for (const auto& c : j.at("conditions")) {
      d.conditions.push_back({c.at("name").get<std::string>(), c.at("failure").get<bool>(),
                              c.at("profile").get<std::string>(), params_from(c.at("params")),
                              c.value("failure_table", std::string())});
    }
    field = "params";
    d.params = params_from(j.at("params"));
    field = "sweeps";
    for (const auto& s : j.at("sweeps")) {
      d.sweeps.push_back({s.at("param").get<std::string>(),
                          s.at("values").get<std::vector<double>>(),
                          s.at("controllers").get<std::vector<std::string>>()});
    }
  } catch (const nlohmann::json::exception&) {
    throw std::invalid_argument(
        fmt::format("design: field '{}' missing or of the wrong type", field));
  }
  read_field(j, "design", "reference", d.reference);
  read_field(j, "design", "first_seed", d.first_seed);
  read_field(j, "design", "seed_count", d.seed_count);
  read_field(j, "design", "plan", d.plan);
  read_field(j, "design", "duration_s", d.duration_s);
  read_field(j, "design", "failure_on_s", d.failure_on_s);
  read_field(j, "design", "wind_north_m_s", d.wind_north_m_s);
  read_field(j, "design", "wind_east_m_s", d.wind_east_m_s);
  read_field(j, "design", "turbulence_w20_m_s", d.turbulence_w20_m_s);
  read_field(j, "design", "track_rate_hz", d.track_rate_hz);
  read_field(j, "design", "ulog_rate_hz", d.ulog_rate_hz);
  return d;
}

std::string design_difference(const ExperimentDesign& a, const ExperimentDesign& b) {
  const nlohmann::json ja = to_json(a);
  const nlohmann::json jb = to_json(b);
  std::string out;
  for (const auto& [key, value] : ja.items()) {
    if (!jb.contains(key) || jb.at(key) != value) out += (out.empty() ? "" : ", ") + key;
  }
  return out;
}

std::vector<FlightSpec> enumerate_flights(const ExperimentDesign& d) {
  const std::size_t nc = resolve_controllers(d).size();
  std::vector<FlightSpec> out;
  out.reserve(static_cast<std::size_t>(d.seed_count) * nc * d.conditions.size());
  for (std::uint32_t s = 0; s < d.seed_count; ++s) {
    for (std::size_t c = 0; c < nc; ++c) {
      for (std::size_t k = 0; k < d.conditions.size(); ++k)
        out.push_back(FlightSpec{out.size(), c, k, d.first_seed + s});
    }
  }
  return out;
}

std::string flight_id(std::string_view controller, std::string_view condition, std::uint64_t seed) {
  return fmt::format("{}_{}_s{}", controller, condition, seed);
}

std::string flight_id(const ExperimentDesign& d, const FlightSpec& f) {
  return flight_id(resolve_controllers(d).at(f.controller).name, d.conditions.at(f.condition).name,
                   f.seed);
}

std::uint32_t failure_seed(std::uint64_t seed) {
  // Fold the 64-bit seed into the parameter's 24 bits (a float holds them exactly); map 0 to 1.
  const std::uint64_t folded = (seed ^ (seed >> 24) ^ (seed >> 48)) & 0xFFFFFFU;
  return folded == 0 ? 1U : static_cast<std::uint32_t>(folded);
}

std::optional<Shard> parse_shard(std::string_view spec) {
  const auto slash = spec.find('/');
  if (slash == std::string_view::npos) return std::nullopt;
  Shard s;
  const char* b = spec.data();
  const auto r1 = std::from_chars(b, b + slash, s.k);
  const auto r2 = std::from_chars(b + slash + 1, b + spec.size(), s.n);
  if (r1.ec != std::errc{} || r1.ptr != b + slash || slash == 0) return std::nullopt;
  if (r2.ec != std::errc{} || r2.ptr != b + spec.size() || slash + 1 == spec.size())
    return std::nullopt;
  if (s.n == 0 || s.k >= s.n) return std::nullopt;
  return s;
}

}  // namespace sim::experiment
