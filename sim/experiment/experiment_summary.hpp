// SPDX-License-Identifier: MIT
#pragma once
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "sim/dtw/point2.hpp"
#include "sim/dtw/statistics.hpp"
#include "sim/experiment/experiment_design.hpp"
#include "sim/experiment/flight_result.hpp"

namespace sim::experiment {

/// One configuration (controller x condition) of the ensemble.
struct ConfigSummary {
  std::string controller;
  Condition condition = Condition::Clean;
  std::size_t n = 0;          ///< flights with a result
  std::size_t completed = 0;  ///< flights with a DTW
  std::size_t crashes = 0;
  std::size_t faults = 0;
  SampleSummary dtw_m;        ///< DTW sum vs the plan, m, over completed flights
  SampleSummary dtw_norm_m;   ///< DTW / warping path length, m
  std::vector<double> dtw_values_m;       ///< in seed order, for the box plot
  std::vector<double> dtw_norm_values_m;
};

/// Self-similarity of one controller's clean flights: each against each other (the baseline).
struct BaselineSummary {
  std::string controller;
  std::size_t pairs = 0;
  SampleSummary dtw_m;
  SampleSummary dtw_norm_m;
  std::vector<double> dtw_norm_values_m;
};

struct ExperimentSummary {
  ExperimentDesign design;
  std::vector<ConfigSummary> configurations;  ///< controller-major, clean before failure
  std::vector<BaselineSummary> baselines;     ///< per controller
  std::vector<FlightResult> flights;          ///< in enumeration order, present ones only
  std::vector<std::string> missing;           ///< ids of flights with no result
  /// Failure flights whose failure timeline differs from another controller's with the same seed
  /// over the time both flew (the design promises none).
  std::vector<std::string> timeline_mismatches;
};

/// Reads a flight's CSV track (north, east); throws std::runtime_error naming the file and line.
std::vector<Point2> read_track(const std::filesystem::path& csv);

/// Collects the results in `flights_dir` for the whole design and computes the statistics and the
/// self-similarity baseline (from the CSV tracks of completed clean flights).
ExperimentSummary summarize_experiment(const ExperimentDesign& design, const std::filesystem::path& flights_dir);

nlohmann::json to_json(const ExperimentSummary& s);
/// One row per configuration and one per baseline (condition "clean self-similarity").
std::string summary_csv(const ExperimentSummary& s);
/// One row per flight.
std::string flights_csv(const ExperimentSummary& s);
/// The table printed at the end of a run.
std::string summary_table(const ExperimentSummary& s);

}  // namespace sim::experiment
