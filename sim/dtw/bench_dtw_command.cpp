// SPDX-License-Identifier: MIT
// `fwsim bench-dtw`: cell updates per second of the DTW sweep, exact and windowed.
#include <fmt/core.h>

#include <chrono>
#include <cstdint>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "sim/cli/command_registry.hpp"
#include "sim/dtw/dtw.hpp"

namespace {

struct BenchOptions {
  std::vector<std::size_t> sizes{1000, 10000, 100000};
  std::size_t window = 100;
  std::uint64_t seed = 1;
  double require_rate = 0.0;
  std::string kernel = "auto";
  std::size_t strip_rows = 0;
};

/// CPU time of this thread, s: the rate per core even when other jobs share the machine.
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// A random walk with 1 m steps: the shape of a flown track sampled at constant time.
std::vector<sim::Point2> random_walk(std::size_t n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> step(-1.0, 1.0);
  std::vector<sim::Point2> t(n);
  for (std::size_t k = 1; k < n; ++k) t[k] = {t[k - 1].x + step(rng), t[k - 1].y + step(rng)};
  return t;
}

/// Cells inside |i - j| <= w of an n x n matrix.
double band_cells(std::size_t n, std::size_t w) {
  if (w >= n) return static_cast<double>(n) * static_cast<double>(n);
  const double nn = static_cast<double>(n);
  const double ww = static_cast<double>(w);
  return nn * (2.0 * ww + 1.0) - ww * (ww + 1.0);
}

sim::DtwKernel parse_kernel(const std::string& s) {
  if (s == "auto") return sim::DtwKernel::Auto;
  if (s == "portable") return sim::DtwKernel::Portable;
  if (s == "avx2") return sim::DtwKernel::Avx2;
  if (s == "avx512") return sim::DtwKernel::Avx512;
  throw sim::cli::CommandError{
      2, "bench-dtw: --kernel '" + s + "' is not one of auto, portable, avx2, avx512"};
}

void run(const BenchOptions& o) {
  sim::DtwOptions base;
  base.kernel = parse_kernel(o.kernel);
  if (!sim::dtw_kernel_available(base.kernel)) {
    throw sim::cli::CommandError{
        2, "bench-dtw: --kernel " + o.kernel + " is not supported by this CPU"};
  }
  const sim::DtwKernel used =
      base.kernel == sim::DtwKernel::Auto ? sim::dtw_best_kernel() : base.kernel;
  fmt::print("DTW sweep, kernel {}, one thread, double precision, Euclidean cost\n",
             sim::to_string(used));
  fmt::print("{:>8} {:<13} {:>7} {:>10} {:>9} {:>11} {:>11} {:>12}\n", "n", "mode", "window",
             "cells", "wall s", "cells/s", "cells/cpu-s", "DTW (m)");
  std::mt19937_64 rng(o.seed);
  bool slow = false;
  for (std::size_t n : o.sizes) {
    if (n < 2) throw sim::cli::CommandError{2, "bench-dtw: --sizes entries must be at least 2"};
    const auto a = random_walk(n, rng);
    const auto b = random_walk(n, rng);
    struct Case {
      const char* mode;
      std::size_t window;
      bool length;
    };
    const Case cases[] = {{"exact", sim::kNoWindow, false},
                          {"exact+length", sim::kNoWindow, true},
                          {"window", o.window, false}};
    for (const auto& c : cases) {
      sim::DtwOptions opt = base;
      opt.window = c.window;
      opt.path_length = c.length;
      opt.strip_rows = o.strip_rows;
      const double c0 = thread_cpu_s();
      const auto t0 = std::chrono::steady_clock::now();
      const sim::DtwResult r = sim::dtw(a, b, opt);
      const auto t1 = std::chrono::steady_clock::now();
      const double cpu = thread_cpu_s() - c0;
      const double s = std::chrono::duration<double>(t1 - t0).count();
      const double cells = band_cells(n, c.window);
      const double rate = cells / s;
      const double cpu_rate = cells / cpu;
      fmt::print("{:>8} {:<13} {:>7} {:>10.4g} {:>9.4f} {:>11.3e} {:>11.3e} {:>12.6g}\n", n, c.mode,
                 c.window == sim::kNoWindow ? std::string("-") : std::to_string(c.window), cells, s,
                 rate, cpu_rate, r.distance_m);
      // Judged on CPU time: the requirement is per core, and other jobs may share the machine.
      if (o.require_rate > 0.0 && n >= 10000 && c.window == sim::kNoWindow && !c.length &&
          cpu_rate < o.require_rate) {
        slow = true;
      }
    }
  }
  if (slow) {
    throw sim::cli::CommandError{
        1, fmt::format("bench-dtw: exact DTW for n >= 10^4 ran below --require-rate {:.3g} "
                       "cells per CPU second",
                       o.require_rate)};
  }
}

const sim::cli::CommandRegistrar kBenchDtw{sim::cli::Command{
    "bench-dtw", "Benchmark the DTW sweep (cell updates per second, exact and windowed)",
    [](CLI::App& sub) {
      auto o = std::make_shared<BenchOptions>();
      sub.add_option("--sizes", o->sizes, "Track lengths n (n x n cells each)")
          ->delimiter(',')
          ->capture_default_str();
      sub.add_option("--window", o->window, "Sakoe-Chiba half-width for the windowed case, samples")
          ->capture_default_str();
      sub.add_option("--seed", o->seed, "Seed of the random-walk tracks")->capture_default_str();
      sub.add_option("--require-rate", o->require_rate,
                     "Fail (status 1) if exact DTW at n >= 10^4 is slower than this many cells/s")
          ->capture_default_str();
      sub.add_option("--kernel", o->kernel, "auto, portable, avx2 or avx512")
          ->capture_default_str();
      sub.add_option("--strip-rows", o->strip_rows, "Rows per cache-blocking strip (0 = default)")
          ->capture_default_str();
      sub.callback([o] { run(*o); });
    }}};

}  // namespace
