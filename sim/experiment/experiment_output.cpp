// SPDX-License-Identifier: MIT
#include "sim/experiment/experiment_output.hpp"

#include <fstream>
#include <stdexcept>

#include "sim/experiment/experiment_report.hpp"
#include "sim/io/json_input.hpp"

namespace sim::experiment {

ExperimentSummary write_experiment_outputs(const ExperimentDesign& design,
                                           const ExperimentPlan& plan,
                                           const std::filesystem::path& out_dir, bool no_report) {
  const std::filesystem::path flights = out_dir / "flights";
  ExperimentSummary s = summarize_experiment(design, flights);
  write_file_atomically(out_dir / "summary.json", to_json(s).dump(1) + "\n");
  write_file_atomically(out_dir / "summary.csv", summary_csv(s));
  write_file_atomically(out_dir / "paired.csv", paired_csv(s));
  write_file_atomically(out_dir / "flights.csv", flights_csv(s));
  if (!no_report) write_experiment_report(s, plan, flights, out_dir / "report");
  return s;
}

std::optional<ExperimentDesign> read_design(const std::filesystem::path& out_dir) {
  const std::filesystem::path p = out_dir / "experiment.json";
  if (!std::filesystem::exists(p)) return std::nullopt;
  nlohmann::json j;
  try {
    j = io::load_json_file(p);
  } catch (const io::InputError& e) {
    throw std::invalid_argument(e.what());
  }
  try {
    return design_from_json(j);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(p.string() + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(p.string() + ": " + e.what());
  }
}

}  // namespace sim::experiment
