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
/// The same from the rotation matrix R (FRD body -> NED). Within 4e-7 rad of the libm forms.
EulerAngles euler_from_rotation(const Eigen::Matrix3f& r_nb);

/// The attitude as the controllers read it, converted once per tick: the position controller
/// (50 Hz) and the attitude loops (250 Hz) share it instead of each converting the quaternion.
/// Yaw is left out: only the position controller's take-off needs it (yaw_rad()).
struct AttitudeSolution {
  Eigen::Matrix3f r_nb = Eigen::Matrix3f::Identity();  ///< FRD body -> NED
  float roll_rad = 0.0F;                               ///< as euler_from_rotation(r_nb)
  float pitch_rad = 0.0F;

  float yaw_rad() const;  ///< from r_nb and pitch_rad (not recomputing the other two)
};
AttitudeSolution attitude_solution(const Eigen::Quaternionf& q_nb);

/// Euler-angle rates (phi_dot, theta_dot, psi_dot), rad/s, to FRD body rates (p, q, r), rad/s:
///   p = phi_dot - sin(theta) psi_dot
///   q = cos(phi) theta_dot + cos(theta) sin(phi) psi_dot
///   r = -sin(phi) theta_dot + cos(phi) cos(theta) psi_dot
Eigen::Vector3f body_rates_from_euler_rates(const Eigen::Vector3f& euler_rates, float roll_rad,
                                            float pitch_rad);

}  // namespace fc
