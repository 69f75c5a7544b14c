// SPDX-License-Identifier: MIT
// `fwsim experiment`: the main job. Controllers x {clean, failure} x seeds over the Hilbert plan,
// in parallel worker processes, resumable; per-flight ULog + CSV + result, summary and report.
#include <fmt/core.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "firmware/app/param_table.hpp"
#include "sim/cli/command_registry.hpp"
#include "sim/cli/param_overrides.hpp"
#include "sim/experiment/design_file.hpp"
#include "sim/experiment/ensemble_runner.hpp"
#include "sim/experiment/experiment_output.hpp"
#include "sim/experiment/experiment_plan.hpp"
#include "sim/experiment/failure_profile_adapter.hpp"
#include "sim/sitl/environment_limits.hpp"

namespace {

namespace ex = sim::experiment;

struct Options {
  std::string output = "build/results/experiment";
  std::string design;
  bool print_design = false;
  std::vector<std::string> params;
  std::string failure_profile;
  std::string controllers;
  // Signed, so that "-1" is a negative number to reject, not 2^64 - 1.
  std::int64_t seeds = 0;
  std::int64_t first_seed = 1;
  std::string plan;
  double duration_s = 0.0;
  double failure_on_s = -1.0;
  std::vector<double> wind;
  double turbulence = -1.0;
  double track_rate_hz = 0.0;
  double ulog_rate_hz = 0.0;
  std::int64_t jobs = 0;
  std::string shard;
  bool quick = false;
  bool no_report = false;
  bool no_progress = false;
};

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

/// Creates the directory and proves it writable, or names it in the error.
void ensure_writable(const std::filesystem::path& dir, const char* option) {
  std::error_code ec;
  std::filesystem::create_directories(dir / "flights", ec);
  if (ec)
    throw sim::cli::CommandError{
        2, fmt::format("{} '{}': cannot create: {}", option, dir.string(), ec.message())};
  const std::filesystem::path probe = dir / fmt::format(".write-test{}", ::getpid());
  {
    std::ofstream f(probe);
    if (!f)
      throw sim::cli::CommandError{2, fmt::format("{} '{}': not writable", option, dir.string())};
  }
  std::filesystem::remove(probe, ec);
}

/// The design: the default (or --quick), or the design file, then every option given on top.
/// Every value is checked here, before anything is written.
ex::ExperimentDesign effective_design(const Options& o, const CLI::App& sub) {
  ex::ExperimentDesign d = ex::default_design(o.quick);
  if (!o.design.empty()) {
    if (o.quick) throw sim::cli::CommandError{2, "--quick and --design: give one of them"};
    try {
      d = ex::read_design_file(o.design);
    } catch (const ex::DesignFileError& e) {
      throw sim::cli::CommandError{2, fmt::format("--design {}", e.what())};
    }
  }
  if (sub.count("--jobs") > 0 && (o.jobs < 1 || o.jobs > 256)) {
    throw sim::cli::CommandError{2, fmt::format("--jobs {}: must be in [1, 256]", o.jobs)};
  }
  if (sub.count("--controllers") > 0)
    d.controllers = ex::builtin_controllers(split_list(o.controllers));
  if (sub.count("--seeds") > 0) {
    if (o.seeds < 1 || o.seeds > ex::kMaxSeeds) {
      throw sim::cli::CommandError{
          2, fmt::format("--seeds {}: must be in [1, {}]", o.seeds, ex::kMaxSeeds)};
    }
    d.seed_count = static_cast<std::uint32_t>(o.seeds);
  }
  if (sub.count("--first-seed") > 0) {
    if (o.first_seed < 0)
      throw sim::cli::CommandError{2, fmt::format("--first-seed {}: must be >= 0", o.first_seed)};
    d.first_seed = static_cast<std::uint64_t>(o.first_seed);
  }
  if (sub.count("--plan") > 0) d.plan = o.plan;
  if (sub.count("--duration") > 0) d.duration_s = o.duration_s;
  if (sub.count("--failure-on") > 0) d.failure_on_s = o.failure_on_s;
  if (sub.count("--wind") > 0) d.wind_north_m_s = o.wind.at(0), d.wind_east_m_s = o.wind.at(1);
  if (sub.count("--turbulence") > 0) d.turbulence_w20_m_s = o.turbulence;
  if (sub.count("--track-rate") > 0) d.track_rate_hz = o.track_rate_hz;
  if (sub.count("--ulog-rate") > 0) d.ulog_rate_hz = o.ulog_rate_hz;
  if (!o.params.empty()) {
    ex::ParamList extra = d.params;
    for (const std::string& a : o.params) {
      const sim::cli::ParamSetting p = sim::cli::parse_param(fw::kParamTable, a, "--param");
      extra.emplace_back(p.name, p.given);  // the design keeps the user's number
    }
    d.params = ex::canonical_params(extra);
  }
  if (!o.failure_profile.empty()) {
    if (!ex::find_profile(o.failure_profile)) {
      throw sim::cli::CommandError{
          2, fmt::format("--failure-profile '{}': unknown profile (known: {})", o.failure_profile,
                         fmt::join(ex::profile_names(), ", "))};
    }
    bool any = false;
    for (ex::ConditionDef& k : d.conditions) {
      if (k.failure) k.profile = o.failure_profile, any = true;
    }
    if (!any)
      throw sim::cli::CommandError{2, "--failure-profile: the design has no failure condition"};
  }
  if (const std::string bad = ex::validate(d); !bad.empty())
    throw sim::cli::CommandError{2, "--" + bad};
  return d;
}

void run(const Options& o, const CLI::App& sub) {
  const ex::ExperimentDesign d = effective_design(o, sub);
  if (o.print_design) {
    fmt::print("{}", ex::design_toml(d));
    return;
  }

  std::optional<ex::Shard> shard;
  if (!o.shard.empty()) {
    shard = ex::parse_shard(o.shard);
    if (!shard)
      throw sim::cli::CommandError{
          2, fmt::format("--shard '{}': expected K/N with 0 <= K < N, e.g. 0/4", o.shard)};
  }
  ex::ExperimentPlan plan;
  try {
    plan = ex::load_experiment_plan(d.plan, sim::PlanCheck::Caller);
  } catch (const std::invalid_argument& e) {
    throw sim::cli::CommandError{2, fmt::format("--plan '{}': {}", d.plan, e.what())};
  }
  // Each condition's own FW_LND_* etc. decide whether its flights can fly the plan.
  if (const std::string bad = ex::check_experiment_plan(d, plan); !bad.empty())
    throw sim::cli::CommandError{2, fmt::format("--plan '{}': {}", d.plan, bad)};

  const std::filesystem::path out = o.output;
  ensure_writable(out, "--output");
  try {
    if (const std::optional<ex::ExperimentDesign> old = ex::read_design(out)) {
      if (const std::string diff = ex::design_difference(*old, d); !diff.empty()) {
        throw sim::cli::CommandError{
            2, fmt::format("--output '{}': holds a different experiment (differs in: {}); "
                           "use another directory or remove it",
                           out.string(), diff)};
      }
    } else {
      ex::write_file_atomically(out / "experiment.json", ex::to_json(d).dump(1) + "\n");
    }
  } catch (const std::invalid_argument& e) {
    throw sim::cli::CommandError{2, fmt::format("--output '{}': {}", out.string(), e.what())};
  }

  std::vector<ex::FlightSpec> flights;
  for (const ex::FlightSpec& f : ex::enumerate_flights(d)) {
    if (!shard || shard->contains(f)) flights.push_back(f);
  }
  const std::size_t jobs =
      o.jobs > 0 ? static_cast<std::size_t>(o.jobs)
                 : static_cast<std::size_t>(std::max<long>(1, ::sysconf(_SC_NPROCESSORS_ONLN)));
  std::vector<std::string> cond_names;
  for (const ex::ConditionDef& k : d.conditions) cond_names.push_back(k.name);
  fmt::print(stderr,
             "fwsim experiment: {} flights ({} controller configurations x {} x {} seeds{}) on {} "
             "workers -> {}\n",
             flights.size(), ex::resolve_controllers(d).size(), fmt::join(cond_names, "/"),
             d.seed_count, shard ? fmt::format(", shard {}/{}", shard->k, shard->n) : std::string(),
             jobs, out.string());
  const auto t0 = std::chrono::steady_clock::now();
  ex::EnsembleCounts c;
  try {
    c = ex::run_ensemble(d, flights, plan, out / "flights", jobs, !o.no_progress);
  } catch (const std::runtime_error& e) {
    throw sim::cli::CommandError{3, e.what()};
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fmt::print("flights: {} flown, {} resumed, {} crashes, {} faults; wall time {:.1f} s\n", c.flown,
             c.resumed, c.crashes, c.faults, wall);
  if (shard) {
    fmt::print(
        "shard {}/{} done in {}; combine the shards with `fwsim merge --output DIR SHARD_DIR...`\n",
        shard->k, shard->n, out.string());
    return;
  }
  ex::ExperimentSummary s;
  try {
    s = ex::write_experiment_outputs(d, plan, out, o.no_report);
  } catch (const std::exception& e) {
    throw sim::cli::CommandError{3, e.what()};
  }
  fmt::print("\n{}\n", ex::summary_table(s));
  fmt::print("summary: {} and {}\n", (out / "summary.csv").string(),
             (out / "summary.json").string());
  fmt::print("flights: {}/flights/<id>.ulg (ULog), .csv (track), .json (result)\n", out.string());
  if (!o.no_report)
    fmt::print("report:  {}\n", std::filesystem::absolute(out / "report" / "index.html").string());
  if (!s.faulted.empty()) {
    throw sim::cli::CommandError{
        3, fmt::format("{} flight(s) ended in a fault, e.g. {} (see its .json)", s.faulted.size(),
                       s.faulted.front())};
  }
}

const sim::cli::CommandRegistrar kExperiment{sim::cli::Command{
    "experiment",
    "Run the ensemble (controllers x clean/failure x seeds): logs, DTW summary and report",
    [](CLI::App& sub) {
      auto o = std::make_shared<Options>();
      sub.add_option("--output,-o", o->output, "output directory (resumes a run already in it)")
          ->capture_default_str();
      sub.add_option("--design", o->design,
                     "design file (TOML; see sim/experiment/README.md); options given override it");
      sub.add_flag("--print-design", o->print_design,
                   "print the effective design as TOML and exit");
      sub.add_option("--param", o->params,
                     "flight application parameter NAME=VALUE for every flight (repeatable)");
      sub.add_option("--failure-profile", o->failure_profile,
                     "failure profile of every failure condition");
      sub.add_option("--controllers", o->controllers,
                     "comma-separated: pid, rcac<alpha> (default pid,rcac0.5,rcac1)");
      sub.add_option(
          "--seeds", o->seeds,
          fmt::format("number of seeds, 1 .. {} (default 12; --quick: 1)", ex::kMaxSeeds));
      sub.add_option("--first-seed", o->first_seed, "first seed, >= 0 (default 1)");
      sub.add_option("--plan", o->plan,
                     "hilbert (default), rect, square, line, or a QGroundControl .plan file");
      sub.add_option("--duration", o->duration_s,
                     "longest flight, simulated s (default 3000; --quick: 240)");
      sub.add_option("--failure-on", o->failure_on_s,
                     "failure switch on from this sim time, s (default 120; --quick: 40)");
      sub.add_option("--wind", o->wind,
                     fmt::format("steady wind N E, m/s (air velocity; speed at most {:g})",
                                 sim::sitl::kMaxWind_m_s))
          ->expected(2);
      sub.add_option(
          "--turbulence", o->turbulence,
          fmt::format("Dryden W20, m/s, 0 .. {:g} (default 2)", sim::sitl::kMaxTurbulenceW20_m_s));
      sub.add_option("--track-rate", o->track_rate_hz,
                     "track samples per second for DTW and CSV (default 2)");
      sub.add_option("--ulog-rate", o->ulog_rate_hz,
                     "ULog samples per second of rcac_status and actuator_normalised (default "
                     "10; PX4's topics at PX4 v1.10's logging intervals)");
      sub.add_option("--jobs,-j", o->jobs, "worker processes, 1 .. 256 (default: all cores)");
      sub.add_option("--shard", o->shard,
                     "run slice K/N only (0 <= K < N); combine with fwsim merge");
      sub.add_flag("--quick", o->quick, "tiny run for tests: 1 seed of the short 'rect' mission");
      sub.add_flag("--no-report", o->no_report, "skip the HTML/SVG report");
      sub.add_flag("--no-progress", o->no_progress, "no progress bar on stderr");
      sub.callback([o, &sub] { run(*o, sub); });
    }}};

}  // namespace
