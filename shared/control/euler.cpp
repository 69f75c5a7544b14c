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

bool gimbal_lock(float pitch_rad) {
  return std::fabs(std::fabs(pitch_rad) - kHalfPi) < kGimbalLockBand;
}

// R = Rz(psi) Ry(theta) Rx(phi) maps FRD body to NED; R(2,0) = -sin(theta). The fast forms are
// within 4e-7 rad of the library's (fast_atan2_test): the conversion runs every tick.
AttitudeSolution solve(const Eigen::Matrix3f& r) {
  AttitudeSolution a;
  a.r_nb = r;
  a.pitch_rad = fast_asin(-r(2, 0));
  a.roll_rad = gimbal_lock(a.pitch_rad) ? 0.0F : fast_atan2(r(2, 1), r(2, 2));
  return a;
}

/// Yaw of `r` whose pitch is `pitch_rad`; in gimbal lock the roll is folded into the yaw.
float yaw_of(const Eigen::Matrix3f& r, float pitch_rad) {
  if (!gimbal_lock(pitch_rad)) return fast_atan2(r(1, 0), r(0, 0));
  return pitch_rad > 0.0F ? fast_atan2(r(1, 2), r(0, 2)) : fast_atan2(-r(1, 2), -r(0, 2));
}

}  // namespace

EulerAngles euler_from_quaternion(const Eigen::Quaternionf& q_nb) {
  return euler_from_rotation(q_nb.normalized().toRotationMatrix());
}

AttitudeSolution attitude_solution(const Eigen::Quaternionf& q_nb) {
  return solve(q_nb.normalized().toRotationMatrix());
}

float AttitudeSolution::yaw_rad() const {
  return yaw_of(r_nb, pitch_rad);
}

EulerAngles euler_from_rotation(const Eigen::Matrix3f& r) {
  const AttitudeSolution a = solve(r);
  return {a.roll_rad, a.pitch_rad, yaw_of(r, a.pitch_rad)};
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
