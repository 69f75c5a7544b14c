// SPDX-License-Identifier: MIT
#include "shared/estimation/ekf_model.hpp"

#include <array>
#include <cmath>

namespace fc::ekf {
namespace {

Eigen::Matrix3f skew(const Eigen::Vector3f& v) {
  Eigen::Matrix3f m;
  m << 0.0F, -v.z(), v.y(), v.z(), 0.0F, -v.x(), -v.y(), v.x(), 0.0F;
  return m;
}

/// The rotation vector of a unit quaternion (shortest way round).
Eigen::Vector3f rotation_vector(Eigen::Quaternionf q) {
  if (q.w() < 0.0F) q.coeffs() = -q.coeffs();
  const float s = q.vec().norm();
  if (s < 1e-7F) return 2.0F * q.vec();
  return 2.0F * std::atan2(s, q.w()) / s * q.vec();
}

/// X <- F X on the rows F changes (any column count): velocity rows first (they read the attitude
/// rows before those change), then position, then attitude.
template <int Cols>
void apply_transition_rows(Eigen::Matrix<float, kNumStates, Cols>& X, const Eigen::Matrix3f& a,
                           const Eigen::Matrix3f& b, const Eigen::Matrix3f& c, float dt) {
  const Eigen::Matrix<float, 3, Cols> vel_old = X.template middleRows<3>(kVel);
  X.template middleRows<3>(kVel) +=
      b * X.template middleRows<3>(kTheta) + c * X.template middleRows<3>(kAccelBias);
  X.template middleRows<3>(kPos) += 0.5F * dt * (vel_old + X.template middleRows<3>(kVel));
  X.template middleRows<3>(kTheta) += a * X.template middleRows<3>(kGyroBias);
}

/// The 9 states whose rows and columns the prediction changes.
constexpr std::array<int, 9> kPredicted = {kTheta,   kTheta + 1, kTheta + 2, kVel,    kVel + 1,
                                           kVel + 2, kPos,       kPos + 1,   kPos + 2};

}  // namespace

Eigen::Quaternionf rotation(const Eigen::Vector3f& theta) {
  const float a2 = theta.squaredNorm();
  if (a2 < 0.01F) {
    // Below 0.1 rad (every IMU step: 25 rad/s over 4 ms) the series to the 4th order is exact in
    // float (its error, angle^4 / 384, is under 3e-7) and needs no sqrt, sin or cos.
    const float w = 1.0F - a2 * (1.0F / 8.0F) + a2 * a2 * (1.0F / 384.0F);
    const float v = 0.5F - a2 * (1.0F / 48.0F);
    return Eigen::Quaternionf(w, v * theta.x(), v * theta.y(), v * theta.z()).normalized();
  }
  const float angle = std::sqrt(a2);
  return Eigen::Quaternionf(Eigen::AngleAxisf(angle, theta / angle));
}

bool State::all_finite() const {
  return q_nb.coeffs().allFinite() && vel_ned.allFinite() && pos_ned.allFinite() &&
         gyro_bias_rad_s.allFinite() && accel_bias_m_s2.allFinite() &&
         mag_earth_gauss.allFinite() && mag_body_gauss.allFinite() && wind_ne_m_s.allFinite();
}

void inject(State& s, const ErrorVector& dx) {
  s.q_nb = (rotation(dx.segment<3>(kTheta)) * s.q_nb).normalized();
  s.vel_ned += dx.segment<3>(kVel);
  s.pos_ned += dx.segment<3>(kPos);
  s.gyro_bias_rad_s += dx.segment<3>(kGyroBias);
  s.accel_bias_m_s2 += dx.segment<3>(kAccelBias);
  s.mag_earth_gauss += dx.segment<3>(kMagEarth);
  s.mag_body_gauss += dx.segment<3>(kMagBody);
  s.wind_ne_m_s += dx.segment<2>(kWind);
}

ErrorVector difference(const State& a, const State& b) {
  ErrorVector d;
  d.segment<3>(kTheta) = rotation_vector(a.q_nb * b.q_nb.conjugate());
  d.segment<3>(kVel) = a.vel_ned - b.vel_ned;
  d.segment<3>(kPos) = a.pos_ned - b.pos_ned;
  d.segment<3>(kGyroBias) = a.gyro_bias_rad_s - b.gyro_bias_rad_s;
  d.segment<3>(kAccelBias) = a.accel_bias_m_s2 - b.accel_bias_m_s2;
  d.segment<3>(kMagEarth) = a.mag_earth_gauss - b.mag_earth_gauss;
  d.segment<3>(kMagBody) = a.mag_body_gauss - b.mag_body_gauss;
  d.segment<2>(kWind) = a.wind_ne_m_s - b.wind_ne_m_s;
  return d;
}

void propagate(State& s, const Eigen::Vector3f& gyro_rad_s, const Eigen::Vector3f& accel_m_s2,
               float dt_s) {
  const Eigen::Vector3f w = gyro_rad_s - s.gyro_bias_rad_s;
  const Eigen::Vector3f f = accel_m_s2 - s.accel_bias_m_s2;
  const Eigen::Matrix3f r = s.q_nb.toRotationMatrix();
  const Eigen::Vector3f v_old = s.vel_ned;
  s.vel_ned += (r * f + Eigen::Vector3f(0.0F, 0.0F, kGravity)) * dt_s;
  s.pos_ned += 0.5F * dt_s * (v_old + s.vel_ned);  // trapezoidal, as EKF2
  s.q_nb = (s.q_nb * rotation(w * dt_s)).normalized();
}

void predict_covariance(Covariance& P, const State& s, const Eigen::Vector3f& accel_m_s2,
                        float dt_s, const EkfConfig& cfg, const ActiveStates& active) {
  // Error dynamics over dt (global attitude error, R the body->NED rotation, f the corrected
  // specific force):
  //   dtheta' = dtheta - R dt dbg
  //   dv'     = dv - [R f]x dt dtheta - R dt dba
  //   dp'     = dp + dt/2 (dv + dv')            (the trapezoidal position step)
  const Eigen::Matrix3f r = s.q_nb.toRotationMatrix();
  const Eigen::Vector3f f_ned = r * (accel_m_s2 - s.accel_bias_m_s2);
  const Eigen::Matrix3f a = -r * dt_s;
  const Eigen::Matrix3f b = -skew(f_ned) * dt_s;
  const Eigen::Matrix3f c =
      active.accel_bias ? Eigen::Matrix3f(-r * dt_s) : Eigen::Matrix3f::Zero();
  // P' = F P F^T with F the identity outside the 9 predicted rows: A = F P changes only those
  // rows; P' = A F^T then equals A outside the predicted columns, and its predicted rows are
  // (F A^T)^T, F applied to the 23x9 matrix X = A(predicted rows, :)^T. The rest of P is
  // untouched (no dense product, no full transpose).
  apply_transition_rows<kNumStates>(P, a, b, c, dt_s);
  Eigen::Matrix<float, kNumStates, 9> xt;
  for (int m = 0; m < 9; ++m)
    xt.col(m) = P.row(kPredicted[static_cast<std::size_t>(m)]).transpose();
  apply_transition_rows<9>(xt, a, b, c, dt_s);
  for (int m = 0; m < 9; ++m) {
    const int t = kPredicted[static_cast<std::size_t>(m)];
    P.row(t) = xt.col(m).transpose();
    P.col(t) = xt.col(m);
  }

  auto add_diag = [&P](int first, int count, float var) {
    for (int i = first; i < first + count; ++i) P(i, i) += var;
  };
  const auto sq = [](float x) { return x * x; };
  add_diag(kTheta, 3, sq(dt_s * cfg.gyro_noise_rad_s));
  add_diag(kVel, 3, sq(dt_s * cfg.accel_noise_m_s2));
  add_diag(kGyroBias, 3, sq(dt_s * cfg.gyro_bias_noise_rad_s2));
  if (active.accel_bias) add_diag(kAccelBias, 3, sq(dt_s * cfg.accel_bias_noise_m_s3));
  if (active.mag) {
    add_diag(kMagEarth, 3, sq(dt_s * cfg.mag_earth_noise_gauss_s));
    add_diag(kMagBody, 3, sq(dt_s * cfg.mag_body_noise_gauss_s));
  }
  if (active.wind) add_diag(kWind, 2, sq(dt_s * cfg.wind_noise_m_s2));
  // The predicted rows and columns were written from the same vectors, so only the 9x9 block
  // where they cross can have lost symmetry to rounding.
  for (int row = 0; row < 9; ++row) {
    for (int col = row + 1; col < 9; ++col) {
      const float v = 0.5F * (P(row, col) + P(col, row));
      P(row, col) = v;
      P(col, row) = v;
    }
  }
}

Observation observe_state(int index, float sign) {
  Observation o;
  o.h.add(index, sign);
  return o;
}

Observation observe_mag(const State& s, int axis) {
  const Eigen::Matrix3f rt = s.q_nb.toRotationMatrix().transpose();
  Observation o;
  o.predicted = rt.row(axis).dot(s.mag_earth_gauss) + s.mag_body_gauss(axis);
  // d(R^T m)/d(dtheta) = R^T [m]x for q_true = exp(dtheta) q.
  const Eigen::RowVector3f h_theta = rt.row(axis) * skew(s.mag_earth_gauss);
  for (int k = 0; k < 3; ++k) o.h.add(kTheta + k, h_theta(k));
  for (int k = 0; k < 3; ++k) o.h.add(kMagEarth + k, rt(axis, k));
  o.h.add(kMagBody + axis, 1.0F);
  return o;
}

Observation observe_airspeed(const State& s) {
  const Eigen::Vector3f rel(s.vel_ned.x() - s.wind_ne_m_s.x(), s.vel_ned.y() - s.wind_ne_m_s.y(),
                            s.vel_ned.z());
  Observation o;
  o.predicted = rel.norm();
  const float inv = o.predicted > 1e-3F ? 1.0F / o.predicted : 0.0F;
  for (int k = 0; k < 3; ++k) o.h.add(kVel + k, rel(k) * inv);
  o.h.add(kWind, -rel.x() * inv);
  o.h.add(kWind + 1, -rel.y() * inv);
  return o;
}

Observation observe_sideslip(const State& s) {
  const Eigen::Vector3f rel(s.vel_ned.x() - s.wind_ne_m_s.x(), s.vel_ned.y() - s.wind_ne_m_s.y(),
                            s.vel_ned.z());
  const Eigen::Matrix3f rt = s.q_nb.toRotationMatrix().transpose();
  const Eigen::Vector3f u = rt * rel;  // air-relative velocity, body
  Observation o;
  if (!(std::fabs(u.x()) > 1e-3F)) return o;  // no forward airspeed: no Jacobian (not fused)
  const float inv_x = 1.0F / u.x();
  o.predicted = u.y() * inv_x;
  // d(beta)/du_body, then u_body = R^T rel: d/d(rel) = g^T R^T, d/d(dtheta) = g^T R^T [rel]x.
  const Eigen::RowVector3f g(-u.y() * inv_x * inv_x, inv_x, 0.0F);
  const Eigen::RowVector3f h_rel = g * rt;
  const Eigen::RowVector3f h_theta = h_rel * skew(rel);
  for (int k = 0; k < 3; ++k) o.h.add(kTheta + k, h_theta(k));
  for (int k = 0; k < 3; ++k) o.h.add(kVel + k, h_rel(k));
  o.h.add(kWind, -h_rel(0));
  o.h.add(kWind + 1, -h_rel(1));
  return o;
}

Observation observe_declination(const State& s) {
  const float n = s.mag_earth_gauss.x();
  const float e = s.mag_earth_gauss.y();
  const float r2 = n * n + e * e;
  Observation o;
  o.predicted = std::atan2(e, n);
  const float inv = r2 > 1e-12F ? 1.0F / r2 : 0.0F;
  o.h.add(kMagEarth, -e * inv);
  o.h.add(kMagEarth + 1, n * inv);
  return o;
}

}  // namespace fc::ekf
