// SPDX-License-Identifier: MIT
#include "sim/physics/sensor_suite.hpp"

#include <cmath>

#include "sim/physics/atmosphere.hpp"

namespace sim {

const SensorSample& SensorSuite::update(const TruthState& t, double dt_s) {
  const SensorNoise& n = cfg_.noise_params;
  const std::uint64_t now = t.time_us;
  s_.time_us = now;
  s_.baro_fresh = s_.mag_fresh = s_.airspeed_fresh = s_.gps_fresh = false;

  // IMU: white noise sigma = density * sqrt(rate); bias random walk sigma = walk * sqrt(dt).
  if (dt_s > 0.0) {
    const double rate_sqrt = std::sqrt(1.0 / dt_s);
    gyro_bias_ += noise3(n.gyro_random_walk * std::sqrt(dt_s));
    accel_bias_ += noise3(n.accel_random_walk * std::sqrt(dt_s));
    s_.gyro_frd = t.rates_frd + gyro_bias_ + noise3(n.gyro_noise_density * rate_sqrt);
    s_.accel_frd = t.accel_frd + accel_bias_ + noise3(n.accel_noise_density * rate_sqrt);
    gyro1_bias_ += noise3_imu1(n.gyro_random_walk * std::sqrt(dt_s));
    accel1_bias_ += noise3_imu1(n.accel_random_walk * std::sqrt(dt_s));
    s_.gyro1_frd = t.rates_frd + gyro1_bias_ + noise3_imu1(n.gyro_noise_density * rate_sqrt);
    s_.accel1_frd = t.accel_frd + accel1_bias_ + noise3_imu1(n.accel_noise_density * rate_sqrt);
  } else {
    s_.gyro_frd = s_.gyro1_frd = t.rates_frd;
    s_.accel_frd = s_.accel1_frd = t.accel_frd;
  }

  const double alt_msl = cfg_.home_alt_msl_m - t.pos_ned.z();
  if (due(now, next_baro_, 20'000)) {
    s_.baro_pressure_pa = Atmosphere::pressure_pa(alt_msl) + noise(n.baro_noise_pa);
    // Invert the ISA law (troposphere) for the pressure altitude.
    const double ratio = s_.baro_pressure_pa / Atmosphere::kSeaLevelPressurePa;
    s_.baro_alt_m = Atmosphere::kSeaLevelTemperatureK / Atmosphere::kLapseRateKPerM *
                    (1.0 - std::pow(ratio, Atmosphere::kGasConstant * Atmosphere::kLapseRateKPerM /
                                               Atmosphere::kGravity));
    s_.baro_temperature_c = Atmosphere::temperature_k(alt_msl) - 273.15;
    s_.baro_fresh = true;
  }
  if (due(now, next_mag_, 50'000)) {
    s_.mag_frd = t.q_nb.conjugate() * cfg_.earth_field_ned + noise3(n.mag_noise_gauss);
    s_.mag_fresh = true;
  }
  if (due(now, next_airspeed_, 20'000)) {
    // The pitot sees the air along the body x axis.
    const Eigen::Vector3d v_air = t.q_nb.conjugate() * (t.vel_ned - t.wind_ned);
    const double u = std::max(v_air.x(), 0.0);
    s_.diff_pressure_pa = 0.5 * t.density * u * u + noise(n.diff_pressure_noise_pa);
    s_.airspeed_fresh = true;
  }

  history_[history_head_] = GpsHistory{now, t.pos_ned, t.vel_ned};
  history_head_ = (history_head_ + 1) % history_.size();
  history_count_ = std::min(history_count_ + 1, history_.size());
  if (due(now, next_gps_, 200'000)) {
    // The newest recorded state at least gps_delay_us old (the oldest if none is that old).
    const std::uint64_t want = now >= cfg_.gps_delay_us ? now - cfg_.gps_delay_us : 0;
    const GpsHistory* pick = nullptr;
    for (std::size_t k = 1; k <= history_count_; ++k) {
      const GpsHistory& h = history_[(history_head_ + history_.size() - k) % history_.size()];
      pick = &h;
      if (h.time_us <= want) break;
    }
    const Eigen::Vector3d pos_noise(noise(n.gps_pos_noise_m), noise(n.gps_pos_noise_m),
                                    noise(1.5 * n.gps_pos_noise_m));
    s_.gps_pos_ned = pick->pos + pos_noise;
    s_.gps_vel_ned = pick->vel + noise3(n.gps_vel_noise_m_s);
    s_.gps_fresh = true;
  }
  return s_;
}

}  // namespace sim
