// SPDX-License-Identifier: MIT
// The model against hand-derived small cases and against numerical differentiation: the IMU
// prediction, the block-sparse covariance prediction (F P F^T + Q with F from finite
// differences of propagate), and every measurement Jacobian.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "shared/estimation/ekf_model.hpp"

namespace {

using fc::ekf::Covariance;
using fc::ekf::ErrorVector;
using fc::ekf::kNumStates;
using fc::ekf::State;
namespace ekf = fc::ekf;

constexpr float kDt = 0.004F;

State general_state() {
  State s;
  s.q_nb = Eigen::Quaternionf(Eigen::AngleAxisf(0.7F, Eigen::Vector3f::UnitZ()) *
                              Eigen::AngleAxisf(0.2F, Eigen::Vector3f::UnitY()) *
                              Eigen::AngleAxisf(-0.3F, Eigen::Vector3f::UnitX()));
  s.vel_ned = {14.0F, -3.0F, 0.5F};
  s.pos_ned = {1.2F, -0.4F, -0.35F};  // small: float resolution limits the finite differences
  s.gyro_bias_rad_s = {0.01F, -0.02F, 0.005F};
  s.accel_bias_m_s2 = {0.1F, -0.05F, 0.2F};
  s.mag_earth_gauss = {0.21F, 0.01F, 0.43F};
  s.mag_body_gauss = {0.01F, -0.02F, 0.005F};
  s.wind_ne_m_s = {3.0F, -2.0F};
  return s;
}

TEST(EkfModel, PredictionAtRestKeepsTheState) {
  State s;
  const Eigen::Vector3f f(0.0F, 0.0F, -ekf::kGravity);
  for (int k = 0; k < 250; ++k) ekf::propagate(s, Eigen::Vector3f::Zero(), f, kDt);
  EXPECT_LT(s.vel_ned.norm(), 1e-5F);
  EXPECT_LT(s.pos_ned.norm(), 1e-5F);
  EXPECT_LT(s.q_nb.angularDistance(Eigen::Quaternionf::Identity()), 1e-6F);
}

TEST(EkfModel, PredictionIntegratesRateAndSpecificForce) {
  // Level, heading north: 1 m/s^2 forward for 1 s gives v_N = 1, p_N = 0.5; then a 0.6 rad/s
  // yaw rate with a 0.1 rad/s bias turns the heading by 0.5 rad in 1 s.
  State s;
  for (int k = 0; k < 250; ++k) {
    ekf::propagate(s, Eigen::Vector3f::Zero(), Eigen::Vector3f(1.0F, 0.0F, -ekf::kGravity), kDt);
  }
  EXPECT_NEAR(s.vel_ned.x(), 1.0F, 1e-4F);
  EXPECT_NEAR(s.pos_ned.x(), 0.5F, 1e-4F);  // trapezoidal: exact for a linear velocity
  EXPECT_NEAR(s.vel_ned.z(), 0.0F, 1e-4F);

  State r;
  r.gyro_bias_rad_s = {0.0F, 0.0F, 0.1F};
  for (int k = 0; k < 250; ++k) {
    ekf::propagate(r, Eigen::Vector3f(0.0F, 0.0F, 0.6F),
                   Eigen::Vector3f(0.0F, 0.0F, -ekf::kGravity), kDt);
  }
  const Eigen::Vector3f x_b = r.q_nb * Eigen::Vector3f::UnitX();
  EXPECT_NEAR(std::atan2(x_b.y(), x_b.x()), 0.5F, 1e-5F);
}

TEST(EkfModel, CovariancePredictionHandDerivedCases) {
  fc::EkfConfig cfg;
  const ekf::ActiveStates active{};
  const State s;  // level, north, at rest
  const Eigen::Vector3f f(0.0F, 0.0F, -ekf::kGravity);
  const auto sq = [](float x) { return x * x; };

  // Velocity uncertainty only: the trapezoidal step gives var(p) = dt^2 var(v), cov = dt var(v).
  Covariance p = Covariance::Zero();
  p(ekf::kVel, ekf::kVel) = 4.0F;
  ekf::predict_covariance(p, s, f, kDt, cfg, active);
  EXPECT_NEAR(p(ekf::kPos, ekf::kPos), sq(kDt) * 4.0F, 1e-9F);
  EXPECT_NEAR(p(ekf::kPos, ekf::kVel), kDt * 4.0F, 1e-8F);
  EXPECT_NEAR(p(ekf::kVel, ekf::kVel), 4.0F + sq(kDt * cfg.accel_noise_m_s2), 1e-6F);

  // A roll error (about north) makes east velocity error g dt theta_x; the yaw-rate bias makes
  // yaw error dt b_z.
  p.setZero();
  p(ekf::kTheta, ekf::kTheta) = 0.01F;
  p(ekf::kGyroBias + 2, ekf::kGyroBias + 2) = 1e-4F;
  ekf::predict_covariance(p, s, f, kDt, cfg, active);
  EXPECT_NEAR(p(ekf::kVel + 1, ekf::kVel + 1),
              sq(ekf::kGravity * kDt) * 0.01F + sq(kDt * cfg.accel_noise_m_s2), 1e-8F);
  EXPECT_NEAR(p(ekf::kVel + 1, ekf::kTheta), ekf::kGravity * kDt * 0.01F, 1e-7F);
  EXPECT_NEAR(p(ekf::kTheta + 2, ekf::kTheta + 2), sq(kDt) * 1e-4F + sq(kDt * cfg.gyro_noise_rad_s),
              1e-10F);
  EXPECT_NEAR(p(ekf::kTheta + 2, ekf::kGyroBias + 2), -kDt * 1e-4F, 1e-10F);
  // Inactive wind: its rows stay zero.
  EXPECT_EQ(p(ekf::kWind, ekf::kWind), 0.0F);
}

/// Column i of the transition: the propagated error of a propagated perturbation (central).
Eigen::Matrix<float, kNumStates, kNumStates> numerical_transition(const State& s,
                                                                  const Eigen::Vector3f& gyro,
                                                                  const Eigen::Vector3f& accel) {
  Eigen::Matrix<float, kNumStates, kNumStates> f;
  State nominal = s;
  ekf::propagate(nominal, gyro, accel, kDt);
  constexpr float kEps = 1e-2F;
  for (int i = 0; i < kNumStates; ++i) {
    ErrorVector d = ErrorVector::Zero();
    d(i) = kEps;
    State plus = s;
    ekf::inject(plus, d);
    State minus = s;
    ekf::inject(minus, -d);
    ekf::propagate(plus, gyro, accel, kDt);
    ekf::propagate(minus, gyro, accel, kDt);
    f.col(i) = (ekf::difference(plus, nominal) - ekf::difference(minus, nominal)) / (2.0F * kEps);
  }
  return f;
}

TEST(EkfModel, CovariancePredictionMatchesTheNumericalTransition) {
  const State s = general_state();
  const Eigen::Vector3f gyro(0.3F, -0.2F, 0.4F);
  const Eigen::Vector3f accel(2.0F, 1.0F, -9.0F);
  fc::EkfConfig cfg;
  ekf::ActiveStates active;
  active.wind = true;
  // A random symmetric positive definite P.
  std::srand(7);
  const Eigen::Matrix<float, kNumStates, kNumStates> a =
      Eigen::Matrix<float, kNumStates, kNumStates>::Random() * 0.3F;
  const Covariance p0 = a * a.transpose() + Covariance::Identity() * 0.05F;
  Covariance q = Covariance::Zero();
  ekf::predict_covariance(q, s, accel, kDt, cfg, active);
  const Eigen::Matrix<float, kNumStates, kNumStates> f = numerical_transition(s, gyro, accel);
  const Covariance reference = f * p0 * f.transpose() + q;
  Covariance p = p0;
  ekf::predict_covariance(p, s, accel, kDt, cfg, active);
  const float err = (p - reference).cwiseAbs().maxCoeff();
  std::printf("max |P - F P F^T - Q| = %g of max |P0| %g\n", static_cast<double>(err),
              static_cast<double>(p0.cwiseAbs().maxCoeff()));
  EXPECT_LT(err, 2e-4F * p0.cwiseAbs().maxCoeff());
  // And the prediction actually moved P (the comparison is not trivially P0 == P0).
  EXPECT_GT((p - p0).cwiseAbs().maxCoeff(), 1e-3F);
}

/// Checks an observation's sparse Jacobian against central differences of its prediction.
void expect_jacobian(const State& s, const std::function<ekf::Observation(const State&)>& h,
                     float eps, float tol) {
  const ekf::Observation o = h(s);
  Eigen::Matrix<float, 1, kNumStates> analytic = Eigen::Matrix<float, 1, kNumStates>::Zero();
  for (int j = 0; j < o.h.n; ++j) {
    analytic(o.h.index[static_cast<std::size_t>(j)]) += o.h.value[static_cast<std::size_t>(j)];
  }
  for (int i = 0; i < kNumStates; ++i) {
    ErrorVector d = ErrorVector::Zero();
    d(i) = eps;
    State plus = s;
    ekf::inject(plus, d);
    State minus = s;
    ekf::inject(minus, -d);
    const float numeric = (h(plus).predicted - h(minus).predicted) / (2.0F * eps);
    EXPECT_NEAR(analytic(i), numeric, tol) << "state " << i;
  }
}

TEST(EkfModel, MagnetometerJacobianMatchesNumerical) {
  const State s = general_state();
  for (int axis = 0; axis < 3; ++axis) {
    SCOPED_TRACE(axis);
    expect_jacobian(
        s, [axis](const State& x) { return ekf::observe_mag(x, axis); }, 1e-3F, 2e-3F);
  }
}

TEST(EkfModel, AirspeedJacobianMatchesNumerical) {
  expect_jacobian(
      general_state(), [](const State& x) { return ekf::observe_airspeed(x); }, 1e-2F, 1e-3F);
}

TEST(EkfModel, SideslipJacobianMatchesNumerical) {
  expect_jacobian(
      general_state(), [](const State& x) { return ekf::observe_sideslip(x); }, 1e-3F, 1e-3F);
  // And a small case by hand: level, heading north, no wind, 20 m/s north and 1 m/s east is a
  // sideslip of 1/20; d(beta)/d(v_east) = 1/20, d(beta)/d(v_north) = -1/400, and a yaw error
  // rotates the body: d(beta)/d(theta_z) = -(20 * 20 + 1 * 1)/400.
  State s;
  s.vel_ned = {20.0F, 1.0F, 0.0F};
  const ekf::Observation o = ekf::observe_sideslip(s);
  EXPECT_NEAR(o.predicted, 0.05F, 1e-6F);
  Eigen::Matrix<float, 1, kNumStates> h = Eigen::Matrix<float, 1, kNumStates>::Zero();
  for (int j = 0; j < o.h.n; ++j)
    h(o.h.index[static_cast<std::size_t>(j)]) = o.h.value[static_cast<std::size_t>(j)];
  EXPECT_NEAR(h(ekf::kVel), -1.0F / 400.0F, 1e-6F);
  EXPECT_NEAR(h(ekf::kVel + 1), 1.0F / 20.0F, 1e-6F);
  EXPECT_NEAR(h(ekf::kWind + 1), -1.0F / 20.0F, 1e-6F);
  EXPECT_NEAR(h(ekf::kTheta + 2), -401.0F / 400.0F, 1e-5F);
  // No forward airspeed: nothing to fuse.
  State back;
  EXPECT_EQ(ekf::observe_sideslip(back).h.n, 0);
}

TEST(EkfModel, DeclinationJacobianMatchesNumerical) {
  expect_jacobian(
      general_state(), [](const State& x) { return ekf::observe_declination(x); }, 1e-4F, 2e-2F);
}

TEST(EkfModel, StateObservationsAreTheirStates) {
  const State s = general_state();
  for (int i : {ekf::kVel, ekf::kVel + 1, ekf::kVel + 2, ekf::kPos, ekf::kPos + 1}) {
    expect_jacobian(
        s,
        [i](const State& x) {
          ekf::Observation o = ekf::observe_state(i);
          o.predicted = i < ekf::kPos ? x.vel_ned(i - ekf::kVel) : x.pos_ned(i - ekf::kPos);
          return o;
        },
        1e-2F, 1e-3F);
  }
  // Height is minus the down position.
  expect_jacobian(
      s,
      [](const State& x) {
        ekf::Observation o = ekf::observe_state(ekf::kPos + 2, -1.0F);
        o.predicted = -x.pos_ned.z();
        return o;
      },
      1e-2F, 1e-3F);
}

TEST(EkfModel, InjectAndDifferenceAreInverse) {
  const State s = general_state();
  ErrorVector d;
  for (int i = 0; i < kNumStates; ++i) d(i) = 0.01F * static_cast<float>(i % 5 + 1);
  State t = s;
  ekf::inject(t, d);
  EXPECT_LT((ekf::difference(t, s) - d).cwiseAbs().maxCoeff(), 1e-5F);
}

}  // namespace
