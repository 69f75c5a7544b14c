// SPDX-License-Identifier: MIT
#include "sim/experiment/ensemble_runner.hpp"

#include <fmt/core.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <deque>
#include <map>
#include <stdexcept>

#include "sim/experiment/progress_bar.hpp"

namespace sim::experiment {

std::filesystem::path result_path(const std::filesystem::path& flights_dir, const std::string& id) {
  return flights_dir / (id + ".json");
}

namespace {

/// The worker: one flight, then _exit (never return into the parent's stack or run its atexit).
[[noreturn]] void worker(const ExperimentDesign& design, const FlightSpec& f,
                         const ExperimentPlan& plan, const std::filesystem::path& dir) {
  int status = 0;
  try {
    fly_flight(design, f, plan, dir);
  } catch (const std::exception& e) {
    fmt::print(stderr, "\nfwsim experiment: flight {}: {}\n", flight_id(design, f), e.what());
    status = 3;
  }
  std::fflush(stderr);
  ::_exit(status);
}

/// A worker ended without writing its result: record the flight as a fault, never drop it.
FlightResult fault_result(const ExperimentDesign& design, const FlightSpec& f, int wait_status) {
  FlightResult r;
  r.id = flight_id(design, f);
  r.controller = resolve_controllers(design).at(f.controller).name;
  r.condition = design.conditions.at(f.condition).name;
  r.seed = f.seed;
  r.failure_seed = failure_seed(f.seed);
  r.outcome = FlightOutcome::Fault;
  if (WIFSIGNALED(wait_status)) {
    r.end_reason = fmt::format("worker killed by signal {} ({})", WTERMSIG(wait_status),
                               ::strsignal(WTERMSIG(wait_status)));
  } else {
    r.end_reason =
        fmt::format("worker exited with status {} and no result", WEXITSTATUS(wait_status));
  }
  return r;
}

}  // namespace

EnsembleCounts run_ensemble(const ExperimentDesign& design, const std::vector<FlightSpec>& flights,
                            const ExperimentPlan& plan, const std::filesystem::path& flights_dir,
                            std::size_t jobs, bool progress) {
  EnsembleCounts c;
  c.total = flights.size();
  std::deque<FlightSpec> pending;
  for (const FlightSpec& f : flights) {
    if (read_result(result_path(flights_dir, flight_id(design, f)))) {
      ++c.resumed;
    } else {
      pending.push_back(f);
    }
  }
  ProgressBar bar(c.total);
  if (progress) {
    if (c.resumed > 0)
      fmt::print(stderr, "resuming: {} of {} flights already complete\n", c.resumed, c.total);
    bar.update(c.resumed, 0, 0);
  }
  std::map<pid_t, FlightSpec> running;
  if (jobs == 0) jobs = 1;
  while (!pending.empty() || !running.empty()) {
    while (!pending.empty() && running.size() < jobs) {
      const FlightSpec f = pending.front();
      pending.pop_front();
      std::fflush(stdout);
      std::fflush(stderr);
      const pid_t pid = ::fork();
      if (pid < 0) throw std::runtime_error(fmt::format("fork: {}", std::strerror(errno)));
      if (pid == 0) worker(design, f, plan, flights_dir);
      running.emplace(pid, f);
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(fmt::format("waitpid: {}", std::strerror(errno)));
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const FlightSpec f = it->second;
    running.erase(it);
    const std::string id = flight_id(design, f);
    std::optional<FlightResult> r = read_result(result_path(flights_dir, id));
    if (!r) {
      r = fault_result(design, f, status);
      write_file_atomically(result_path(flights_dir, id), to_json(*r).dump(1) + "\n");
      std::error_code ec;
      std::filesystem::remove(flights_dir / (id + ".ulg.tmp"), ec);
    }
    ++c.flown;
    if (r->outcome == FlightOutcome::Crash) ++c.crashes;
    if (r->outcome == FlightOutcome::Fault) ++c.faults;
    if (progress) bar.update(c.resumed + c.flown, c.crashes, c.faults);
  }
  if (progress) bar.finish();
  return c;
}

}  // namespace sim::experiment
