// SPDX-License-Identifier: MIT
#pragma once
#include <chrono>
#include <cstddef>
#include <cstdio>

namespace sim::experiment {

/// Progress on stderr: done/total, rate and time left. Redraws one line on a terminal; elsewhere
/// (logs, Slurm output) prints a line every tenth of the work. Wall clock: display only.
class ProgressBar {
 public:
  ProgressBar(std::size_t total, std::FILE* out = stderr);
  /// `done` flights finished so far (of total), `faults` of them faults or crashes.
  void update(std::size_t done, std::size_t crashes, std::size_t faults);
  void finish();

 private:
  std::size_t total_;
  std::FILE* out_;
  bool tty_;
  std::size_t last_reported_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace sim::experiment
