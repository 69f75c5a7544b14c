// SPDX-License-Identifier: MIT
#include "shared/control/euler.hpp"

#include <algorithm>
#include <cmath>

#include "shared/core/fast_atan2.hpp"
#include "shared/core/sin_cos.hpp"

namespace fc {

namespace {
constexpr float kHalfPi = 1.57079633F;
constexpr float kGimbalLockBand = 1.0e-3F;  // rad, PX4 matrix::Euler's threshold
}  // namespace

EulerAngles euler_from_quaternion(const Eigen::Quaternionf& q_nb) {
  return euler_from_rotation(q_nb.normalized().toRotationMatrix());
}

AttitudeSolution attitude_solution(const Eigen::Quaternionf& q_nb) {
  AttitudeSolution a;
  a.r_nb = q_nb.normalized().toRotationMatrix();
  const Eigen::Matrix3f& r = a.r_nb;
  // The fast forms (within 4e-7 rad of the library's): this runs every tick.
  a.pitch_rad = fast_asin(-r(2, 0));
  const bool gimbal_lock = std::fabs(std::fabs(a.pitch_rad) - kHalfPi) < kGimbalLockBand;
  a.roll_rad = gimbal_lock ? 0.0F : fast_atan2(r(2, 1), r(2, 2));
  return a;
}

EulerAngles euler_from_rotation(const Eigen::Matrix3f& r) {
  // R = Rz(psi) Ry(theta) Rx(phi) maps FRD body to NED; R(2,0) = -sin(theta).
  EulerAngles e;
  e.pitch = std::asin(std::clamp(-r(2, 0), -1.0F, 1.0F));
  if (std::fabs(e.pitch - kHalfPi) < kGimbalLockBand) {
    e.yaw = std::atan2(r(1, 2), r(0, 2));  // roll folded into yaw, roll := 0
  } else if (std::fabs(e.pitch + kHalfPi) < kGimbalLockBand) {
    e.yaw = std::atan2(-r(1, 2), -r(0, 2));
  } else {
    e.roll = std::atan2(r(2, 1), r(2, 2));
    e.yaw = std::atan2(r(1, 0), r(0, 0));
  }
  return e;
}

Eigen::Vector3f body_rates_from_euler_rates(const Eigen::Vector3f& euler_rates, float roll_rad,
                                            float pitch_rad) {
  const SinCos phi = sin_cos(roll_rad);
  const SinCos theta = sin_cos(pitch_rad);
  const float phi_dot = euler_rates.x();
  const float theta_dot = euler_rates.y();
  const float psi_dot = euler_rates.z();
  return {phi_dot - theta.sin * psi_dot, phi.cos * theta_dot + theta.cos * phi.sin * psi_dot,
          -phi.sin * theta_dot + phi.cos * theta.cos * psi_dot};
}

}  // namespace fc
