// SPDX-License-Identifier: MIT
#include "shared/control/euler.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

constexpr float kDeg = 0.017453292F;

Eigen::Quaternionf from_euler(float roll, float pitch, float yaw) {
  return Eigen::Quaternionf(Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitZ()) *
                            Eigen::AngleAxisf(pitch, Eigen::Vector3f::UnitY()) *
                            Eigen::AngleAxisf(roll, Eigen::Vector3f::UnitX()));
}

TEST(Euler, RoundTrip321) {
  const fc::EulerAngles e =
      fc::euler_from_quaternion(from_euler(30 * kDeg, -20 * kDeg, 120 * kDeg));
  EXPECT_NEAR(e.roll, 30 * kDeg, 1e-5F);
  EXPECT_NEAR(e.pitch, -20 * kDeg, 1e-5F);
  EXPECT_NEAR(e.yaw, 120 * kDeg, 1e-5F);
}

TEST(Euler, RightWingDownIsPositiveRoll) {
  // Rotating FRD about +x (forward) by +10 deg puts the right wing (+y) down (+z in NED).
  const Eigen::Quaternionf q(Eigen::AngleAxisf(10 * kDeg, Eigen::Vector3f::UnitX()));
  EXPECT_GT((q * Eigen::Vector3f::UnitY()).z(), 0.0F);
  EXPECT_NEAR(fc::euler_from_quaternion(q).roll, 10 * kDeg, 1e-6F);
}

TEST(Euler, GimbalLockFoldsRollIntoYaw) {
  // At theta = 90 deg, R(0,2) = cos(psi - phi), R(1,2) = sin(psi - phi): yaw = 0.5 - 0.3, roll 0.
  const fc::EulerAngles e = fc::euler_from_quaternion(from_euler(0.3F, 90 * kDeg, 0.5F));
  EXPECT_NEAR(e.pitch, 90 * kDeg, 2e-3F);
  EXPECT_EQ(e.roll, 0.0F);
  EXPECT_NEAR(e.yaw, 0.2F, 2e-3F);
}

TEST(Euler, JacobianHandValues) {
  // phi = 30 deg, theta = 10 deg, (phi_dot, theta_dot, psi_dot) = (0.1, 0.2, 0.3) rad/s:
  //   p = 0.1 - sin10 * 0.3                  = 0.1 - 0.173648*0.3          = 0.0479055
  //   q = cos30 * 0.2 + cos10 sin30 * 0.3    = 0.173205 + 0.147721         = 0.320926
  //   r = -sin30 * 0.2 + cos30 cos10 * 0.3   = -0.1 + 0.255861             = 0.155861
  const Eigen::Vector3f w =
      fc::body_rates_from_euler_rates({0.1F, 0.2F, 0.3F}, 30 * kDeg, 10 * kDeg);
  EXPECT_NEAR(w.x(), 0.0479055F, 1e-5F);
  EXPECT_NEAR(w.y(), 0.320926F, 1e-5F);
  EXPECT_NEAR(w.z(), 0.155861F, 1e-5F);
}

TEST(Euler, JacobianMatchesAttitudeKinematics) {
  // Independent check: R^T dR/dt = [w]x for R(t) built from Euler angles moving at the given rates.
  const double phi = 0.4, th = -0.3, psi = 1.0, dphi = -0.2, dth = 0.35, dpsi = 0.5, h = 1e-6;
  auto rot = [](double a, double b, double c) {
    return Eigen::Matrix3d(Eigen::AngleAxisd(c, Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(b, Eigen::Vector3d::UnitY()) *
                           Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()));
  };
  const Eigen::Matrix3d r0 = rot(phi, th, psi);
  const Eigen::Matrix3d r1 = rot(phi + dphi * h, th + dth * h, psi + dpsi * h);
  const Eigen::Matrix3d wx = r0.transpose() * (r1 - r0) / h;
  const Eigen::Vector3f w = fc::body_rates_from_euler_rates(
      {static_cast<float>(dphi), static_cast<float>(dth), static_cast<float>(dpsi)},
      static_cast<float>(phi), static_cast<float>(th));
  EXPECT_NEAR(w.x(), wx(2, 1), 1e-4);
  EXPECT_NEAR(w.y(), wx(0, 2), 1e-4);
  EXPECT_NEAR(w.z(), wx(1, 0), 1e-4);
}

TEST(Euler, AttitudeSolutionAgreesWithTheLibraryConversion) {
  // The per-tick solution uses fast_atan2/fast_asin: within 1e-6 rad of the libm conversion
  // (written out here in double) over the whole attitude range, gimbal lock included, and the
  // same rotation matrix as euler_from_quaternion.
  float worst = 0.0F;
  for (int r = -180; r <= 180; r += 7) {
    for (int p = -90; p <= 90; p += 3) {
      for (int y = -180; y <= 180; y += 45) {
        const Eigen::Quaternionf q =
            from_euler(static_cast<float>(r) * kDeg, static_cast<float>(p) * kDeg,
                       static_cast<float>(y) * kDeg);
        const Eigen::Matrix3d m = q.normalized().toRotationMatrix().cast<double>();
        const double pitch = std::asin(std::clamp(-m(2, 0), -1.0, 1.0));
        const bool lock = std::fabs(std::fabs(pitch) - 1.5707963267948966) < 1e-3;
        const double roll = lock ? 0.0 : std::atan2(m(2, 1), m(2, 2));
        const double yaw = !lock         ? std::atan2(m(1, 0), m(0, 0))
                           : pitch > 0.0 ? std::atan2(m(1, 2), m(0, 2))
                                         : std::atan2(-m(1, 2), -m(0, 2));
        const fc::EulerAngles e = fc::euler_from_quaternion(q);
        const fc::AttitudeSolution a = fc::attitude_solution(q);
        // Roll near +-180 deg may come out as either sign: compare on the circle.
        const auto circ = [](float x, double ref) {
          return static_cast<float>(
              std::fabs(std::remainder(static_cast<double>(x) - ref, 6.283185307179586)));
        };
        worst = std::max({worst, circ(a.roll_rad, roll), circ(a.pitch_rad, pitch),
                          circ(a.yaw_rad(), yaw), circ(e.roll, roll), circ(e.yaw, yaw)});
        EXPECT_TRUE(a.r_nb.isApprox(q.normalized().toRotationMatrix(), 1e-6F));
        EXPECT_NEAR(a.yaw_rad(), e.yaw, 1e-6F);
      }
    }
  }
  EXPECT_LT(worst, 1e-6F);
}

}  // namespace
