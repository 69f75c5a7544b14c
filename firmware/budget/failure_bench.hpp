// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>
#include <span>

#include "firmware/app/flight_status.hpp"
#include "firmware/perf/perf_counter.hpp"
#include "shared/failure/failure_config.hpp"
#include "shared/failure/failure_system.hpp"

namespace fw {

/// The failure chain's decision and the injector timed in batches, finer than the counter's
/// 40-instruction step. kCopies failure systems, configured as the application's, get the
/// application's inputs of every tick (RC channels; the channel demand and the mixer's commands it
/// had): fed alike they stay in the application's state, so each call does the application's
/// work. One reading spans the kCopies calls of a batch; a call's cost is the batch's divided by
/// kCopies, rounded up, so the step becomes 40 / kCopies and the counter's own cost is spread over
/// the batch (the loop's few instructions per call stay in: conservative). Every tick the copies'
/// masks and outputs are compared with the application's: a mismatch means the copies no longer
/// measure the application's work.
class FailureBench {
 public:
  static constexpr std::uint32_t kCopies = 4;  // each holds its ~10 KB table: 4 fit the RAM budget

  explicit FailureBench(const fc::FailureConfig& config);

  /// After FlightApp::tick. `attitude_ran`: the state was finite, so the mixer (and the channel
  /// injection point) ran this tick.
  void on_tick(std::uint64_t now_us, std::span<const std::uint16_t> rc_pulse_us,
               const FlightStatus& status, bool attitude_ran, CostReader read);

  const PerfCounter& decide() const { return decide_; }
  const PerfCounter& inject() const { return inject_; }
  std::uint32_t mismatches() const { return mismatches_; }
  /// The tick (its time, us) of each batch's first worst reading.
  std::uint64_t worst_decide_us() const { return worst_decide_us_; }
  std::uint64_t worst_inject_us() const { return worst_inject_us_; }

 private:
  std::array<fc::FailureSystem, kCopies> copies_{};
  PerfCounter decide_{};
  PerfCounter inject_{};
  std::uint32_t mismatches_ = 0;
  std::uint64_t worst_decide_us_ = 0;
  std::uint64_t worst_inject_us_ = 0;
};

}  // namespace fw
