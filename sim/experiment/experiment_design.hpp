// SPDX-License-Identifier: MIT
#pragma once
#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sim::experiment {

/// The ensemble: controllers x {clean, failure} x seeds, and everything the flights share.
/// For one seed every controller flies the same scenario (wind, turbulence, sensor noise) and, in
/// the failure condition, meets the same failure timeline: the chain re-seeds from FW_AF_SEED at
/// switch-on, FW_AF_SEED is derived from the flight seed, and the switch window is the same.
struct ExperimentDesign {
  std::vector<std::string> controllers;  ///< controller_by_name() names
  std::uint64_t first_seed = 1;
  std::uint32_t seed_count = 12;
  std::string plan = "hilbert";          ///< "hilbert", a sim mission name, or a .plan file
  double duration_s = 3000.0;            ///< longest flight, s (simulated)
  double failure_on_s = 120.0;           ///< failure switch (RC ch 8) on from here to the end, s
  double wind_north_m_s = 0.0;           ///< steady wind (air velocity), m/s
  double wind_east_m_s = 0.0;
  /// Dryden W20, m/s. Light turbulence by default: the flight application flies on the true state
  /// (v1), so without it a seed would change nothing in a clean flight and the baseline would be 0.
  double turbulence_w20_m_s = 2.0;
  double track_rate_hz = 2.0;            ///< track samples per second, for DTW and the CSV track
  double ulog_rate_hz = 10.0;            ///< ULog samples per second (failure events always)
};

/// The design of `fwsim experiment` with no options: the paper's three controllers over the
/// Hilbert plan. `quick`: one seed of the short rectangle mission, for tests.
ExperimentDesign default_design(bool quick);

/// Empty when the design is usable, else a message naming the field and the problem.
std::string validate(const ExperimentDesign& d);

nlohmann::json to_json(const ExperimentDesign& d);
/// Throws std::invalid_argument naming the missing or mistyped field.
ExperimentDesign design_from_json(const nlohmann::json& j);
/// The fields that differ, comma-separated; empty if the two designs are the same experiment.
std::string design_difference(const ExperimentDesign& a, const ExperimentDesign& b);

enum class Condition : std::uint8_t { Clean, Failure };
std::string_view to_string(Condition c);

/// One flight of the ensemble.
struct FlightSpec {
  std::size_t index = 0;       ///< position in the enumeration (sharding works on it)
  std::size_t controller = 0;  ///< into ExperimentDesign::controllers
  Condition condition = Condition::Clean;
  std::uint64_t seed = 1;
};

/// Seed-major (seed, controller, condition), so a partial run covers every configuration.
std::vector<FlightSpec> enumerate_flights(const ExperimentDesign& d);

/// "<controller>_<clean|failure>_s<seed>", e.g. "rcac0.5_failure_s3"; file-safe.
std::string flight_id(const ExperimentDesign& d, const FlightSpec& f);

/// FW_AF_SEED for a flight seed (the parameter holds 24 bits; 0 would be a weak seed).
std::uint32_t failure_seed(std::uint64_t seed);

/// Slice K of N (0 <= K < N): the flights whose index % N == K.
struct Shard {
  std::size_t k = 0;
  std::size_t n = 1;
  bool contains(const FlightSpec& f) const { return f.index % n == k; }
};
/// Parses "K/N"; empty on a malformed spec or K >= N.
std::optional<Shard> parse_shard(std::string_view spec);

}  // namespace sim::experiment
