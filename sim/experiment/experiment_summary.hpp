// SPDX-License-Identifier: MIT
#pragma once
#include <nlohmann/json.hpp>

#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "sim/dtw/point2.hpp"
#include "sim/dtw/statistics.hpp"
#include "sim/experiment/experiment_design.hpp"
#include "sim/experiment/flight_result.hpp"
#include "sim/experiment/paired_statistics.hpp"

namespace sim::experiment {

/// A per-flight metric of the summary and the paired statistics.
struct MetricDef {
  std::string_view key;    ///< FlightResult field and JSON/CSV name
  std::string_view label;  ///< in words
  std::string_view unit;   ///< "m" or "" (a fraction)
  double FlightResult::*field;
};
inline constexpr std::array<MetricDef, 6> kMetrics{{
    {"dtw_m", "DTW", "m", &FlightResult::dtw_m},
    {"dtw_norm_m", "DTW/|pi|", "m", &FlightResult::dtw_norm_m},
    {"rms_xtrack_m", "RMS cross-track error", "m", &FlightResult::rms_xtrack_m},
    {"max_xtrack_m", "maximum cross-track error", "m", &FlightResult::max_xtrack_m},
    {"off_track_fraction", "fraction of time more than 20 m off track", "",
     &FlightResult::off_track_fraction},
    {"onset_deviation_m", "peak deviation in the 10 s after a failure onset", "m",
     &FlightResult::onset_deviation_m},
}};

/// One configuration (controller configuration x condition) of the ensemble.
struct ConfigSummary {
  std::string controller;
  std::string condition;
  std::size_t n = 0;          ///< flights with a result
  std::size_t completed = 0;  ///< flights that finished (they have a DTW)
  std::size_t crashes = 0;
  std::size_t faults = 0;
  SampleSummary dtw_m;               ///< DTW sum vs the plan, m, over completed flights
  SampleSummary dtw_norm_m;          ///< DTW / warping path length, m
  std::vector<double> dtw_values_m;  ///< in seed order, for the box plot
  std::vector<double> dtw_norm_values_m;
  /// Every kMetrics entry over the completed flights (NaN values, e.g. no onsets, left out).
  std::array<SampleSummary, kMetrics.size()> metrics{};
};

/// Self-similarity of one controller's clean flights: each against each other (the baseline).
struct BaselineSummary {
  std::string controller;
  std::size_t pairs = 0;
  SampleSummary dtw_m;
  SampleSummary dtw_norm_m;
  std::vector<double> dtw_norm_values_m;
};

/// Paired differences per seed: the same seed meets the same turbulence and failure timeline in
/// both flights, so a - b removes what the seeds share. Pairs where both flights finished.
struct PairedComparison {
  std::string kind;        ///< "failure - clean" or "controller - reference"
  std::string metric;      ///< kMetrics key
  std::string controller;  ///< of a
  std::string condition;   ///< of a
  std::string a;           ///< "<controller> in <condition>"
  std::string b;
  std::vector<std::uint64_t> seeds;
  std::vector<double> differences;  ///< a - b per seed
  double mean = 0.0;
  double median = 0.0;
  Interval ci95;  ///< bootstrap of the mean (kBootstrapResamples, kBootstrapSeed)
  WilcoxonResult wilcoxon;
  bool significant = false;  ///< Wilcoxon p < 0.05
  std::string words;         ///< the finding in one sentence
};

/// Crash-aware ranking inside one condition: fewest crashes first, then the lower median DTW over
/// the flights that finished (a configuration with none finished ranks last among its crash count).
struct RankEntry {
  std::string controller;
  std::size_t crashes = 0;
  std::size_t completed = 0;
  double median_dtw_m = 0.0;
};
struct ConditionRanking {
  std::string condition;
  std::vector<RankEntry> order;
};

struct ExperimentSummary {
  ExperimentDesign design;
  std::vector<ConfigSummary> configurations;  ///< controller-major, conditions in design order
  std::vector<BaselineSummary> baselines;     ///< per controller (its clean condition)
  std::vector<FlightResult> flights;          ///< in enumeration order, present ones only
  std::vector<std::string> missing;           ///< ids of flights with no result
  /// Failure flights whose failure timeline differs from another controller's with the same seed
  /// and condition over the time both flew (the design promises none).
  std::vector<std::string> timeline_mismatches;
  std::vector<PairedComparison> paired;
  std::vector<ConditionRanking> ranking;
  std::vector<std::string> crashed;  ///< ids, in enumeration order
  std::vector<std::string> faulted;  ///< ids
  /// Failure-condition flights that ended before the failure switch came on (the condition then
  /// equals the clean one for them).
  std::vector<std::string> switch_never_on;
};

/// Reads a flight's CSV track (north, east); throws std::runtime_error naming the file and line.
std::vector<Point2> read_track(const std::filesystem::path& csv);

/// Collects the results in `flights_dir` for the whole design and computes the statistics, the
/// paired comparisons, the ranking and the self-similarity baseline (from the CSV tracks of
/// completed clean flights).
ExperimentSummary summarize_experiment(const ExperimentDesign& design,
                                       const std::filesystem::path& flights_dir);

/// The paired comparison of metric `m` between two lists of results matched by seed.
PairedComparison compare_paired(std::string kind, const MetricDef& m,
                                const std::vector<const FlightResult*>& a,
                                const std::vector<const FlightResult*>& b);

nlohmann::json to_json(const ExperimentSummary& s);
/// One row per configuration and one per baseline (condition "clean self-similarity").
std::string summary_csv(const ExperimentSummary& s);
/// One row per paired comparison.
std::string paired_csv(const ExperimentSummary& s);
/// One row per flight.
std::string flights_csv(const ExperimentSummary& s);
/// The table printed at the end of a run, with the findings in words and the warnings.
std::string summary_table(const ExperimentSummary& s);

/// "AIL_L+ELE" for a failure mask, "none" for 0.
std::string mask_names(std::uint8_t mask);

}  // namespace sim::experiment
