// SPDX-License-Identifier: MIT
#pragma once
// Sensors produced from the true state with seeded noise and bias, at their own rates:
// IMU every update (the 250 Hz control tick), baro 50 Hz, mag 20 Hz, airspeed 50 Hz,
// GPS 5 Hz reporting the state of `gps_delay_us` earlier. Noise densities and random walks from
// PX4 v1.10's Gazebo plane model (its sensor plugins' rates and noise). The error processes: IMU
// white noise plus a bias random walk per axis from zero (no turn-on bias); GPS position and
// velocity white per sample (no Gauss-Markov part) on a state exactly `gps_delay_us` old;
// barometer, magnetometer and pitot white. An estimator's process noise must cover the walks
// (shared/estimation/README.md, consistency). With noise off every output is the exact truth (bias
// zero), for repeatable tests.
// A second IMU (FMUv5's ICM-20602 beside the primary ICM-20689) with the same noise model and its
// own white noise and bias walk, drawn from its own stream (the suite's seed through
// kImu1Stream): the primary's samples and every other sensor's are the same bytes with or without
// it.
#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "sim/physics/random.hpp"
#include "sim/physics/truth_state.hpp"

namespace sim {

struct SensorNoise {
  double gyro_noise_density = 3.394e-4;  ///< rad/s/sqrt(Hz)
  double gyro_random_walk = 3.8785e-5;   ///< rad/s^2/sqrt(Hz)
  double accel_noise_density = 4e-3;     ///< m/s^2/sqrt(Hz)
  double accel_random_walk = 6e-3;       ///< m/s^3/sqrt(Hz)
  double mag_noise_gauss = 4e-4;
  double baro_noise_pa = 1.0;
  double diff_pressure_noise_pa = 0.5;
  double gps_pos_noise_m = 0.5;  ///< per horizontal axis; vertical is 1.5x
  double gps_vel_noise_m_s = 0.1;
};

struct SensorSample {
  std::uint64_t time_us = 0;
  Eigen::Vector3d gyro_frd = Eigen::Vector3d::Zero();   ///< rad/s
  Eigen::Vector3d accel_frd = Eigen::Vector3d::Zero();  ///< specific force, m/s^2
  /// The second IMU's, every update like the first's.
  Eigen::Vector3d gyro1_frd = Eigen::Vector3d::Zero();   ///< rad/s
  Eigen::Vector3d accel1_frd = Eigen::Vector3d::Zero();  ///< specific force, m/s^2
  Eigen::Vector3d mag_frd = Eigen::Vector3d::Zero();     ///< gauss
  double baro_pressure_pa = 0.0;
  double baro_alt_m = 0.0;  ///< pressure altitude, MSL
  double baro_temperature_c = 0.0;
  double diff_pressure_pa = 0.0;                          ///< pitot - static
  Eigen::Vector3d gps_pos_ned = Eigen::Vector3d::Zero();  ///< m from home
  Eigen::Vector3d gps_vel_ned = Eigen::Vector3d::Zero();  ///< m/s
  bool baro_fresh = false, mag_fresh = false, airspeed_fresh = false, gps_fresh = false;
};

class SensorSuite {
 public:
  struct Config {
    bool noise = true;
    SensorNoise noise_params{};
    double home_alt_msl_m = 0.0;
    Eigen::Vector3d earth_field_ned{0.21, 0.01, 0.43};  ///< gauss
    std::uint64_t gps_delay_us = 100'000;
  };

  /// Mixed into the seed for the second IMU's stream ("IMU1").
  static constexpr std::uint64_t kImu1Stream = 0x494D5531ULL;

  SensorSuite(const Config& config, std::uint64_t seed)
      : cfg_(config), rng_(seed), rng_imu1_(seed ^ kImu1Stream) {}

  /// Produces the sample for `truth` (call at a fixed rate; dt_s is the time since the last call).
  const SensorSample& update(const TruthState& truth, double dt_s);
  const SensorSample& sample() const { return s_; }

 private:
  double noise(double sigma) { return cfg_.noise ? sigma * rng_.gaussian() : 0.0; }
  Eigen::Vector3d noise3(double sigma) { return {noise(sigma), noise(sigma), noise(sigma)}; }
  Eigen::Vector3d noise3_imu1(double sigma) {
    if (!cfg_.noise) return Eigen::Vector3d::Zero();
    const double x = sigma * rng_imu1_.gaussian();
    const double y = sigma * rng_imu1_.gaussian();
    return {x, y, sigma * rng_imu1_.gaussian()};
  }
  static bool due(std::uint64_t now, std::uint64_t& next, std::uint64_t period) {
    if (now < next) return false;
    next = now - now % period + period;
    return true;
  }

  struct GpsHistory {
    std::uint64_t time_us = 0;
    Eigen::Vector3d pos = Eigen::Vector3d::Zero();
    Eigen::Vector3d vel = Eigen::Vector3d::Zero();
  };

  Config cfg_;
  Random rng_;
  Random rng_imu1_;  ///< the second IMU's noise and bias walk
  SensorSample s_;
  Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro1_bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel1_bias_ = Eigen::Vector3d::Zero();
  std::array<GpsHistory, 128> history_{};
  std::size_t history_head_ = 0;
  std::size_t history_count_ = 0;
  std::uint64_t next_baro_ = 0, next_mag_ = 0, next_airspeed_ = 0, next_gps_ = 0;
};

}  // namespace sim
