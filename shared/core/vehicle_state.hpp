// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace fc {

/// What the controllers know about the vehicle: truth from the simulator (or
/// HIL_STATE_QUATERNION), or in SITL the onboard estimator's output (shared/estimation). Frames:
/// NED world (origin at home), FRD body.
struct VehicleState {
  std::uint64_t time_us = 0;                                 ///< time of validity, us
  Eigen::Quaternionf q_nb = Eigen::Quaternionf::Identity();  ///< attitude, FRD body -> NED
  Eigen::Vector3f rates_b = Eigen::Vector3f::Zero();         ///< body rate, rad/s, FRD
  Eigen::Vector3f pos_ned = Eigen::Vector3f::Zero();         ///< position from home, m, NED
  Eigen::Vector3f vel_ned = Eigen::Vector3f::Zero();         ///< ground velocity, m/s, NED
  Eigen::Vector3f accel_b = Eigen::Vector3f::Zero();         ///< specific force, m/s^2, FRD
  float airspeed_ias = 0.0F;                                 ///< indicated airspeed, m/s
  float airspeed_tas = 0.0F;                                 ///< true airspeed, m/s
  bool airspeed_valid = false;                               ///< IAS finite and fresh
  bool landed = true;                                        ///< on the ground (integrators reset)
};

}  // namespace fc
