// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>

namespace fc {

/// Body-rate setpoint limits, rad/s (from FW_R_RMAX, FW_P_RMAX_POS/NEG, FW_Y_RMAX in deg/s).
/// A plain clamp, as v1.10's ECL controllers do: a limit of 0 pins that rate setpoint to 0
/// (v1.10 has no "small means unlimited" rule). Defaults are the v1.10 parameter defaults.
struct BodyRateLimits {
  float roll_max = 1.2217305F;        ///< |p_sp| bound, rad/s (70 deg/s)
  float pitch_max_up = 1.0471976F;    ///< q_sp upper bound (nose up), rad/s (60 deg/s)
  float pitch_max_down = 1.0471976F;  ///< -q_sp upper bound (nose down), rad/s, positive (60)
  float yaw_max = 0.87266463F;        ///< |r_sp| bound, rad/s (50 deg/s)
};

/// Clamps (p, q, r) setpoints, rad/s FRD, to the limits. Non-finite components stay non-finite
/// (the rate loops reject them).
Eigen::Vector3f clamp_body_rates(const Eigen::Vector3f& body_rate_sp, const BodyRateLimits& limits);

}  // namespace fc
