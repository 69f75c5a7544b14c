// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <filesystem>
#include <vector>

#include "sim/experiment/experiment_design.hpp"
#include "sim/experiment/flight_runner.hpp"

namespace sim::experiment {

struct EnsembleCounts {
  std::size_t total = 0;    ///< flights asked for
  std::size_t resumed = 0;  ///< already complete in the output dir: skipped
  std::size_t flown = 0;
  std::size_t crashes = 0;  ///< of the flown
  std::size_t faults = 0;   ///< of the flown, incl. worker processes that died
};

/// flights/<id>.json of a flight in `flights_dir`.
std::filesystem::path result_path(const std::filesystem::path& flights_dir, const std::string& id);

/// Flies `flights` on `jobs` worker processes (fork()ed from this one; each flight in its own
/// process, so one that dies takes nothing else with it and is recorded as a fault). Flights with
/// a complete result are skipped (resume). Progress goes to stderr when `progress`.
EnsembleCounts run_ensemble(const ExperimentDesign& design, const std::vector<FlightSpec>& flights,
                            const ExperimentPlan& plan, const std::filesystem::path& flights_dir,
                            std::size_t jobs, bool progress);

}  // namespace sim::experiment
