// SPDX-License-Identifier: MIT
// `fwsim bench-sim`: simulated seconds per CPU second for a 10-minute mission (physics 1 kHz,
// control 250 Hz, one core, no log), against the physics floor measured in the same process:
// one ODE body stepped the same way (sim/sitl/ode_floor.hpp). The two are run alternately and the
// medians compared, so a machine that is busy meanwhile slows both alike. Time is read here only,
// never inside the simulation.
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "firmware/app/param_table.hpp"
#include "sim/cli/command_registry.hpp"
#include "sim/sitl/basic_autopilot.hpp"
#include "sim/sitl/flight_app_autopilot.hpp"
#include "sim/sitl/missions.hpp"
#include "sim/sitl/ode_floor.hpp"
#include "sim/sitl/sitl_runner.hpp"

namespace {

struct BenchOptions {
  double duration_s = 600.0;
  std::uint64_t seed = 1;
  double turbulence = 0.0;
  std::string autopilot = "app";
  int repeat = 3;
};

struct SimRun {
  sim::sitl::FlightSummary summary;
  double cpu_s = 0.0;
  double wall_s = 0.0;
};

SimRun run_sim(const BenchOptions& o, const sim::sitl::Scenario& sc) {
  const auto mission = sim::sitl::mission_by_name("rect10");  // eight laps, ~10 minutes
  std::unique_ptr<sim::sitl::Autopilot> autopilot;
  if (o.autopilot == "app") {
    fc::ParamStore params{fw::kParamTable};
    params.set_all(sim::sitl::sitl_param_overrides());
    autopilot = std::make_unique<sim::sitl::FlightAppAutopilot>(params, mission);
  } else {
    autopilot = std::make_unique<sim::sitl::BasicAutopilot>(mission);
  }
  sim::sitl::SitlRunner runner(sc, sim::default_airframe(), *autopilot, mission);
  SimRun r;
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  r.summary = runner.run();
  r.cpu_s = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (r.summary.end != sim::sitl::FlightEnd::DurationElapsed) {
    throw sim::cli::CommandError{3, "bench-sim: the benchmark flight ended early (" +
                                        std::string(sim::sitl::to_string(r.summary.end)) + ")"};
  }
  return r;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void run_bench(const BenchOptions& o) {
  if (o.autopilot != "app" && o.autopilot != "basic") {
    throw sim::cli::CommandError{2, "--autopilot '" + o.autopilot + "': expected app or basic"};
  }
  sim::sitl::Scenario sc;
  sc.seed = o.seed;
  sc.duration_s = o.duration_s;
  sc.turbulence_w20_m_s = o.turbulence;
  sc.stop_when_mission_finished = false;
  // Truth: the basic autopilot has no estimator, and the app's rate stays comparable with it and
  // with the rates recorded on truth (the estimator's cost is the flight application's: budget).
  sc.state_source = sim::sitl::StateSource::Truth;

  std::vector<double> sim_rate, floor_rate;
  SimRun last;
  sim::sitl::OdeFloorResult floor;
  for (int k = 0; k < o.repeat; ++k) {
    last = run_sim(o, sc);
    sim_rate.push_back(last.summary.duration_s / last.cpu_s);
    floor = sim::sitl::run_ode_floor(last.summary.physics_steps, sc.physics_rate_hz);
    floor_rate.push_back(floor.simulated_s / floor.cpu_s);
  }
  const sim::sitl::FlightSummary& s = last.summary;
  fmt::print(
      "bench-sim: {:.1f} s simulated ({} physics steps at {} Hz, {} control ticks), "
      "autopilot {}, turbulence W20 {} m/s\n",
      s.duration_s, s.physics_steps, sc.physics_rate_hz, s.control_ticks, o.autopilot,
      o.turbulence);
  fmt::print("bench-sim: end: {}, distance {:.0f} m, mission item {}\n",
             sim::sitl::to_string(s.end), s.distance_m, s.mission_index);
  fmt::print(
      "bench-sim: last run {:.3f} s CPU, {:.3f} s wall ({:.0f}x real time per wall second)\n",
      last.cpu_s, last.wall_s, s.duration_s / last.wall_s);
  const double sim_median = median(sim_rate);
  const double floor_median = median(floor_rate);
  fmt::print(
      "bench-sim: floor (one ODE body, dWorldStep at {} Hz, three force calls a step): "
      "{:.0f}x real time per CPU second (x = {:.1f} m)\n",
      sc.physics_rate_hz, floor_median, floor.final_x_m);
  fmt::print(
      "bench-sim: simulator: {:.0f}x real time per CPU second, {:.2f} of the floor "
      "(medians of {} alternate runs)\n",
      sim_median, sim_median / floor_median, o.repeat);
}

const sim::cli::CommandRegistrar kBench{sim::cli::Command{
    "bench-sim",
    "Benchmark: simulated seconds per CPU second for a 10-minute mission, and the ratio to one "
    "bare ODE body",
    [](CLI::App& sub) {
      auto o = std::make_shared<BenchOptions>();
      sub.add_option("--duration", o->duration_s, "simulated seconds")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      sub.add_option("--seed", o->seed, "seed");
      sub.add_option("--autopilot", o->autopilot, "app | basic")->capture_default_str();
      sub.add_option("--turbulence", o->turbulence, "Dryden W20, m/s")
          ->check(CLI::NonNegativeNumber);
      sub.add_option("--repeat", o->repeat, "alternate simulator and floor runs (medians)")
          ->capture_default_str()
          ->check(CLI::Range(1, 100));
      sub.callback([o] { run_bench(*o); });
    }}};

}  // namespace
