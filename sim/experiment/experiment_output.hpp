// SPDX-License-Identifier: MIT
#pragma once
#include <filesystem>

#include "sim/experiment/experiment_summary.hpp"
#include "sim/experiment/flight_runner.hpp"

namespace sim::experiment {

// Output directory of an experiment (a local run, a shard, or a merge):
//   experiment.json        the design (a resumed or merged run must match it)
//   flights/<id>.{ulg,csv,json}
//   summary.json, summary.csv, flights.csv
//   report/index.html and report/*.svg

/// Summary files and (unless `no_report`) the report from the results in `out_dir`/flights.
/// Returns the summary; throws std::runtime_error naming a file that cannot be written.
ExperimentSummary write_experiment_outputs(const ExperimentDesign& design,
                                           const ExperimentPlan& plan,
                                           const std::filesystem::path& out_dir, bool no_report);

/// The design stored in `out_dir`/experiment.json; empty if there is none. Throws
/// std::invalid_argument naming the file if it exists but is malformed.
std::optional<ExperimentDesign> read_design(const std::filesystem::path& out_dir);

}  // namespace sim::experiment
