// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "shared/failsafe/stuck_value_monitor.hpp"

namespace fc {

/// Why the airspeed was declared failed.
enum class AirspeedFault : std::uint8_t {
  None,
  Stuck,       ///< constant within noise while the ground speed changed (blocked pitot)
  Innovation,  ///< the estimator's airspeed test ratio over COM_TAS_FS_INNOV for COM_TAS_FS_T1
};

struct AirspeedMonitorConfig {
  /// Indicated airspeed within 0.02 m/s (a pitot's noise is some 0.1-0.5 m/s) for 2 s while the
  /// ground speed moves by 2 m/s.
  StuckValueConfig stuck{0.02F, 2.0F, 2'000'000};
  float tas_innov_max = 1.0F;                   ///< COM_TAS_FS_INNOV (PX4 v1.10 default)
  std::uint32_t tas_innov_time_us = 3'000'000;  ///< COM_TAS_FS_T1 (PX4 v1.10 default), us
};

/// The airspeed checks of PX4 v1.10's commander (airspeed_use_check: the estimator's true
/// airspeed test ratio above COM_TAS_FS_INNOV continuously for COM_TAS_FS_T1) plus a stuck-value
/// check PX4 does not have. Either fault sets `use_inhibit` (airspeed_validated's
/// aspd_use_inhibit): the controllers then fly without airspeed (TECS' airspeed-less mode, the
/// rate loops scaled at FW_AIRSPD_TRIM). Latched: PX4's recovery after COM_TAS_FS_T2 of good
/// ratios is not modelled. Detection bounds: the stuck check's (StuckValueMonitor), and onset of
/// a ratio above the limit + tas_innov_time_us + one update.
class AirspeedMonitor {
 public:
  explicit AirspeedMonitor(const AirspeedMonitorConfig& config = {})
      : config_(config), stuck_(config.stuck) {}

  /// One update `dt_us` after the last, in the air. `ias_m_s`: the controllers' airspeed
  /// (NaN when there is none); `ground_speed_m_s` from the estimate; `tas_test_ratio` from the
  /// estimator's status. True once failed.
  bool update(std::uint32_t dt_us, float ias_m_s, float ground_speed_m_s, float tas_test_ratio);

  bool use_inhibit() const { return fault_ != AirspeedFault::None; }
  AirspeedFault fault() const { return fault_; }

 private:
  AirspeedMonitorConfig config_;
  StuckValueMonitor stuck_;
  std::uint32_t innov_high_us_ = 0;  ///< how long the ratio has been over the limit
  AirspeedFault fault_ = AirspeedFault::None;
};

}  // namespace fc
