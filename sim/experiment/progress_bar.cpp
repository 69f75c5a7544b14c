// SPDX-License-Identifier: MIT
#include "sim/experiment/progress_bar.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <string>

namespace sim::experiment {

namespace {
std::string hms(double s) {
  if (!(s >= 0.0) || s > 1e7) return "--:--";
  const auto t = static_cast<long>(s + 0.5);
  return t >= 3600 ? fmt::format("{}:{:02}:{:02}", t / 3600, t / 60 % 60, t % 60)
                   : fmt::format("{:02}:{:02}", t / 60, t % 60);
}
}  // namespace

ProgressBar::ProgressBar(std::size_t total, std::FILE* out)
    : total_(total),
      out_(out),
      tty_(::isatty(::fileno(out)) != 0),
      start_(std::chrono::steady_clock::now()) {}

void ProgressBar::update(std::size_t done, std::size_t crashes, std::size_t faults) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0.0 ? static_cast<double>(done) / elapsed : 0.0;
  const double left = rate > 0.0 ? static_cast<double>(total_ - done) / rate : -1.0;
  constexpr std::size_t kWidth = 30;
  const std::size_t filled = total_ == 0 ? kWidth : done * kWidth / total_;
  const std::string bar = std::string(filled, '#') + std::string(kWidth - filled, '.');
  const std::string line = fmt::format(
      "[{}] {}/{} flights  {:.2f} flights/min  elapsed {}  left {}  crashes {}  faults {}", bar,
      done, total_, rate * 60.0, hms(elapsed), hms(left), crashes, faults);
  if (tty_) {
    fmt::print(out_, "\r{}\x1b[K", line);
  } else if (done == total_ || done >= last_reported_ + (total_ + 9) / 10 || done == 0) {
    fmt::print(out_, "{}\n", line);
    last_reported_ = done;
  }
  std::fflush(out_);
}

void ProgressBar::finish() {
  if (tty_) fmt::print(out_, "\n");
  std::fflush(out_);
}

}  // namespace sim::experiment
