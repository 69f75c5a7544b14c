// SPDX-License-Identifier: MIT
#include "sim/experiment/experiment_design.hpp"

#include <fmt/core.h>

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "sim/experiment/controller_spec.hpp"

namespace sim::experiment {

ExperimentDesign default_design(bool quick) {
  ExperimentDesign d;
  d.controllers = default_controller_names();
  if (quick) {
    d.seed_count = 1;
    d.plan = "rect";
    d.duration_s = 240.0;
    d.failure_on_s = 40.0;
  }
  return d;
}

std::string validate(const ExperimentDesign& d) {
  if (d.controllers.empty()) return "controllers: none given";
  for (std::size_t i = 0; i < d.controllers.size(); ++i) {
    if (!controller_by_name(d.controllers[i])) {
      return fmt::format("controllers: unknown controller '{}' (pid, or rcac<alpha> with 0 < alpha <= 1, e.g. rcac0.5)",
                         d.controllers[i]);
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (d.controllers[j] == d.controllers[i]) return fmt::format("controllers: '{}' given twice", d.controllers[i]);
    }
  }
  if (d.seed_count == 0) return "seeds: need at least one";
  if (d.plan.empty()) return "plan: empty";
  if (!(std::isfinite(d.duration_s) && d.duration_s > 0.0)) return "duration: must be > 0 s";
  if (!(std::isfinite(d.failure_on_s) && d.failure_on_s >= 0.0 && d.failure_on_s < d.duration_s)) {
    return "failure-on: must be in [0, duration) s";
  }
  if (!(std::isfinite(d.wind_north_m_s) && std::isfinite(d.wind_east_m_s))) return "wind: not finite";
  if (!(std::isfinite(d.turbulence_w20_m_s) && d.turbulence_w20_m_s >= 0.0)) return "turbulence: must be >= 0";
  if (!(std::isfinite(d.track_rate_hz) && d.track_rate_hz > 0.0 && d.track_rate_hz <= 50.0)) {
    return "track-rate: must be in (0, 50] Hz";
  }
  if (!(std::isfinite(d.ulog_rate_hz) && d.ulog_rate_hz > 0.0 && d.ulog_rate_hz <= 250.0)) {
    return "ulog-rate: must be in (0, 250] Hz";
  }
  return {};
}

nlohmann::json to_json(const ExperimentDesign& d) {
  return nlohmann::json{{"controllers", d.controllers},       {"first_seed", d.first_seed},
                        {"seed_count", d.seed_count},         {"plan", d.plan},
                        {"duration_s", d.duration_s},         {"failure_on_s", d.failure_on_s},
                        {"wind_north_m_s", d.wind_north_m_s}, {"wind_east_m_s", d.wind_east_m_s},
                        {"turbulence_w20_m_s", d.turbulence_w20_m_s},
                        {"track_rate_hz", d.track_rate_hz},   {"ulog_rate_hz", d.ulog_rate_hz}};
}

namespace {
template <class T>
void read_field(const nlohmann::json& j, const char* name, T& out) {
  if (!j.contains(name)) throw std::invalid_argument(fmt::format("design: field '{}' missing", name));
  try {
    out = j.at(name).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw std::invalid_argument(fmt::format("design: field '{}' has the wrong type", name));
  }
}
}  // namespace

ExperimentDesign design_from_json(const nlohmann::json& j) {
  if (!j.is_object()) throw std::invalid_argument("design: not a JSON object");
  ExperimentDesign d;
  read_field(j, "controllers", d.controllers);
  read_field(j, "first_seed", d.first_seed);
  read_field(j, "seed_count", d.seed_count);
  read_field(j, "plan", d.plan);
  read_field(j, "duration_s", d.duration_s);
  read_field(j, "failure_on_s", d.failure_on_s);
  read_field(j, "wind_north_m_s", d.wind_north_m_s);
  read_field(j, "wind_east_m_s", d.wind_east_m_s);
  read_field(j, "turbulence_w20_m_s", d.turbulence_w20_m_s);
  read_field(j, "track_rate_hz", d.track_rate_hz);
  read_field(j, "ulog_rate_hz", d.ulog_rate_hz);
  return d;
}

std::string design_difference(const ExperimentDesign& a, const ExperimentDesign& b) {
  const nlohmann::json ja = to_json(a);
  const nlohmann::json jb = to_json(b);
  std::string out;
  for (const auto& [key, value] : ja.items()) {
    if (jb.at(key) != value) out += (out.empty() ? "" : ", ") + key;
  }
  return out;
}

std::string_view to_string(Condition c) { return c == Condition::Clean ? "clean" : "failure"; }

std::vector<FlightSpec> enumerate_flights(const ExperimentDesign& d) {
  std::vector<FlightSpec> out;
  out.reserve(static_cast<std::size_t>(d.seed_count) * d.controllers.size() * 2);
  for (std::uint32_t s = 0; s < d.seed_count; ++s) {
    for (std::size_t c = 0; c < d.controllers.size(); ++c) {
      for (const Condition cond : {Condition::Clean, Condition::Failure}) {
        out.push_back(FlightSpec{out.size(), c, cond, d.first_seed + s});
      }
    }
  }
  return out;
}

std::string flight_id(const ExperimentDesign& d, const FlightSpec& f) {
  return fmt::format("{}_{}_s{}", d.controllers.at(f.controller), to_string(f.condition), f.seed);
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
  if (r2.ec != std::errc{} || r2.ptr != b + spec.size() || slash + 1 == spec.size()) return std::nullopt;
  if (s.n == 0 || s.k >= s.n) return std::nullopt;
  return s;
}

}  // namespace sim::experiment
