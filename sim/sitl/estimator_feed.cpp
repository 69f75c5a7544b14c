// SPDX-License-Identifier: MIT
#include "sim/sitl/estimator_feed.hpp"

#include <algorithm>
#include <cmath>

#include "sim/physics/atmosphere.hpp"

namespace sim::sitl {

fc::EkfConfig ekf_config_for(const SensorSuite::Config& sensors) {
  fc::EkfConfig c;
  c.gps_delay_us = static_cast<std::uint32_t>(sensors.gps_delay_us);
  c.airspeed_delay_us = 0;
  c.mag_declination_rad =
      static_cast<float>(std::atan2(sensors.earth_field_ned.y(), sensors.earth_field_ned.x()));
  return c;
}

double true_airspeed_m_s(double diff_pressure_pa, double static_pressure_pa, double temperature_c) {
  if (!(diff_pressure_pa > 0.0)) return 0.0;
  const double density = static_pressure_pa / (Atmosphere::kGasConstant * (temperature_c + 273.15));
  return std::sqrt(2.0 * diff_pressure_pa / density);
}

fw::SensorInput sensor_input(const SensorSample& s, double dt_s, bool landed) {
  fw::SensorInput in;
  in.imu.time_us = s.time_us;
  in.imu.dt_s = static_cast<float>(dt_s);
  in.imu.gyro_rad_s = s.gyro_frd.cast<float>();
  in.imu.accel_m_s2 = s.accel_frd.cast<float>();
  in.imu1.time_us = s.time_us;
  in.imu1.dt_s = in.imu.dt_s;
  in.imu1.gyro_rad_s = s.gyro1_frd.cast<float>();
  in.imu1.accel_m_s2 = s.accel1_frd.cast<float>();
  in.gps_fresh = s.gps_fresh;
  in.gps = {s.time_us, s.gps_pos_ned.cast<float>(), s.gps_vel_ned.cast<float>()};
  in.baro_fresh = s.baro_fresh;
  in.baro = {s.time_us, static_cast<float>(s.baro_alt_m)};
  in.mag_fresh = s.mag_fresh;
  in.mag = {s.time_us, s.mag_frd.cast<float>()};
  const double dp = std::max(s.diff_pressure_pa, 0.0);
  in.airspeed_ias_m_s = static_cast<float>(std::sqrt(2.0 * dp / Atmosphere::kSeaLevelDensity));
  in.airspeed = {s.time_us, static_cast<float>(true_airspeed_m_s(
                                s.diff_pressure_pa, s.baro_pressure_pa, s.baro_temperature_c))};
  in.airspeed_valid = std::isfinite(in.airspeed_ias_m_s) && std::isfinite(in.airspeed.tas_m_s);
  in.airspeed_fresh = s.airspeed_fresh;
  in.landed = landed;
  return in;
}

}  // namespace sim::sitl
