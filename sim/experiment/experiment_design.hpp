// SPDX-License-Identifier: MIT
#pragma once
#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sim::experiment {

/// Parameter values set on top of the defaults, in order (a later one wins). Values as the user
/// wrote them (double), checked against the table and rounded to float when a flight starts.
using ParamList = std::vector<std::pair<std::string, double>>;

/// A controller of the ensemble: a built-in one (`pid`, `rcac<alpha>`) or a named parameter set on
/// top of one ("rcac with FW_RCAC_RU 0.05").
struct ControllerDef {
  std::string name;  ///< in flight ids: letters, digits, '.', '-'
  std::string base;  ///< built-in controller it starts from; empty = `name` is built-in
  ParamList params;
  bool operator==(const ControllerDef&) const = default;
};

/// A condition every controller flies in: clean, or with the failure switch on from
/// ExperimentDesign::failure_on_s to the end, with a failure profile and parameters of its own.
struct ConditionDef {
  std::string name;      ///< in flight ids: letters, digits, '.', '-'
  bool failure = false;  ///< failure switch (RC ch 8) on from failure_on_s
  std::string profile;   ///< failure profile applied first (empty = the parameter defaults)
  ParamList params;
  /// A failure table file flown instead of FW_AF_TABLE's (empty = none); a design file's relative
  /// path is resolved against the design file's folder when it is read.
  std::string failure_table;
  bool operator==(const ConditionDef&) const = default;
};

/// A parameter swept over listed values: every value makes a configuration of each controller it
/// applies to. Several sweeps combine (every combination of their values).
struct SweepDef {
  std::string param;
  std::vector<double> values;
  std::vector<std::string> controllers;  ///< controller names it applies to; empty = all
  bool operator==(const SweepDef&) const = default;
};

/// The ensemble: controllers (x sweep values) x conditions x seeds, and everything they share.
/// For one seed every controller flies the same scenario (wind, turbulence, sensor noise) and, in
/// a failure condition, meets the same failure timeline: the chain re-seeds from FW_AF_SEED at
/// switch-on, FW_AF_SEED is derived from the flight seed, and the switch window is the same.
struct ExperimentDesign {
  std::vector<ControllerDef> controllers;
  std::vector<ConditionDef> conditions;
  ParamList params;  ///< every flight (after the SITL airframe's own)
  std::vector<SweepDef> sweeps;
  /// The controller the others are compared with (a configuration name); empty = "pid" if there is
  /// one, else the first.
  std::string reference;
  std::uint64_t first_seed = 1;
  std::uint32_t seed_count = 12;
  std::string plan = "hilbert";  ///< "hilbert", a sim mission name, or a .plan file
  double duration_s = 3000.0;    ///< longest flight, s (simulated)
  double failure_on_s = 120.0;   ///< failure switch on from here to the end, s
  double wind_north_m_s = 0.0;   ///< steady wind (air velocity), m/s
  double wind_east_m_s = 0.0;
  /// Dryden W20, m/s. Light turbulence by default: the flight application flies on the true state
  /// (v1), so without it a seed would change nothing in a clean flight and the baseline would be 0.
  double turbulence_w20_m_s = 2.0;
  double track_rate_hz = 2.0;  ///< track samples per second, for DTW and the CSV track
  /// ULog samples per second of the testbed's periodic topics (rcac_status, actuator_normalised);
  /// PX4's topics at PX4 v1.10's intervals (fc::ulog::kPx4DefaultIntervals), failure events always
  double ulog_rate_hz = 10.0;
};

inline constexpr std::uint32_t kMaxSeeds = 10000;
inline constexpr std::size_t kMaxFlights = 100000;

/// One value per name (the last given wins), sorted by name: the form a design keeps, so a design
/// written as TOML reads back the same.
ParamList canonical_params(const ParamList& l);

/// The design of `fwsim experiment` with no options: the paper's three controllers over the
/// Hilbert plan, clean and failure. `quick`: one seed of the short rectangle mission, for tests.
ExperimentDesign default_design(bool quick);

/// The conditions "clean" and "failure" (the switch on, the default failure parameters).
std::vector<ConditionDef> default_conditions();

/// Controllers given by built-in name only (--controllers).
std::vector<ControllerDef> builtin_controllers(const std::vector<std::string>& names);

/// One configuration of a controller: a controller with one combination of sweep values.
struct ResolvedController {
  std::string name;   ///< controller name, plus "+PARAM=value" per sweep
  std::string label;  ///< for figures
  ParamList params;   ///< the built-in's, the controller's, the sweep values
};

/// Every controller configuration, controller-major, sweep combinations in the order of the values.
/// Assumes validate() passed.
std::vector<ResolvedController> resolve_controllers(const ExperimentDesign& d);

/// Index of the reference configuration in resolve_controllers(d).
std::size_t reference_index(const ExperimentDesign& d, const std::vector<ResolvedController>& rc);

/// Index of the first condition without the failure switch (the clean one), if any.
std::optional<std::size_t> clean_condition(const ExperimentDesign& d);

/// Every parameter a flight of configuration `c` in condition `k` sets, in order: the design's,
/// the controller's, the failure profile's and the condition's (FW_AF_SEED comes from the seed).
ParamList flight_params(const ExperimentDesign& d, const ResolvedController& c, std::size_t k);

/// Empty when the design is usable, else a message naming the field and the problem. Checks every
/// parameter against the table and every configuration x condition as the flight application will.
std::string validate(const ExperimentDesign& d);

nlohmann::json to_json(const ExperimentDesign& d);
/// Throws std::invalid_argument naming the missing or mistyped field.
ExperimentDesign design_from_json(const nlohmann::json& j);
/// The fields that differ, comma-separated; empty if the two designs are the same experiment.
std::string design_difference(const ExperimentDesign& a, const ExperimentDesign& b);

/// One flight of the ensemble.
struct FlightSpec {
  std::size_t index = 0;       ///< position in the enumeration (sharding works on it)
  std::size_t controller = 0;  ///< into resolve_controllers(design)
  std::size_t condition = 0;   ///< into ExperimentDesign::conditions
  std::uint64_t seed = 1;
};

/// Seed-major (seed, controller, condition), so a partial run covers every configuration.
std::vector<FlightSpec> enumerate_flights(const ExperimentDesign& d);

/// "<controller>_<condition>_s<seed>", e.g. "rcac0.5_failure_s3"; file-safe.
std::string flight_id(const ExperimentDesign& d, const FlightSpec& f);
std::string flight_id(std::string_view controller, std::string_view condition, std::uint64_t seed);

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
