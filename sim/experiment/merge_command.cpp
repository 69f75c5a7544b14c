// SPDX-License-Identifier: MIT
// `fwsim merge`: combines the output directories of shards (or partial runs) of one experiment
// into one directory with the same summary and report a local run writes.
#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/cli/command_registry.hpp"
#include "sim/experiment/ensemble_runner.hpp"
#include "sim/experiment/experiment_output.hpp"
#include "sim/experiment/experiment_plan.hpp"
#include "sim/experiment/flight_integrity.hpp"
#include "sim/experiment/flight_result.hpp"

namespace {

namespace ex = sim::experiment;
namespace fs = std::filesystem;

struct Options {
  std::string output;
  std::vector<std::string> inputs;
  bool no_report = false;
};

void copy_into(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  if (fs::exists(to) && fs::equivalent(from, to, ec)) return;
  const fs::path tmp = to.string() + ".tmp-merge";
  fs::copy_file(from, tmp, fs::copy_options::overwrite_existing, ec);
  if (!ec) fs::rename(tmp, to, ec);
  if (ec)
    throw sim::cli::CommandError{
        3, fmt::format("{}: cannot copy to {}: {}", from.string(), to.string(), ec.message())};
}

void run(const Options& o) {
  std::optional<ex::ExperimentDesign> design;
  std::string first;
  for (const std::string& in : o.inputs) {
    std::optional<ex::ExperimentDesign> d;
    try {
      d = ex::read_design(in);
    } catch (const std::invalid_argument& e) {
      throw sim::cli::CommandError{2, fmt::format("input '{}': {}", in, e.what())};
    }
    if (!d)
      throw sim::cli::CommandError{
          2, fmt::format("input '{}': no experiment.json (not an experiment output)", in)};
    if (!design) {
      design = d;
      first = in;
    } else if (const std::string diff = ex::design_difference(*design, *d); !diff.empty()) {
      throw sim::cli::CommandError{
          2, fmt::format("input '{}': a different experiment than '{}' (differs in: {})", in, first,
                         diff)};
    }
  }
  const fs::path out = o.output;
  std::error_code ec;
  fs::create_directories(out / "flights", ec);
  if (ec)
    throw sim::cli::CommandError{
        2, fmt::format("--output '{}': cannot create: {}", out.string(), ec.message())};
  if (const auto old = ex::read_design(out); old && !ex::design_difference(*old, *design).empty()) {
    throw sim::cli::CommandError{
        2, fmt::format("--output '{}': holds a different experiment", out.string())};
  }
  ex::write_file_atomically(out / "experiment.json", ex::to_json(*design).dump(1) + "\n");

  std::size_t found = 0;
  std::vector<std::string> refused;  // "input: flight: problem"
  const std::uint64_t design_fnv = ex::design_hash(*design);
  // One experiment, one build: the first flight taken sets the build every other must match (and
  // the merged records keep it, so a resume with another build flies them again).
  std::optional<std::string> program;
  for (const ex::FlightSpec& f : ex::enumerate_flights(*design)) {
    const std::string id = ex::flight_id(*design, f);
    for (const std::string& in : o.inputs) {
      const fs::path dir = fs::path(in) / "flights";
      const std::optional<ex::FlightResult> r = ex::read_result(ex::result_path(dir, id));
      if (!r) continue;
      // A shard's flight enters the merge only if its files are the ones its worker recorded.
      const std::string flown_by = program.value_or(ex::recorded_program(dir, id).value_or(""));
      std::optional<std::string> bad = ex::integrity_problem(dir, id, design_fnv, flown_by);
      if (!bad && (r->id != id || r->seed != f.seed)) bad = "the result names another flight";
      if (bad) {
        refused.push_back(fmt::format("input '{}': flight {}: {}", in, id, *bad));
        continue;
      }
      // The result last, so a merge interrupted half-way leaves no result without its files.
      for (const char* ext : {".ulg", ".csv"}) {
        if (fs::exists(dir / (id + ext))) copy_into(dir / (id + ext), out / "flights" / (id + ext));
      }
      copy_into(ex::result_path(dir, id), ex::result_path(out / "flights", id));
      program = flown_by;
      ex::record_integrity(out / "flights", id, design_fnv, flown_by);  // a merged run resumes too
      ++found;
      break;
    }
  }
  ex::ExperimentPlan plan;
  try {
    plan = ex::load_experiment_plan(design->plan, sim::PlanCheck::Caller);  // flown already
  } catch (const std::invalid_argument& e) {
    throw sim::cli::CommandError{2, fmt::format("plan '{}': {}", design->plan, e.what())};
  }
  const ex::ExperimentSummary s = ex::write_experiment_outputs(*design, plan, out, o.no_report);
  fmt::print("merged {} flights from {} inputs into {}\n\n{}\n", found, o.inputs.size(),
             out.string(), ex::summary_table(s));
  fmt::print("summary: {} and {}\n", (out / "summary.csv").string(),
             (out / "summary.json").string());
  if (!o.no_report)
    fmt::print("report:  {}\n", fs::absolute(out / "report" / "index.html").string());
  for (const std::string& r : refused) fmt::print(stderr, "merge: refused {}\n", r);
  if (!refused.empty()) {
    throw sim::cli::CommandError{
        4, fmt::format("merge: {} flight(s) refused (files differ from their record), e.g. {}",
                       refused.size(), refused.front())};
  }
  if (!s.missing.empty()) {
    throw sim::cli::CommandError{4, fmt::format("merge incomplete: {} flight(s) missing, e.g. {}",
                                                s.missing.size(), s.missing.front())};
  }
}

const sim::cli::CommandRegistrar kMerge{sim::cli::Command{
    "merge", "Combine shard outputs of one experiment into one summary and report",
    [](CLI::App& sub) {
      auto o = std::make_shared<Options>();
      sub.add_option("--output,-o", o->output, "merged output directory")->required();
      sub.add_option("inputs", o->inputs, "shard output directories")->required()->expected(1, -1);
      sub.add_flag("--no-report", o->no_report, "skip the HTML/SVG report");
      sub.callback([o] { run(*o); });
    }}};

}  // namespace
