// SPDX-License-Identifier: MIT
#include "firmware/app/sensor_monitors.hpp"

#include <cmath>
#include <limits>

namespace fw {

void SensorMonitors::update(std::uint64_t now_us, const SensorInput& in, const fc::EkfOutput& e,
                            const fc::EkfStatus& s) {
  const std::uint64_t d = started_ && now_us > last_us_ ? now_us - last_us_ : 0U;
  const auto dt_us = static_cast<std::uint32_t>(d < 0xFFFF'FFFFU ? d : 0xFFFF'FFFFU);
  started_ = true;
  last_us_ = now_us;

  if (in.gps_fresh) {
    gps_seen_ = true;
    gps_failed_ = false;
    last_gps_us_ = now_us;
    gps_height_m_ = -in.gps.pos_ned_m.z();
  } else if (gps_seen_) {
    const std::uint64_t silent = now_us - last_gps_us_;
    if (silent >= kGpsNoAidUs && faults_.gps_dead_reckoning_us == 0) {
      faults_.gps_dead_reckoning_us = now_us;
    }
    if (silent >= std::uint64_t{kGpsNoAidUs} + kPosFailsafeDelayUs && !gps_failed_) {
      gps_failed_ = true;
      if (faults_.gps_lost_us == 0) faults_.gps_lost_us = now_us;
    }
  }
  if (in.landed) return;  // nothing moves against a stuck value on the ground

  const float ground_speed = std::hypot(e.vel_ned.x(), e.vel_ned.y());
  const float ias =
      in.airspeed_valid ? in.airspeed_ias_m_s : std::numeric_limits<float>::quiet_NaN();
  if (!airspeed_.use_inhibit() && airspeed_.update(dt_us, ias, ground_speed, s.tas_test_ratio)) {
    faults_.airspeed_us = now_us;
    faults_.airspeed = airspeed_.fault();
  }
  const float gps_height =
      gps_seen_ && !gps_failed_ ? gps_height_m_ : std::numeric_limits<float>::quiet_NaN();
  if (!baro_.stuck() && baro_.update(dt_us, in.baro.alt_m, gps_height)) {
    faults_.baro_stuck_us = now_us;
  }
}

}  // namespace fw
