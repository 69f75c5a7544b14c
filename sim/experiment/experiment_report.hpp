// SPDX-License-Identifier: MIT
#pragma once
#include <filesystem>

#include "sim/experiment/experiment_summary.hpp"
#include "sim/experiment/flight_runner.hpp"

namespace sim::experiment {

/// The report of an experiment (sim_report): path overlays per controller and condition, the
/// failure timeline per seed, box plots of DTW and DTW / |pi| per configuration with the
/// self-similarity baseline. Returns the page's path.
std::filesystem::path write_experiment_report(const ExperimentSummary& summary,
                                              const ExperimentPlan& plan,
                                              const std::filesystem::path& flights_dir,
                                              const std::filesystem::path& report_dir);

}  // namespace sim::experiment
