// SPDX-License-Identifier: MIT
#pragma once
// The sensor samples the estimator takes. Stamps are arrival times on the flight clock; the
// estimator subtracts the configured sensor delay to get the time of validity.
#include <Eigen/Core>
#include <cstdint>

namespace fc {

struct ImuSample {
  std::uint64_t time_us = 0;
  float dt_s = 0.0F;                                     ///< time since the previous sample
  Eigen::Vector3f gyro_rad_s = Eigen::Vector3f::Zero();  ///< body rate, rad/s, FRD
  Eigen::Vector3f accel_m_s2 = Eigen::Vector3f::Zero();  ///< specific force, m/s^2, FRD
};

struct GpsSample {
  std::uint64_t time_us = 0;
  Eigen::Vector3f pos_ned_m = Eigen::Vector3f::Zero();    ///< from the origin, m, NED
  Eigen::Vector3f vel_ned_m_s = Eigen::Vector3f::Zero();  ///< m/s, NED
};

struct BaroSample {
  std::uint64_t time_us = 0;
  float alt_m = 0.0F;  ///< pressure altitude, m (any datum: the filter learns the offset)
};

struct MagSample {
  std::uint64_t time_us = 0;
  Eigen::Vector3f field_gauss = Eigen::Vector3f::Zero();  ///< gauss, FRD
};

struct AirspeedSample {
  std::uint64_t time_us = 0;
  float tas_m_s = 0.0F;  ///< true airspeed, m/s
};

}  // namespace fc
