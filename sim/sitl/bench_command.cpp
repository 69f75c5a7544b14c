// SPDX-License-Identifier: MIT
// `fwsim bench-sim`: simulated seconds per wall second for a 10-minute mission (physics 1 kHz,
// control 250 Hz, one core, no log). Wall time is read here only, never inside the simulation.
#include <fmt/core.h>

#include <chrono>
#include <ctime>
#include <memory>
#include <string>

#include "firmware/app/param_table.hpp"
#include "sim/cli/command_registry.hpp"
#include "sim/sitl/basic_autopilot.hpp"
#include "sim/sitl/flight_app_autopilot.hpp"
#include "sim/sitl/missions.hpp"
#include "sim/sitl/sitl_runner.hpp"

namespace {

struct BenchOptions {
  double duration_s = 600.0;
  std::uint64_t seed = 1;
  double turbulence = 0.0;
  std::string autopilot = "app";
};

void run_bench(const BenchOptions& o) {
  const auto mission = sim::sitl::mission_by_name("rect10");  // eight laps, ~10 minutes
  std::unique_ptr<sim::sitl::Autopilot> autopilot;
  if (o.autopilot == "app") {
    fc::ParamStore params{fw::kParamTable};
    params.set_all(sim::sitl::sitl_param_overrides());
    autopilot = std::make_unique<sim::sitl::FlightAppAutopilot>(params, mission);
  } else if (o.autopilot == "basic") {
    autopilot = std::make_unique<sim::sitl::BasicAutopilot>(mission);
  } else {
    throw sim::cli::CommandError{2, "--autopilot '" + o.autopilot + "': expected app or basic"};
  }
  sim::sitl::Scenario sc;
  sc.seed = o.seed;
  sc.duration_s = o.duration_s;
  sc.turbulence_w20_m_s = o.turbulence;
  sc.stop_when_mission_finished = false;
  sim::sitl::SitlRunner runner(sc, sim::default_airframe(), *autopilot, mission);
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  const sim::sitl::FlightSummary s = runner.run();
  const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fmt::print("bench-sim: {:.1f} s simulated ({} physics steps at {} Hz, {} control ticks) in {:.3f} s wall\n",
             s.duration_s, s.physics_steps, sc.physics_rate_hz, s.control_ticks, wall);
  fmt::print("bench-sim: autopilot {}, end: {}, distance {:.0f} m, mission item {} of {}\n", o.autopilot,
             sim::sitl::to_string(s.end), s.distance_m, s.mission_index, mission.size());
  fmt::print("bench-sim: real-time factor {:.0f}x (wall), {:.0f}x (process CPU time, {:.3f} s)\n",
             s.duration_s / wall, s.duration_s / cpu, cpu);
  if (s.end != sim::sitl::FlightEnd::DurationElapsed) {
    throw sim::cli::CommandError{3, "bench-sim: the benchmark flight ended early (" +
                                        std::string(sim::sitl::to_string(s.end)) + ")"};
  }
}

const sim::cli::CommandRegistrar kBench{sim::cli::Command{
    "bench-sim", "Benchmark: simulated seconds per wall second for a 10-minute mission",
    [](CLI::App& sub) {
      auto o = std::make_shared<BenchOptions>();
      sub.add_option("--duration", o->duration_s, "simulated seconds")->capture_default_str()->check(CLI::PositiveNumber);
      sub.add_option("--seed", o->seed, "seed");
      sub.add_option("--autopilot", o->autopilot, "app | basic")->capture_default_str();
      sub.add_option("--turbulence", o->turbulence, "Dryden W20, m/s")->check(CLI::NonNegativeNumber);
      sub.callback([o] { run_bench(*o); });
    }}};

}  // namespace
