// SPDX-License-Identifier: MIT
#pragma once
// The board's cost counter (hal::CycleCounter: DWT cycles, QEMU instructions) as the captureless
// function pointer fw::FlightApp takes (fw::CostReader): one static pointer per counter type,
// set by the main loop. Captureless because the app calls it in its hot path without a context.
#include "firmware/perf/perf_counter.hpp"
#include "hal/cycle_counter.hpp"

namespace fw {

namespace detail {
template <hal::CycleCounter C>
struct BoundCounter {
  static inline const C* counter = nullptr;
  static std::uint32_t read() { return counter->count(); }
};
}  // namespace detail

/// A reader of `counter`, valid while `counter` lives (the last binding of a type wins: one board).
template <hal::CycleCounter C>
CostReader bind_cost_reader(const C& counter) {
  detail::BoundCounter<C>::counter = &counter;
  return &detail::BoundCounter<C>::read;
}

}  // namespace fw
