// SPDX-License-Identifier: MIT
#pragma once
// Test-only: exact sensor samples of a kinematic flight (level, constant speed and height, a
// straight leg then a constant-rate turn, steady wind), at the simulator's rates: IMU every
// 4 ms, baro and airspeed 50 Hz, magnetometer 20 Hz, GPS 5 Hz reporting the state gps_delay_us
// old. Speed 0 and no turn is a vehicle at rest.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>

#include "shared/estimation/ekf.hpp"

namespace fc::testing {

struct SyntheticFlight {
  float speed_m_s = 15.0F;
  float heading0_rad = 0.3F;
  float turn_start_s = 20.0F;
  float yaw_rate_rad_s = 0.0F;  ///< after turn_start_s
  float pitch_rad = 0.0F;       ///< body attitude (the velocity stays level)
  float roll_rad = 0.0F;
  Eigen::Vector2f wind_ne_m_s{0.0F, 0.0F};
  Eigen::Vector3f earth_field_gauss{0.21F, 0.01F, 0.43F};
  float baro_datum_m = 100.0F;  ///< baro altitude of the level the flight holds (NED down 0)
  std::uint32_t gps_delay_us = 100'000;
  std::uint64_t tick_us = 4'000;

  std::uint64_t now_us = 0;

  float heading(float t) const {
    return t < turn_start_s ? heading0_rad : heading0_rad + yaw_rate_rad_s * (t - turn_start_s);
  }
  float yaw_rate(float t) const { return t < turn_start_s ? 0.0F : yaw_rate_rad_s; }
  Eigen::Quaternionf attitude(float t) const {
    return Eigen::Quaternionf(Eigen::AngleAxisf(heading(t), Eigen::Vector3f::UnitZ()) *
                              Eigen::AngleAxisf(pitch_rad, Eigen::Vector3f::UnitY()) *
                              Eigen::AngleAxisf(roll_rad, Eigen::Vector3f::UnitX()));
  }
  Eigen::Vector3f velocity(float t) const {
    const float psi = heading(t);
    return {speed_m_s * std::cos(psi), speed_m_s * std::sin(psi), 0.0F};
  }
  Eigen::Vector3f position(float t) const {
    const float psi0 = heading0_rad;
    const float t1 = std::min(t, turn_start_s);
    Eigen::Vector3f p(speed_m_s * t1 * std::cos(psi0), speed_m_s * t1 * std::sin(psi0), 0.0F);
    if (t > turn_start_s) {
      const float psi = heading(t);
      const float r = yaw_rate_rad_s;
      if (std::fabs(r) < 1e-9F) {
        p += speed_m_s * (t - turn_start_s) * Eigen::Vector3f(std::cos(psi0), std::sin(psi0), 0);
      } else {
        p += speed_m_s / r *
             Eigen::Vector3f(std::sin(psi) - std::sin(psi0), -(std::cos(psi) - std::cos(psi0)), 0);
      }
    }
    return p;
  }
  Eigen::Vector3f specific_force_b(float t) const {
    const float psi = heading(t);
    const Eigen::Vector3f a_ned =
        speed_m_s * yaw_rate(t) * Eigen::Vector3f(-std::sin(psi), std::cos(psi), 0.0F);
    return attitude(t).conjugate() * (a_ned - Eigen::Vector3f(0.0F, 0.0F, ekf::kGravity));
  }
  Eigen::Vector3f rates_b(float t) const {
    // A yaw rate about NED down, seen in the body frame.
    return attitude(t).conjugate() * Eigen::Vector3f(0.0F, 0.0F, yaw_rate(t));
  }
  float tas(float t) const {
    const Eigen::Vector3f v = velocity(t);
    return Eigen::Vector2f(v.x() - wind_ne_m_s.x(), v.y() - wind_ne_m_s.y()).norm();
  }

  float time_s() const { return static_cast<float>(now_us) * 1e-6F; }

  ImuSample imu() const {
    ImuSample s;
    s.time_us = now_us;
    s.dt_s = static_cast<float>(tick_us) * 1e-6F;
    s.gyro_rad_s = rates_b(time_s());
    s.accel_m_s2 = specific_force_b(time_s());
    return s;
  }
  /// The first tick of each period (the simulator's sensor schedule).
  bool due(std::uint64_t period_us) const { return now_us % period_us < tick_us; }

  /// The samples of one tick (those due at now_us and the IMU's).
  struct TickSamples {
    ImuSample imu;
    bool has_baro_airspeed = false, has_mag = false, has_gps = false;
    BaroSample baro;
    AirspeedSample airspeed;
    MagSample mag;
    GpsSample gps;
    /// Pushes them, then the IMU tick (the estimator's share of a tick).
    void apply(Ekf& ekf) const {
      if (has_baro_airspeed) {
        ekf.push_baro(baro);
        ekf.push_airspeed(airspeed);
      }
      if (has_mag) ekf.push_mag(mag);
      if (has_gps) ekf.push_gps(gps);
      ekf.update(imu);
    }
  };
  TickSamples samples() const {
    const float t = time_s();
    TickSamples s;
    s.has_baro_airspeed = due(20'000);
    if (s.has_baro_airspeed) {
      s.baro = {now_us, baro_datum_m - position(t).z()};
      s.airspeed = {now_us, tas(t)};
    }
    s.has_mag = due(50'000);
    if (s.has_mag) s.mag = {now_us, attitude(t).conjugate() * earth_field_gauss};
    s.has_gps = due(200'000);
    if (s.has_gps) {
      const float tv =
          static_cast<float>(now_us >= gps_delay_us ? now_us - gps_delay_us : 0) * 1e-6F;
      s.gps = {now_us, position(tv), velocity(tv)};
    }
    s.imu = imu();
    return s;
  }

  /// Pushes the samples due at now_us, then the IMU tick; advances the clock.
  void tick(Ekf& ekf) {
    samples().apply(ekf);
    now_us += tick_us;
  }
  void run(Ekf& ekf, float seconds) {
    const auto ticks = static_cast<std::uint64_t>(seconds * 1e6F / static_cast<float>(tick_us));
    for (std::uint64_t k = 0; k < ticks; ++k) tick(ekf);
  }

  /// Attitude error of the filter's output, rad.
  float attitude_error(const Ekf& ekf) const {
    // The output is the newest IMU sample's, one tick behind now_us.
    const float t = static_cast<float>(now_us - tick_us) * 1e-6F;
    return ekf.output().q_nb.angularDistance(attitude(t));
  }
  float position_error(const Ekf& ekf) const {
    const float t = static_cast<float>(now_us - tick_us) * 1e-6F;
    return (ekf.output().pos_ned - position(t)).norm();
  }
};

/// The filter's configuration for a synthetic flight: its GPS delay, no airspeed delay (the
/// synthetic pitot is exact at its instant) and the field's own declination.
inline EkfConfig sim_config(const SyntheticFlight& f) {
  EkfConfig c;
  c.gps_delay_us = f.gps_delay_us;
  c.airspeed_delay_us = 0;
  c.mag_declination_rad = std::atan2(f.earth_field_gauss.y(), f.earth_field_gauss.x());
  return c;
}

/// Straight for 20 s, then a steady 0.15 rad/s turn, in a 3.6 m/s wind.
inline SyntheticFlight turning_flight() {
  SyntheticFlight f;
  f.turn_start_s = 20.0F;
  f.yaw_rate_rad_s = 0.15F;
  f.wind_ne_m_s = {3.0F, -2.0F};
  return f;
}

}  // namespace fc::testing
