// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "hal/mps2/an500_memory_map.hpp"

namespace fw {

/// One call's instructions to within a few, from CMSDK timer 0, whose count steps every
/// kNsPerTick (40) instructions under -icount shift=0: the reading starts on a counter edge (a
/// 3-instruction spin until the count changes), runs the call, then counts 4-instruction spins to
/// the next edge. Cost = 40 * edges passed - 4 * spins - the fixed part, which calibrate() takes
/// as the least over empty calls; what is left of the spins' phases makes a reading an upper
/// bound within 6 instructions of the call (3 + 4 - 1). QEMU only: the spins are exact there.
class FineTimer {
 public:
  /// Least and largest raw reading of an empty call over `n` readings (the fixed part).
  void calibrate(std::uint32_t n);
  std::uint32_t fixed() const { return fixed_; }
  std::uint32_t fixed_spread() const { return fixed_max_ - fixed_; }

  /// Instructions of f(), the fixed part subtracted (0 at least).
  template <class F>
  std::uint32_t cost(F&& f) {
    const std::uint32_t start = sync();
    f();
    const std::uint32_t raw = raw_since(start);
    return raw > fixed_ ? raw - fixed_ : 0U;
  }

 private:
  static volatile std::uint32_t* value() {
    return reinterpret_cast<volatile std::uint32_t*>(hal::mps2::an500::kTimer0 + 4U);
  }
  /// Spins until the (down-)count changes; returns the new count.
  static std::uint32_t sync() {
    std::uint32_t a = 0;
    std::uint32_t b = 0;
    asm volatile(
        "ldr %0, [%2]\n"
        "1: ldr %1, [%2]\n"
        "cmp %1, %0\n"
        "beq 1b\n"
        : "=&r"(a), "=&r"(b)
        : "r"(value())
        : "cc", "memory");
    return b;
  }
  /// Raw instructions from the edge that sync() returned on to now.
  static std::uint32_t raw_since(std::uint32_t start) {
    std::uint32_t a = 0;
    std::uint32_t b = 0;
    std::uint32_t n = 0;
    asm volatile(
        "ldr %0, [%3]\n"
        "movs %2, #0\n"
        "1: adds %2, %2, #1\n"
        "ldr %1, [%3]\n"
        "cmp %1, %0\n"
        "beq 1b\n"
        : "=&r"(a), "=&r"(b), "=&r"(n)
        : "r"(value())
        : "cc", "memory");
    // From edge `start` to edge `b` (the count runs down): (start - b) steps.
    return (start - b) * hal::mps2::an500::kNsPerTick - 4U * n;
  }

  std::uint32_t fixed_ = 0;
  std::uint32_t fixed_max_ = 0;
};

inline void FineTimer::calibrate(std::uint32_t n) {
  fixed_ = 0;
  std::uint32_t lo = ~std::uint32_t{0};
  std::uint32_t hi = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t start = sync();
    asm volatile("" ::: "memory");
    const std::uint32_t raw = raw_since(start);
    lo = raw < lo ? raw : lo;
    hi = raw > hi ? raw : hi;
  }
  fixed_ = lo;
  fixed_max_ = hi;
}

}  // namespace fw
