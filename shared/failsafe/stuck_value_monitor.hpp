// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

namespace fc {

/// A stuck sensor: its value stays within `band` of where a window started for at least
/// `time_us` while an independent motion signal moves by at least `motion_min` in that window
/// (a blocked pitot against the ground speed, a frozen barometer against the GPS height). A
/// live sensor's noise leaves the band long before `time_us`; a vehicle that does not move
/// leaves nothing to compare against, so nothing is decided.
struct StuckValueConfig {
  float band = 0.0F;          ///< the value's tolerance, in its unit (below the sensor's noise)
  float motion_min = 0.0F;    ///< the motion signal's excursion that must be seen, in its unit
  std::uint32_t time_us = 0;  ///< the least window, us
};

/// Detection bound: for a value stuck from t0 (its first sample after onset), at
/// t0 + max(time_us, t_motion) + one update, where t_motion is the time the motion signal takes
/// to move by motion_min after t0. Latched until reset(). Portable: no heap, takes dt (integer
/// time).
class StuckValueMonitor {
 public:
  explicit StuckValueMonitor(const StuckValueConfig& config) : config_(config) {}

  /// One update `dt_us` after the last; `value` the sensor's latest sample, `motion` the
  /// independent signal. A non-finite value or motion restarts the window. True once stuck.
  bool update(std::uint32_t dt_us, float value, float motion);
  void reset() { *this = StuckValueMonitor(config_); }

  bool stuck() const { return stuck_; }
  /// The current window's length, us.
  std::uint32_t window_us() const { return window_us_; }
  const StuckValueConfig& config() const { return config_; }

 private:
  StuckValueConfig config_;
  float ref_ = 0.0F;
  float motion_lo_ = 0.0F;
  float motion_hi_ = 0.0F;
  std::uint32_t window_us_ = 0;
  bool started_ = false;
  bool stuck_ = false;
};

}  // namespace fc
