// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace fc {

/// Tait-Bryan angles, 3-2-1 (yaw, pitch, roll) as PX4's matrix::Eulerf, rad.
struct EulerAngles {
  float roll = 0.0F;   ///< phi, rad, positive right wing down
  float pitch = 0.0F;  ///< theta, rad, positive nose up
  float yaw = 0.0F;    ///< psi, rad, from north, positive clockwise seen from above
};

/// Euler angles of an FRD body -> NED attitude. At pitch +-90 deg roll is set to 0 (gimbal lock).
EulerAngles euler_from_quaternion(const Eigen::Quaternionf& q_nb);

/// Euler-angle rates (phi_dot, theta_dot, psi_dot), rad/s, to FRD body rates (p, q, r), rad/s:
///   p = phi_dot - sin(theta) psi_dot
///   q = cos(phi) theta_dot + cos(theta) sin(phi) psi_dot
///   r = -sin(phi) theta_dot + cos(phi) cos(theta) psi_dot
Eigen::Vector3f body_rates_from_euler_rates(const Eigen::Vector3f& euler_rates, float roll_rad,
                                            float pitch_rad);

}  // namespace fc
