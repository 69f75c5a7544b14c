// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

namespace fc {

/// A sensor the estimator's innovation gate refuses persistently: no sample of it fused for
/// `time_us` while at least `min_rejections` of its samples were refused (a GPS position jump, a
/// magnetometer offset). A sensor that delivers nothing (a GPS loss) is not refused, so it is not
/// this fault. Counted on the estimator's running fused and refused counters, so it sees every
/// sample whatever the caller's rate.
struct GateRejectionConfig {
  std::uint32_t time_us = 0;         ///< no fusion for this long, us
  std::uint32_t min_rejections = 0;  ///< and this many samples refused since the last fused one
};

/// Detection bound: for a sensor refused from its first sample after onset, at the last fused
/// sample (at most one sample period before onset) + time_us + one update. Latched until
/// reset(). Portable: no heap, takes dt (integer time).
class GateRejectionMonitor {
 public:
  explicit GateRejectionMonitor(const GateRejectionConfig& config) : config_(config) {}

  /// One update `dt_us` after the last, with the sensor's counters now. A counter that went
  /// back (the estimator restarted its counts) restarts the window. True once failed.
  bool update(std::uint32_t dt_us, std::uint32_t fused, std::uint32_t rejected);
  void reset() { *this = GateRejectionMonitor(config_); }

  bool failed() const { return failed_; }
  /// Time since the last fused sample (0 while fusing), us.
  std::uint32_t unfused_us() const { return unfused_us_; }

 private:
  GateRejectionConfig config_;
  std::uint32_t fused_ = 0;
  std::uint32_t rejected_ = 0;
  std::uint32_t unfused_us_ = 0;
  std::uint32_t rejected_since_fused_ = 0;
  bool started_ = false;
  bool failed_ = false;
};

}  // namespace fc
