// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>

namespace fc {

/// Body-rate setpoint limits, rad/s (from FW_R_RMAX, FW_P_RMAX_POS/NEG, FW_Y_RMAX in deg/s).
/// A limit <= 0.01 rad/s means "no limit", PX4's rule for FW_Y_RMAX applied to every axis, so a
/// parameter set to 0 never pins a setpoint to zero.
struct BodyRateLimits {
  float roll_max = 0.0F;        ///< |p_sp| bound, rad/s
  float pitch_max_up = 0.0F;    ///< q_sp upper bound (nose up), rad/s
  float pitch_max_down = 0.0F;  ///< -q_sp upper bound (nose down), rad/s, positive
  float yaw_max = 0.0F;         ///< |r_sp| bound, rad/s
};

/// Clamps (p, q, r) setpoints, rad/s FRD, to the limits. Non-finite components stay non-finite
/// (the rate loops reject them).
Eigen::Vector3f clamp_body_rates(const Eigen::Vector3f& body_rate_sp, const BodyRateLimits& limits);

}  // namespace fc
