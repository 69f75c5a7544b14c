// SPDX-License-Identifier: MIT
#include "shared/control/euler.hpp"

#include <algorithm>
#include <cmath>

namespace fc {

namespace {
constexpr float kHalfPi = 1.57079633F;
constexpr float kGimbalLockBand = 1.0e-3F;  // rad, PX4 matrix::Euler's threshold
}  // namespace

EulerAngles euler_from_quaternion(const Eigen::Quaternionf& q_nb) {
  // R = Rz(psi) Ry(theta) Rx(phi) maps FRD body to NED; R(2,0) = -sin(theta).
  const Eigen::Matrix3f r = q_nb.normalized().toRotationMatrix();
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
  const float sphi = std::sin(roll_rad);
  const float cphi = std::cos(roll_rad);
  const float sth = std::sin(pitch_rad);
  const float cth = std::cos(pitch_rad);
  const float phi_dot = euler_rates.x();
  const float theta_dot = euler_rates.y();
  const float psi_dot = euler_rates.z();
  return {phi_dot - sth * psi_dot, cphi * theta_dot + cth * sphi * psi_dot,
          -sphi * theta_dot + cphi * cth * psi_dot};
}

}  // namespace fc
