// SPDX-License-Identifier: MIT
#pragma once
// PX4 v1.10's fixed-wing land detector (FixedwingLandDetector) on the board's sensor input, for a
// board that estimates onboard (it has no true state to take "landed" from): landed once, for
// LNDFW_TRIG_TIME (2 s), true airspeed < LNDFW_AIRSPD_MAX (8 m/s), GPS horizontal speed <
// LNDFW_VEL_XY_MAX (5 m/s), vertical speed < LNDFW_VEL_Z_MAX (3 m/s) and the low-passed
// horizontal specific force < LNDFW_XYACC_MAX (8 m/s^2); airborne at once when one is exceeded.
// PX4 reads the estimate's velocity and acceleration; here the latest GPS velocity and the
// accelerometer stand for them, so that the verdict is ready before the estimator runs. Starts
// landed (power-up on the ground).
#include <cmath>
#include <cstdint>

#include "firmware/app/sensor_input.hpp"

namespace fw {

class FwLandDetector {
 public:
  static constexpr std::uint64_t kTriggerTimeUs = 2'000'000;  ///< LNDFW_TRIG_TIME
  static constexpr float kAirspeedMaxM_s = 8.0F;              ///< LNDFW_AIRSPD_MAX
  static constexpr float kVelXyMaxM_s = 5.0F;                 ///< LNDFW_VEL_XY_MAX
  static constexpr float kVelZMaxM_s = 3.0F;                  ///< LNDFW_VEL_Z_MAX
  static constexpr float kXyAccelMaxM_s2 = 8.0F;              ///< LNDFW_XYACC_MAX

  /// The verdict for the step at `in.imu.time_us` (its GPS velocity when fresh, else the last).
  bool update(const SensorInput& in) {
    if (in.gps_fresh) gps_vel_ned_ = in.gps.vel_ned_m_s;
    // PX4's filter on the horizontal acceleration: 0.8 old + 0.2 new per land-detector cycle.
    const float xy_accel = std::hypot(in.imu.accel_m_s2.x(), in.imu.accel_m_s2.y());
    xy_accel_filtered_ = 0.8F * xy_accel_filtered_ + 0.2F * xy_accel;
    const bool still = (!in.airspeed_valid || in.airspeed.tas_m_s < kAirspeedMaxM_s) &&
                       gps_vel_ned_.head<2>().norm() < kVelXyMaxM_s &&
                       std::fabs(gps_vel_ned_.z()) < kVelZMaxM_s &&
                       xy_accel_filtered_ < kXyAccelMaxM_s2;
    const std::uint64_t t = in.imu.time_us;
    if (!still) {
      landed_ = false;
      still_since_us_ = t;
    } else if (!landed_ && t - still_since_us_ >= kTriggerTimeUs) {
      landed_ = true;
    }
    return landed_;
  }
  bool landed() const { return landed_; }

 private:
  Eigen::Vector3f gps_vel_ned_ = Eigen::Vector3f::Zero();
  float xy_accel_filtered_ = 0.0F;
  std::uint64_t still_since_us_ = 0;
  bool landed_ = true;
};

}  // namespace fw
