// SPDX-License-Identifier: MIT
#include "shared/failsafe/airspeed_monitor.hpp"

namespace fc {

bool AirspeedMonitor::update(std::uint32_t dt_us, float ias_m_s, float ground_speed_m_s,
                             float tas_test_ratio) {
  if (fault_ != AirspeedFault::None) return true;
  innov_high_us_ = tas_test_ratio > config_.tas_innov_max ? innov_high_us_ + dt_us : 0U;
  if (innov_high_us_ >= config_.tas_innov_time_us) {
    fault_ = AirspeedFault::Innovation;
  } else if (stuck_.update(dt_us, ias_m_s, ground_speed_m_s)) {
    fault_ = AirspeedFault::Stuck;
  }
  return fault_ != AirspeedFault::None;
}

}  // namespace fc
