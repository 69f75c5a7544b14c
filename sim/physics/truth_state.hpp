// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace sim {

/// The simulator's true state of the aircraft, double precision. Frames: NED world (origin at
/// home on the ground), FRD body.
struct TruthState {
  std::uint64_t time_us = 0;
  Eigen::Quaterniond q_nb = Eigen::Quaterniond::Identity();  ///< FRD -> NED
  Eigen::Vector3d rates_frd = Eigen::Vector3d::Zero();       ///< rad/s
  Eigen::Vector3d pos_ned = Eigen::Vector3d::Zero();         ///< m from home
  Eigen::Vector3d vel_ned = Eigen::Vector3d::Zero();         ///< ground velocity, m/s
  Eigen::Vector3d accel_frd = Eigen::Vector3d::Zero();       ///< specific force, m/s^2
  Eigen::Vector3d wind_ned = Eigen::Vector3d::Zero();        ///< air velocity, m/s
  double airspeed_tas = 0.0;                                 ///< m/s
  double airspeed_ias = 0.0;                                 ///< m/s (sea-level density)
  double alpha_rad = 0.0;                                    ///< body angle of attack
  double beta_rad = 0.0;                                     ///< sideslip
  double density = 1.225;                                    ///< kg/m^3
  double thrust_n = 0.0;
  bool in_contact = false;  ///< touching the ground this step
};

}  // namespace sim
