// SPDX-License-Identifier: MIT
#pragma once
// The estimator's model: the nominal state, its 23-element error state, the IMU prediction, the
// covariance prediction written out block by block, and the measurement models with their sparse
// Jacobians. Free functions so the tests can check each against numerical differentiation.
//
// Error state (indices below): attitude error as a rotation vector in NED (q_true =
// exp(dtheta) * q), velocity and position NED, gyro and accelerometer biases in body units, earth
// field NED, body field bias, wind north/east. EKF2 v1.10 carries the 4 quaternion elements in its
// covariance (24 states); a 3-element attitude error keeps the covariance full-rank.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>

#include "shared/estimation/ekf_config.hpp"

namespace fc::ekf {

inline constexpr int kTheta = 0;       ///< attitude error, rad, NED
inline constexpr int kVel = 3;         ///< m/s, NED
inline constexpr int kPos = 6;         ///< m, NED
inline constexpr int kGyroBias = 9;    ///< rad/s, FRD
inline constexpr int kAccelBias = 12;  ///< m/s^2, FRD
inline constexpr int kMagEarth = 15;   ///< gauss, NED
inline constexpr int kMagBody = 18;    ///< gauss, FRD
inline constexpr int kWind = 21;       ///< m/s, north and east
inline constexpr int kNumStates = 23;

inline constexpr float kGravity = 9.80665F;  ///< m/s^2

using ErrorVector = Eigen::Matrix<float, kNumStates, 1>;
using Covariance = Eigen::Matrix<float, kNumStates, kNumStates>;

struct State {
  Eigen::Quaternionf q_nb = Eigen::Quaternionf::Identity();   ///< FRD body -> NED
  Eigen::Vector3f vel_ned = Eigen::Vector3f::Zero();          ///< m/s
  Eigen::Vector3f pos_ned = Eigen::Vector3f::Zero();          ///< m from the origin
  Eigen::Vector3f gyro_bias_rad_s = Eigen::Vector3f::Zero();  ///< FRD
  Eigen::Vector3f accel_bias_m_s2 = Eigen::Vector3f::Zero();  ///< FRD
  Eigen::Vector3f mag_earth_gauss = Eigen::Vector3f::Zero();  ///< NED
  Eigen::Vector3f mag_body_gauss = Eigen::Vector3f::Zero();   ///< FRD
  Eigen::Vector2f wind_ne_m_s = Eigen::Vector2f::Zero();      ///< air velocity, m/s
  bool all_finite() const;
};

/// Which optional state groups take part (an inactive group has zero covariance rows).
struct ActiveStates {
  bool accel_bias = true;
  bool mag = true;
  bool wind = false;
};

/// exp of a rotation vector as a unit quaternion.
Eigen::Quaternionf rotation(const Eigen::Vector3f& theta);

/// s <- s (+) dx (the error injected into the nominal state).
void inject(State& s, const ErrorVector& dx);
/// a (-) b: the error that takes b to a.
ErrorVector difference(const State& a, const State& b);

/// Nominal IMU prediction over dt: bias-corrected rate and specific force.
void propagate(State& s, const Eigen::Vector3f& gyro_rad_s, const Eigen::Vector3f& accel_m_s2,
               float dt_s);

/// P <- F P F^T + Q for the step `propagate` makes from `s` (the state before it). F is identity
/// except the attitude-bias, velocity-attitude, velocity-bias and position-velocity blocks, so
/// only those 9 rows and columns are recomputed (no dense 23x23 product).
void predict_covariance(Covariance& P, const State& s, const Eigen::Vector3f& accel_m_s2,
                        float dt_s, const EkfConfig& cfg, const ActiveStates& active);

/// A measurement Jacobian row with its few non-zero entries, indices in ascending order (the
/// filter's test ratio relies on it; every observe_* below adds them so).
struct SparseRow {
  static constexpr int kMax = 8;
  std::array<std::uint8_t, kMax> index{};
  std::array<float, kMax> value{};
  int n = 0;
  void add(int i, float v) {
    index[static_cast<std::size_t>(n)] = static_cast<std::uint8_t>(i);
    value[static_cast<std::size_t>(n)] = v;
    ++n;
  }
};

/// A predicted measurement and its Jacobian with respect to the error state.
struct Observation {
  float predicted = 0.0F;
  SparseRow h;
};

/// A state element itself (GPS position and velocity, and with sign -1 the height from the
/// down position).
Observation observe_state(int index, float sign = 1.0F);
/// One axis (0-2) of the body-frame magnetometer: R^T m_earth + m_body.
Observation observe_mag(const State& s, int axis);
/// True airspeed: |v - [wind_n, wind_e, 0]| (the air is assumed not to move vertically).
Observation observe_airspeed(const State& s);
/// Synthetic sideslip: v_y / v_x of the air-relative velocity in body axes (small-angle sideslip,
/// as EKF2 fuses it for a fixed-wing against a measured value of zero).
Observation observe_sideslip(const State& s);
/// Declination of the earth field states: atan2(m_east, m_north).
Observation observe_declination(const State& s);

}  // namespace fc::ekf
