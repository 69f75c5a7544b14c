// SPDX-License-Identifier: MIT
#include "sim/experiment/ensemble_runner.hpp"

#include <fmt/core.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <deque>
#include <map>
#include <stdexcept>

#include "sim/experiment/flight_integrity.hpp"
#include "sim/experiment/program_identity.hpp"
#include "sim/experiment/progress_bar.hpp"

namespace sim::experiment {

std::filesystem::path result_path(const std::filesystem::path& flights_dir, const std::string& id) {
  return flights_dir / (id + ".json");
}

namespace {

/// The worker: one flight, then _exit (never return into the parent's stack or run its atexit).
/// It dies with its parent (a killed run leaves no workers racing the next one).
[[noreturn]] void worker(const ExperimentDesign& design, const FlightSpec& f,
                         const ExperimentPlan& plan, const std::filesystem::path& dir,
                         pid_t parent) {
  if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || ::getppid() != parent)
    ::_exit(4);  // parent already gone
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

/// A stored fault that resume retries: the worker was killed from outside (a user, the OOM
/// killer, a lost node; the flight itself did nothing wrong). A program fault (SIGSEGV, SIGABRT,
/// an exit status) stays a fault.
bool transient_fault(const FlightResult& r) {
  if (r.outcome != FlightOutcome::Fault) return false;
  for (int sig : {SIGKILL, SIGTERM, SIGINT, SIGHUP, SIGQUIT}) {
    if (r.end_reason.starts_with(fmt::format("worker killed by signal {} ", sig))) return true;
  }
  return false;
}

/// Removes temporaries a killed run left in `dir`: NAME.tmp<pid> of a process that no longer
/// exists, and the ULog temporaries of the flights about to be flown (no one else flies them).
void remove_stale_temporaries(const std::filesystem::path& dir,
                              const std::deque<FlightSpec>& pending,
                              const ExperimentDesign& design) {
  std::error_code ec;
  for (const FlightSpec& f : pending)
    std::filesystem::remove(dir / (flight_id(design, f) + ".ulg.tmp"), ec);
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const std::size_t at = name.rfind(".tmp");
    if (at == std::string::npos || at + 4 >= name.size()) continue;
    const std::string digits = name.substr(at + 4);
    if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) continue;
    const auto pid = static_cast<pid_t>(std::stol(digits));
    if (pid > 0 && ::kill(pid, 0) != 0 && errno == ESRCH) std::filesystem::remove(it->path(), ec);
  }
}

}  // namespace

EnsembleCounts run_ensemble(const ExperimentDesign& design, const std::vector<FlightSpec>& flights,
                            const ExperimentPlan& plan, const std::filesystem::path& flights_dir,
                            std::size_t jobs, bool progress) {
  EnsembleCounts c;
  c.total = flights.size();
  std::deque<FlightSpec> pending;
  const std::uint64_t design_fnv = design_hash(design);
  for (const FlightSpec& f : flights) {
    const std::string id = flight_id(design, f);
    const std::optional<FlightResult> r = read_result(result_path(flights_dir, id));
    std::optional<std::string> bad;
    if (r) {
      bad = integrity_problem(flights_dir, id, design_fnv, program_identity());
      if (!bad &&
          (r->id != id || r->seed != f.seed || r->condition != design.conditions[f.condition].name))
        bad = "the result names another flight";
    }
    if (r && !bad && !transient_fault(*r)) {
      ++c.resumed;
    } else {
      if (r && bad && progress)
        fmt::print(stderr, "resume: flight {}: {}; flying it again\n", id, *bad);
      pending.push_back(f);
    }
  }
  remove_stale_temporaries(flights_dir, pending, design);
  const pid_t self = ::getpid();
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
      if (pid == 0) worker(design, f, plan, flights_dir, self);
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
    record_integrity(flights_dir, id, design_fnv, program_identity());  // as the worker left them
    ++c.flown;
    if (r->outcome == FlightOutcome::Crash) ++c.crashes;
    if (r->outcome == FlightOutcome::Fault) ++c.faults;
    if (progress) bar.update(c.resumed + c.flown, c.crashes, c.faults);
  }
  if (progress) bar.finish();
  return c;
}

}  // namespace sim::experiment
