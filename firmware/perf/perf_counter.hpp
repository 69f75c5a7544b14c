// SPDX-License-Identifier: MIT
#pragma once
#include <algorithm>
#include <cstdint>
#include <limits>

namespace fw {

/// Cost statistics of one task, like PX4's perf counters: count, min, mean, max. Units are those of
/// the board's cost counter (cycles on Pixhawk 4, instructions in QEMU under -icount).
class PerfCounter {
 public:
  void add(std::uint32_t cost) {
    ++count_;
    sum_ += cost;
    min_ = std::min(min_, cost);
    max_ = std::max(max_, cost);
  }
  void reset() { *this = PerfCounter{}; }

  std::uint32_t count() const { return count_; }
  std::uint32_t min() const { return count_ ? min_ : 0; }
  std::uint32_t max() const { return max_; }
  std::uint32_t mean() const { return count_ ? static_cast<std::uint32_t>(sum_ / count_) : 0; }
  /// Sum of every cost added: the difference across one call is that call's cost.
  std::uint64_t sum() const { return sum_; }

 private:
  std::uint32_t count_ = 0;
  std::uint64_t sum_ = 0;
  std::uint32_t min_ = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t max_ = 0;
};

/// Reads the board's free-running cost counter (wraps modulo 2^32; differences stay right).
using CostReader = std::uint32_t (*)();

/// Adds the cost of a scope to a counter; does nothing without a reader (host SITL).
class ScopedCost {
 public:
  ScopedCost(PerfCounter& counter, CostReader read)
      : counter_(counter), read_(read), start_(read ? read() : 0) {}
  ~ScopedCost() {
    if (read_) counter_.add(read_() - start_);
  }
  ScopedCost(const ScopedCost&) = delete;
  ScopedCost& operator=(const ScopedCost&) = delete;

 private:
  PerfCounter& counter_;
  CostReader read_;
  std::uint32_t start_;
};

}  // namespace fw
