// SPDX-License-Identifier: MIT
// `fwsim budget record`: flies the default mission in-process with the failure chain and RCAC on
//   and writes the flight application's exact inputs as a budget trace (firmware/budget).
// `fwsim budget report --qemu-log FILE`: judges the budget image's QEMU output against the task
//   budgets (firmware/perf/task_budget.hpp) and PX4's reference costs; exit 1 naming the task when
//   a budget is exceeded.
#include <fmt/core.h>

#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "firmware/app/param_table.hpp"
#include "sim/budget/budget_report.hpp"
#include "sim/budget/trace_recorder.hpp"
#include "sim/cli/command_registry.hpp"
#include "sim/cli/param_overrides.hpp"
#include "sim/io/input_file.hpp"
#include "sim/physics/airframe_loader.hpp"
#include "sim/sitl/flight_app_autopilot.hpp"
#include "sim/sitl/missions.hpp"
#include "sim/sitl/sitl_runner.hpp"

namespace {

struct RecordOptions {
  std::string output;
  std::uint64_t seed = 1;
  double duration_s = 90.0;
  double failure_on_s = 20.0;
  std::string mission = "rect";
  std::vector<std::string> params;
};

void run_record(const RecordOptions& o) {
  const std::vector<fc::MissionItem> mission = sim::sitl::mission_by_name(o.mission);
  if (mission.empty())
    throw sim::cli::CommandError{2, "--mission '" + o.mission + "': unknown mission"};
  if (!(o.failure_on_s >= 0.0 && o.failure_on_s < o.duration_s)) {
    throw sim::cli::CommandError{2, "--failure-on: must be in [0, --duration)"};
  }
  // PX4 v1.10 defaults, the SITL airframe's overrides, RCAC on, then the user's changes.
  fc::ParamStore params{fw::kParamTable};
  params.set_all(sim::sitl::sitl_param_overrides());
  std::vector<std::string> assignments{"FW_RCAC_EN=1"};
  assignments.insert(assignments.end(), o.params.begin(), o.params.end());
  sim::cli::apply_overrides(params, assignments);

  sim::sitl::Scenario sc;
  sc.seed = o.seed;
  sc.duration_s = o.duration_s;
  sc.failure_switch = {{static_cast<std::uint64_t>(o.failure_on_s * 1e6),
                        static_cast<std::uint64_t>(o.duration_s * 1e6) + 1}};
  sc.failure_switch_channel = static_cast<std::size_t>(params.get_int("FW_AF_RC_CHAN"));
  // Flown on the estimate, as on the board: the trace carries the sensor samples, and the
  // replay runs the estimator as the tick's first task.
  sc.state_source = sim::sitl::StateSource::Estimate;

  std::unique_ptr<sim::sitl::FlightAppAutopilot> app;
  try {
    app = std::make_unique<sim::sitl::FlightAppAutopilot>(params, mission);
  } catch (const std::invalid_argument& e) {
    throw sim::cli::CommandError{2, std::string("--param/--mission: ") + e.what()};
  }
  sim::budget::TraceRecorder recorder(*app);
  sim::sitl::FlightSummary s;
  try {
    sim::sitl::SitlRunner runner(sc, sim::default_airframe(), recorder, mission);
    s = runner.run();
  } catch (const std::invalid_argument& e) {
    throw sim::cli::CommandError{2, e.what()};
  }
  // The replay judges a flight without sensor faults (a check that fires there means it no
  // longer follows the recording): refuse a recording whose own flight raised one.
  if (const std::uint64_t at = app->app().status().sensor_faults.first_us(); at != 0U) {
    throw sim::cli::CommandError{
        1, fmt::format("budget record: a sensor check fired in the recorded flight at {:.2f} s; "
                       "the budget replay needs a flight without sensor faults (another --seed "
                       "or --duration)",
                       static_cast<double>(at) * 1e-6)};
  }
  std::vector<std::uint8_t> bytes;
  try {
    bytes = recorder.serialize(params, mission, o.seed);
    sim::budget::write_file(o.output, bytes);
  } catch (const std::exception& e) {
    throw sim::cli::CommandError{2, std::string("-o: ") + e.what()};
  }
  fmt::print(
      "budget trace: {} ({} ticks, {} bytes), seed {}, mission {}, end: {}, {:.1f} s flown, "
      "failure switch on from {:.0f} s, {} failure state changes\n",
      o.output, recorder.record_count(), bytes.size(), o.seed, o.mission,
      sim::sitl::to_string(s.end), s.duration_s, o.failure_on_s,
      app->app().failure().counters().changes);
}

void run_report(const std::string& path) {
  std::string text;
  try {
    text = sim::io::read_text_file(path);
  } catch (const sim::io::InputError& e) {
    throw sim::cli::CommandError{2, std::string("--qemu-log ") + e.what()};
  }
  sim::budget::BudgetLog log;
  try {
    log = sim::budget::parse_budget_log(text);
  } catch (const std::invalid_argument& e) {
    throw sim::cli::CommandError{2, "--qemu-log " + path + ": " + e.what()};
  }
  const sim::budget::BudgetReport report = sim::budget::evaluate(log);
  fmt::print("{}", sim::budget::format_report(log, report));
  if (!report.ok()) throw sim::cli::CommandError{1, "budget exceeded: " + report.problems.front()};
}

const sim::cli::CommandRegistrar kBudget{sim::cli::Command{
    "budget", "Timing budgets: record a flight trace for the QEMU budget image, judge its output",
    [](CLI::App& sub) {
      sub.require_subcommand(1);
      auto r = std::make_shared<RecordOptions>();
      CLI::App* record = sub.add_subcommand(
          "record", "Fly the mission (failures and RCAC on) and write its trace");
      record->add_option("-o,--output", r->output, "trace file to write")->required();
      record->add_option("--seed", r->seed, "SITL seed")->capture_default_str();
      record->add_option("--duration", r->duration_s, "flight length, s")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      record
          ->add_option("--failure-on", r->failure_on_s,
                       "failure switch on from this time to the end, s")
          ->capture_default_str();
      record->add_option("--mission", r->mission, "rect | rect10 | square | line")
          ->capture_default_str();
      record->add_option("--param", r->params, "parameter NAME=VALUE (repeatable)");
      record->callback([r] { run_record(*r); });

      auto log = std::make_shared<std::string>();
      CLI::App* report =
          sub.add_subcommand("report", "Print the budget report of the budget image's QEMU output");
      report->add_option("--qemu-log", *log, "QEMU output of budget.elf")->required();
      report->callback([log] { run_report(*log); });
    }}};

}  // namespace
